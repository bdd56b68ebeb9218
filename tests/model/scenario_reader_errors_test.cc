// Every input ParseScenario refuses (model/scenario_json.h), as one table:
// a valid base scenario changed in one place, the field the InputError must
// name and a fragment of its message. BadScenarioTest.RefusedNamingTheField
// runs these rows and those of Validate (scenario_validation_test.cc).
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "model/input_error.h"
#include "model/scenario.h"
#include "model/scenario_json.h"
#include "model/validation.h"
#include "scenario_test_cases.h"

namespace dpmsr::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

}  // namespace

// ParseScenario (kParse) or, after a successful parse, Validate (kValidate)
// throws an InputError naming the row's field whose message contains the
// row's fragment; every message reads "FIELD: what is wrong".
TEST_P(BadScenarioTest, RefusedNamingTheField) {
  const BadScenario& row = GetParam();
  const std::string text = row.input();
  SCOPED_TRACE(text);
  Scenario s;
  try {
    s = ParseScenario(text, "test.json");
  } catch (const InputError& e) {
    ASSERT_EQ(row.stage, Stage::kParse) << "ParseScenario already refused it: " << e.what();
    EXPECT_EQ(e.field(), row.field) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(row.fragment));
    EXPECT_THAT(e.what(), StartsWith(std::string(row.field) + ": "));
    return;
  }
  ASSERT_EQ(row.stage, Stage::kValidate) << "ParseScenario accepted it";
  try {
    Validate(s);
    ADD_FAILURE() << "Validate accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), row.field) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(row.fragment));
    EXPECT_THAT(e.what(), StartsWith(std::string(row.field) + ": "));
  }
}

namespace {

const BadScenario kReaderErrors[] = {
    // JSON syntax and the top level.
    {"MalformedJsonUnclosed", Text("{"), "test.json", "invalid JSON"},
    {"MalformedJsonEmpty", Text(""), "test.json", "invalid JSON"},
    {"MalformedJsonTrailingComma", Text(R"({"agents": 5,})"), "test.json", "invalid JSON"},
    {"MalformedJsonTrailingText", Text(R"({"agents": 5} trailing)"), "test.json", "invalid JSON"},
    {"MalformedJsonSingleQuotes", Text(R"({'agents': 5})"), "test.json", "invalid JSON"},
    {"MalformedJsonNaN", Text(R"({"T": NaN})"), "test.json", "invalid JSON"},
    {"NotAnObjectList", Text("[1, 2]"), "test.json", "expected an object"},
    {"NotAnObjectNumber", Text("5"), "test.json", "expected an object"},
    // Duplicate keys: the field is the full path of the repeated key.
    {"DuplicateKeyTopLevel", Prepend(Base, R"("f": 1, )"), "f", "twice"},
    {"DuplicateKeyInMaliciousAgent",
     Prepend(BaseWithoutMalicious,
             R"("malicious": {"1": {"positions": ["10"], "positions": ["9"]}}, )"),
     "malicious.1.positions", "twice"},
    {"DuplicateMaliciousAgent",
     Prepend(BaseWithoutMalicious,
             R"("malicious": {"1": {"positions": ["10"]}, "1": {"positions": ["9"]}}, )"),
     "malicious.1", "twice"},
    {"DuplicateKeyInDelay",
     Prepend(BaseWithoutMalicious,
             R"("delays": [{"edge": [4,2], "delay": 0}, {"edge": [4,2], "edge": [1,2]}], )"),
     "delays[1].edge", "twice"},
    {"DuplicateKeyInNestedList",
     Prepend(BaseWithoutMalicious, R"("history": [[{"a": 1, "a": 2}]], )"), "history[0][0].a",
     "twice"},
    // The free text "description" is a string, nothing else.
    {"DescriptionAnObject", Set(Base, "/description", R"({"a": 1})"), "description",
     "expected a string, got {\"a\":1}"},
    {"DescriptionAList", Set(Base, "/description", R"(["a"])"), "description", "expected a string"},
    {"DescriptionANumber", Set(Base, "/description", "3"), "description", "expected a string"},
    // Unknown keys (case-sensitive).
    {"UnknownKeyTopLevel", Set(Base, "/stpes", "3"), "stpes", "unknown key"},
    {"UnknownKeyCaseSensitive", Set(Base, "/Alpha", R"("3.67")"), "Alpha", "unknown key"},
    // A key that would not read as one path step is quoted (the fuzz
    // target's first finding: "" gave the empty field ": unknown key").
    {"UnknownEmptyKeyQuoted", Set(Base, "/", "1"), R"("")", "unknown key"},
    {"UnknownKeyWithAPointQuoted", Set(Base, "/malicious/1/a.b", "1"), R"(malicious.1."a.b")",
     "unknown key"},
    {"UnknownKeyInMaliciousAgent", Set(Base, "/malicious/1/bogus", "1"), "malicious.1.bogus",
     "unknown key"},
    {"UnknownKeyInUpdate", Set(Base, "/updates", R"({"2": {"period": 2, "phase": 1}})"),
     "updates.2.phase", "unknown key"},
    {"UnknownKeyInDelay", Set(Base, "/delays", R"([{"edge": [4,2], "delay": 0, "lag": 1}])"),
     "delays[0].lag", "unknown key"},
    {"UnknownKeyInEdgeSet", Set(Base, "/edge_sets", R"([{"from": 0, "edges": [], "until": 4}])"),
     "edge_sets[0].until", "unknown key"},
    {"UnknownKeyInWeight", Set(Small, "/weights", R"([{"edge": [2,1], "weight": "1/2", "w": 1}])"),
     "weights[0].w", "unknown key"},
    // Required keys.
    {"MissingAgents", Erase(Base, "/agents"), "agents", "missing"},
    {"MissingEdges", Erase(Base, "/edges"), "edges", "missing"},
    {"MissingT", Erase(Base, "/T"), "T", "missing"},
    {"MissingAlpha", Erase(Base, "/alpha"), "alpha", "missing"},
    {"MissingF", Erase(Base, "/f"), "f", "missing"},
    {"MissingX0", Erase(Base, "/x0"), "x0", "missing"},
    {"MissingV0", Erase(Base, "/v0"), "v0", "missing"},
    // Agents and edges.
    {"OneAgent", Set(Base, "/agents", "1"), "agents", "1 is outside [2,"},
    {"ZeroAgents", Set(Base, "/agents", "0"), "agents", "0 is outside [2,"},
    {"NegativeAgents", Set(Base, "/agents", "-3"), "agents", "-3 is outside [2,"},
    {"AgentsAsString", Set(Base, "/agents", R"("5")"), "agents", "expected an integer"},
    {"AgentsFractional", Set(Base, "/agents", "2.5"), "agents", "expected an integer"},
    {"EdgeFromUnknownAgent", Set(Base, "/edges", "[[1,2],[6,1]]"), "edges[1]",
     "edge [6,1] names an unknown agent (agents are 1..5)"},
    {"EdgeFromAgentZero", Set(Base, "/edges", "[[0,1]]"), "edges[0]",
     "edge [0,1] names an unknown agent"},
    {"EdgeToNegativeAgent", Set(Base, "/edges", "[[1,-2]]"), "edges[0]",
     "edge [1,-2] names an unknown agent"},
    {"EdgeOfThreeAgents", Set(Base, "/edges", "[[1,2,3]]"), "edges[0]", "expected an edge [j, i]"},
    {"EdgeAgentAsString", Set(Base, "/edges", R"([["1",2]])"), "edges[0][0]",
     "expected an integer"},
    {"EdgesNotAList", Set(Base, "/edges", R"({"1": 2})"), "edges", "expected a list"},
    {"SelfLoop", Set(Base, "/edges", "[[1,2],[3,3]]"), "edges", "edge [3,3] is a self-loop"},
    {"DuplicateEdge", Set(Base, "/edges", "[[1,2],[2,3],[1,2]]"), "edges",
     "edge [1,2] is listed twice"},
    {"DuplicateEdgeViaUndirected",
     Set(Base, {{"/edges", "[[1,2],[2,1]]"}, {"/undirected", "true"}}), "edges", "is listed twice"},
    {"DuplicateEdgeViaUndirectedSaysWhy",
     Set(Base, {{"/edges", "[[1,2],[2,1]]"}, {"/undirected", "true"}}), "edges", "undirected"},
    // Numbers.
    {"PositionNotANumber", Set(Base, "/x0/1", R"("abc")"), "x0[1]",
     "\"abc\" is not an exact number"},
    {"VelocityBoolean", Set(Base, "/v0/0", "true"), "v0[0]", "expected a number, got true"},
    {"TNull", Set(Base, "/T", "null"), "T", "expected a number, got null"},
    {"AlphaList", Set(Base, "/alpha", "[3]"), "alpha", "expected a number"},
    {"DeltaNotAList", Set(Base, "/delta", R"("0")"), "delta", "expected a list"},
    {"ZeroDenominator", Set(Base, "/x0/4", R"("1/0")"), "x0[4]", "the denominator is zero"},
    {"MaliciousPositionNotANumber", Set(Base, "/malicious/1/positions", R"(["10", "ten"])"),
     "malicious.1.positions[1]", "\"ten\""},
    {"PositionNaNQuoted", Set(Base, "/x0/2", R"("nan")"), "x0[2]", "\"nan\""},
    {"PositionNaNNonFinite", Set(Base, "/x0/2", R"("nan")"), "x0[2]", "non-finite"},
    {"TInfinite", Set(Base, "/T", R"("inf")"), "T", "non-finite"},
    {"VelocityMinusInfinity", Set(Base, "/v0/4", R"("-Infinity")"), "v0[4]", "\"-Infinity\""},
    {"AlphaExponentTooLarge", Set(Base, "/alpha", R"("1e99999")"), "alpha", "exponent"},
    {"HistoryNaN", Set(Base, {{"/tau", "1"}, {"/history", R"([["1","2","NaN","4","5"]])"}}),
     "history[0][2]", "non-finite"},
    // 1e400 overflows a double, so the JSON reader refuses it as a number
    // (quoting it); beyond kMaxDecimalExponent even a string is refused.
    {"NumberBeyondDoubleRange", Prepend(Base, R"("delta": [1e-400, 1e400, "-1e-400", 0, 0], )"),
     "test.json", "1e400"},
    {"ExponentBeyondLimit", Prepend(Base, R"("delta": [1e-400, "1e99999", "-1e-400", 0, 0], )"),
     "delta[1]", "exceeds 4000"},
    {"FAsString", Set(Base, "/f", R"("1")"), "f", "expected an integer"},
    {"FFractional", Set(Base, "/f", "1.5"), "f", "expected an integer"},
    {"StepsAsString", Set(Base, "/steps", R"("10")"), "steps", "expected an integer"},
    {"TauFractional", Set(Base, "/tau", "0.5"), "tau", "expected an integer"},
    // Enumerations and booleans.
    {"UnknownModel", Set(Base, "/model", R"("f-global")"), "model", "\"f-global\""},
    {"UnknownAlgorithm", Set(Base, "/algorithm", R"("msr")"), "algorithm", "\"msr\""},
    {"UnknownWeightPolicy", Set(Base, "/weights", R"("uniform")"), "weights", "\"uniform\""},
    {"UndirectedNotABoolean", Set(Base, "/undirected", R"("yes")"), "undirected", "true or false"},
    {"AllowAlphaTViolationNotABoolean", Set(Base, "/allow_alpha_T_violation", "1"),
     "allow_alpha_T_violation", "true or false"},
    // Malicious agents.
    {"MaliciousKeyAboveAgents", Set(Base, "/malicious", R"({"6": {"positions": ["10"]}})"),
     "malicious.6", "\"6\" is not an agent number in 1..5"},
    {"MaliciousKeyZero", Set(Base, "/malicious", R"({"0": {"positions": ["10"]}})"), "malicious.0",
     "\"0\" is not an agent number in 1..5"},
    {"MaliciousKeyNotANumber", Set(Base, "/malicious", R"({"x": {"positions": ["10"]}})"),
     "malicious.x", "\"x\" is not an agent number in 1..5"},
    {"MaliciousKeyNegative", Set(Base, "/malicious", R"({"-1": {"positions": ["10"]}})"),
     "malicious.-1", "\"-1\" is not an agent number in 1..5"},
    // The key is quoted: malicious.1.0 would read as key 0 inside key 1.
    {"MaliciousKeyDecimal", Set(Base, "/malicious", R"({"1.0": {"positions": ["10"]}})"),
     R"(malicious."1.0")", "\"1.0\" is not an agent number in 1..5"},
    // "01" would name agent 1 a second time.
    {"MaliciousKeyWithLeadingZero", Set(Base, "/malicious/01", R"({"positions": ["9"]})"),
     "malicious.01", "not an agent number"},
    {"MaliciousUnknownStrategy", Set(Base, "/malicious/1/strategy", R"("sneaky")"),
     "malicious.1.strategy",
     "expected \"positions\" or \"constant\" or \"random\" or \"necessity\" or "
     "\"inside-trim\" or \"two-faced\" or \"worst-case\", got \"sneaky\""},
    // Each strategy knows only its own parameters.
    {"MaliciousParameterOfAnotherStrategy",
     Set(Base, "/malicious/1", R"({"strategy": "random", "lo": 0, "hi": 1, "positions": ["10"]})"),
     "malicious.1.positions", "unknown key (known keys: strategy, lo, hi, seed, omit)"},
    {"MaliciousRandomWithoutHi", Set(Base, "/malicious/1", R"({"strategy": "random", "lo": 0})"),
     "malicious.1.hi", "missing (required)"},
    {"MaliciousRandomHiBelowLo",
     Set(Base, "/malicious/1", R"({"strategy": "random", "lo": 2, "hi": 1})"), "malicious.1.hi",
     "1 is below lo = 2"},
    {"MaliciousInsideTrimBadSide",
     Set(Base, "/malicious/1", R"({"strategy": "inside-trim", "side": "sideways"})"),
     "malicious.1.side", "expected \"up\" or \"down\", got \"sideways\""},
    {"MaliciousTargetNotAnAgent",
     Set(Base, "/malicious/1", R"({"strategy": "inside-trim", "targets": [2, 9]})"),
     "malicious.1.targets[1]", "9 is outside [1, 5]"},
    {"MaliciousTargetTwice",
     Set(Base, "/malicious/1", R"({"strategy": "two-faced", "up": [2, 2]})"), "malicious.1.up",
     "lists an agent twice"},
    {"MaliciousUnknownObjective",
     Set(Base, "/malicious/1", R"({"strategy": "worst-case", "objective": "chaos"})"),
     "malicious.1.objective", "expected \"spread\" or \"bias\" or \"rate\", got \"chaos\""},
    {"MaliciousHorizonBeyondItsLimit",
     Set(Base, "/malicious/1", R"({"strategy": "worst-case", "horizon": 17})"),
     "malicious.1.horizon", "17 is outside [1, 16]"},
    {"MaliciousUnknownTiming",
     Set(Base, "/malicious/1", R"({"strategy": "worst-case", "timing": "sometimes"})"),
     "malicious.1.timing", "expected \"scenario\" or \"adversarial\", got \"sometimes\""},
    {"MaliciousTimingOfAnotherStrategy",
     Set(Base, "/malicious/1", R"({"strategy": "constant", "timing": "adversarial"})"),
     "malicious.1.timing", "unknown key (known keys: strategy, value, omit)"},
    {"MaliciousConstantValueNotANumber",
     Set(Base, "/malicious/1", R"({"strategy": "constant", "value": "ten"})"), "malicious.1.value",
     "ten"},
    {"MaliciousWithoutPositions", Erase(Base, "/malicious/1/positions"), "malicious.1.positions",
     "missing (required)"},
    {"MaliciousAgentNotAnObject", Set(Base, "/malicious/1", R"("10")"), "malicious.1",
     "expected an object"},
    {"MaliciousPositionsNotAList", Set(Base, "/malicious/1/positions", R"("10")"),
     "malicious.1.positions", "expected a list"},
    {"MaliciousNotAnObject", Set(Base, "/malicious", "[1]"), "malicious", "expected an object"},
    {"MaliciousOmitTimesRepeated", Set(Base, "/malicious/1/omit", "[3, 3]"), "malicious.1.omit[1]",
     "strictly increasing"},
    {"MaliciousOmitTimeNegative", Set(Base, "/malicious/1/omit", "[-1]"), "malicious.1.omit[0]",
     "-1 is outside"},
    // Update schedules.
    {"UpdatesKeyNotAnAgent", Set(Base, "/updates", R"({"9": {"period": 2}})"), "updates.9",
     "\"9\" is not an agent number in 1..5"},
    {"UpdatePeriodZero", Set(Base, "/updates", R"({"2": {"period": 0}})"), "updates.2.period",
     "0 is outside [1,"},
    {"UpdatePeriodNegative", Set(Base, "/updates", R"({"2": {"period": -3}})"), "updates.2.period",
     "-3 is outside [1,"},
    {"UpdateOffsetEqualToPeriod", Set(Base, "/updates", R"({"2": {"period": 3, "offset": 3}})"),
     "updates.2.offset", "3 is outside [0, 2]"},
    {"UpdateOffsetNegative", Set(Base, "/updates", R"({"2": {"period": 3, "offset": -1}})"),
     "updates.2.offset", "-1 is outside [0, 2]"},
    {"UpdateTimesRepeated", Set(Base, "/updates", R"({"2": {"times": [0, 5, 5]}})"),
     "updates.2.times[2]", "strictly increasing"},
    {"UpdateTimesDecreasing", Set(Base, "/updates", R"({"2": {"times": [0, 5, 4]}})"),
     "updates.2.times[2]", "strictly increasing"},
    {"UpdateTimeNegative", Set(Base, "/updates", R"({"2": {"times": [-2, 5]}})"),
     "updates.2.times[0]", "-2 is outside"},
    {"UpdateAtZeroNotABool", Set(Base, "/updates", R"({"2": {"period": 2, "at_zero": 0}})"),
     "updates.2.at_zero", "true or false"},
    {"UpdateTimesAndPeriod", Set(Base, "/updates", R"({"2": {"times": [0, 1], "period": 2}})"),
     "updates.2", "not both"},
    {"UpdateTimesAndOffset", Set(Base, "/updates", R"({"2": {"times": [0, 1], "offset": 0}})"),
     "updates.2", "not both"},
    {"UpdateOffsetWithoutPeriod", Set(Base, "/updates", R"({"2": {"offset": 1}})"), "updates.2",
     "needs \"period\" or \"times\""},
    {"UpdateEmpty", Set(Base, "/updates", R"({"2": {}})"), "updates.2",
     "needs \"period\" or \"times\""},
    // Delays (agent 3 sends to nobody).
    {"DelayOnANonEdge", Set(Base, {{"/tau", "2"}, {"/delays", R"([{"edge": [3,1], "delay": 1}])"}}),
     "delays[0].edge", "(3,1) is not an edge of the graph"},
    {"DelayOnAnUnknownAgent",
     Set(Base, {{"/tau", "2"}, {"/delays", R"([{"edge": [9,1], "delay": 1}])"}}), "delays[0].edge",
     "edge [9,1] names an unknown agent"},
    {"DelayListedTwice",
     Set(Base, {{"/tau", "2"},
                {"/delays", R"([{"edge": [4,2], "delay": 1}, {"edge": [4,2], "delay": 2}])"}}),
     "delays[1].edge", "(4,2) has two delay entries"},
    {"DelayWithoutDelay", Set(Base, {{"/tau", "2"}, {"/delays", R"([{"edge": [4,2]}])"}}),
     "delays[0].delay", "missing (required)"},
    {"DelayEmptyList", Set(Base, {{"/tau", "2"}, {"/delays", R"([{"edge": [4,2], "delay": []}])"}}),
     "delays[0].delay", "empty"},
    {"DelayAsString", Set(Base, {{"/tau", "2"}, {"/delays", R"([{"edge": [4,2], "delay": "1"}])"}}),
     "delays[0].delay", "expected an integer"},
    {"DelayListFractional",
     Set(Base, {{"/tau", "2"}, {"/delays", R"([{"edge": [4,2], "delay": [1, 0.5]}])"}}),
     "delays[0].delay[1]", "expected an integer"},
    {"DelaysNotAList", Set(Base, {{"/tau", "2"}, {"/delays", R"({"edge": [4,2], "delay": 1})"}}),
     "delays", "expected a list"},
    // Explicit weights; edges are checked in the order (2,1) (3,1) (1,2) (1,3).
    {"WeightMissingForAnEdge",
     Set(Small, "/weights",
         R"([{"edge": [2,1], "weight": "1/2"}, {"edge": [3,1], "weight": "1/2"},
              {"edge": [1,2], "weight": "1/2"}])"),
     "weights", "edge (1,3) has no weight"},
    {"WeightOnANonEdge",
     Set(Small, "/weights",
         R"([{"edge": [2,1], "weight": "1/2"}, {"edge": [3,1], "weight": "1/2"},
              {"edge": [1,2], "weight": "1/2"}, {"edge": [1,3], "weight": "1/2"},
              {"edge": [2,3], "weight": "1/2"}])"),
     "weights[4].edge", "(2,3) is not an edge of the graph"},
    {"WeightNotAnObject", Set(Small, "/weights", R"([[2,1,"1/2"]])"), "weights[0]",
     "expected an object"},
    {"WeightListedTwice",
     Set(Small, "/weights",
         R"([{"edge": [2,1], "weight": "1/2"}, {"edge": [2,1], "weight": "1/3"}])"),
     "weights[1].edge", "(2,1) has two weights"},
    {"WeightWithoutWeight", Set(Small, "/weights", R"([{"edge": [2,1]}])"), "weights[0].weight",
     "missing (required)"},
    {"WeightNotANumber", Set(Small, "/weights", R"([{"edge": [2,1], "weight": "half"}])"),
     "weights[0].weight", "\"half\""},
    {"WeightNaN", Set(Small, "/weights", R"([{"edge": [2,1], "weight": "nan"}])"),
     "weights[0].weight", "non-finite"},
    // Edge sets.
    {"EdgeSetWithoutFrom", Set(Base, "/edge_sets", R"([{"edges": [[1,2]]}])"), "edge_sets[0].from",
     "missing (required)"},
    {"EdgeSetFromNegative", Set(Base, "/edge_sets", R"([{"from": -1, "edges": [[1,2]]}])"),
     "edge_sets[0].from", "-1 is outside"},
    {"EdgeSetSelfLoop", Set(Base, "/edge_sets", R"([{"from": 0, "edges": [[2,2]]}])"),
     "edge_sets[0].edges", "edge [2,2] is a self-loop"},
    {"EdgeSetUnknownAgent", Set(Base, "/edge_sets", R"([{"from": 0, "edges": [[1,7]]}])"),
     "edge_sets[0].edges[0]", "unknown agent"},
    {"EdgeSetPeriodZero",
     Set(Base, {{"/edge_sets", R"([{"from": 0, "edges": [[1,2]]}])"}, {"/edge_set_period", "0"}}),
     "edge_set_period", "0 is outside [1,"},
    // Generated graphs and values.
    {"GeneratedGraphAndAgents", Set(Generated, "/agents", "50"), "graph", "not both"},
    {"GeneratedKNotBelowAgents", Set(Generated, "/graph/k", "50"), "graph.k",
     "cannot receive itself"},
    {"GeneratedUnknownGenerator", Set(Generated, "/graph/generator", R"("small-world")"),
     "graph.generator", "expected \"k-in\", got \"small-world\""},
    {"GeneratedSeedNegative", Set(Generated, "/graph/seed", "-1"), "graph.seed",
     "-1 is outside [0,"},
    {"UniformHiBelowLo", Set(Generated, "/x0/hi", "-3"), "x0.hi", "below lo"},
    {"UnknownValueGenerator", Set(Generated, "/x0/generator", R"("gauss")"), "x0.generator",
     "constant"},
    {"ConstantWithoutValue", Erase(Generated, "/v0/value"), "v0.value", "missing"},
    {"UnknownKeyInValueGenerator", Set(Generated, "/x0/mean", "0"), "x0.mean", "unknown key"},
};

INSTANTIATE_TEST_SUITE_P(Reader, BadScenarioTest,
                         testing::ValuesIn(AtStage(Stage::kParse, kReaderErrors)),
                         RowName<BadScenario>);

// A key holding a NUL, opened as an object with a repeated key inside: the
// field path quotes it and the message holds no raw control character, so
// what() is whole (the fuzz targets' findings: the raw NUL cut what() short
// inside the field).
TEST(ReaderMessages, ControlCharactersInKeysAndValuesArePrintable) {
  try {
    ParseScenario(R"({"a\u0000b": {"k": 1, "k": 2}})", "nul.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), R"("a\u0000b".k: the key appears twice in one object)");
    EXPECT_EQ(e.field(), R"("a\u0000b".k)");
  }
  const InputError e("f\x1b", std::string("a\0b\x7f\nc", 6));
  EXPECT_EQ(std::string(e.what()), "f\\x1b: a\\x00b\\x7f\nc");
  EXPECT_EQ(e.field(), "f\\x1b");
}

}  // namespace
}  // namespace dpmsr::test
