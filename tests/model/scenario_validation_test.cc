// Validate (model/validation.h): the inputs it refuses, as rows of
// BadScenarioTest (scenario_reader_errors_test.cc), the inputs it accepts
// at the boundaries, scenarios built in code, and the f-total / f-local
// warnings.
#include "model/validation.h"

#include <ostream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "model/input_error.h"
#include "model/scenario.h"
#include "model/scenario_json.h"
#include "scenario_test_cases.h"

namespace dpmsr::test {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;

Scenario Parse(const json& j) { return ParseScenario(j.dump(), "test.json"); }

// The field named by Validate's InputError, or "<accepted>".
std::string ValidationField(const Scenario& s) {
  try {
    Validate(s);
  } catch (const InputError& e) {
    return e.field();
  }
  return "<accepted>";
}

const BadScenario kValidationErrors[] = {
    {"FNegative", Set(Base, "/f", "-1"), "f", "must be >= 0, got -1"},
    // Bounds (model/resource_limits.h): f <= n = 5, tau <= 10^7, steps * n
    // <= 2^62 (2^62 / 5 = 922337203685477580.8), and the fast engine's
    // estimate within memory: 50000 agents times 10^7 + 2 history rows of 8
    // bytes are 4 TB.
    {"FAboveAgents", Set(Base, "/f", "6"), "f", "6 is outside [0, 5]"},
    {"FMaxInt", Set(Base, "/f", "2147483647"), "f", "2147483647 is outside [0, 5]"},
    {"TauAboveBound", Set(Base, "/tau", "10000001"), "tau", "10000001 is outside [0, 10000000]"},
    {"TauMaxInt64", Set(Base, "/tau", "9223372036854775807"), "tau",
     "9223372036854775807 is outside [0, 10000000]"},
    {"TauBeyondMemory",
     Set(Generated, {{"/graph/agents", "50000"}, {"/graph/k", "1"}, {"/tau", "10000000"}}), "tau",
     "GB this process may use"},
    {"StepsTimesAgentsAboveBound", Set(Base, "/steps", "922337203685477581"), "steps",
     "922337203685477581 is outside [0, 922337203685477580]"},
    {"StepsMaxInt64", Set(Base, "/steps", "9223372036854775807"), "steps",
     "is outside [0, 922337203685477580]"},
    {"TZero", Set(Base, "/T", R"("0")"), "T", "must be > 0, got 0"},
    {"TNegative", Set(Base, "/T", R"("-0.3")"), "T", "must be > 0, got -3/10"},
    {"AlphaZero", Set(Base, "/alpha", "0"), "alpha", "must be > 0, got 0"},
    {"AlphaNegative", Set(Base, "/alpha", R"("-367/100")"), "alpha", "must be > 0, got -367/100"},
    // Condition eqn:alpha_T: 1 + T^2/2 <= alpha T <= 2 - T^2/2. With T = 1/2:
    // 9/4 <= alpha <= 15/4; with T = 3/10: 209/60 <= alpha <= 391/60.
    {"AlphaTBelow", Set(Base, {{"/T", R"("1/2")"}, {"/alpha", R"("2.249")"}}), "alpha",
     "eqn:alpha_T"},
    {"AlphaTBelowQuotesTAndAlpha", Set(Base, {{"/T", R"("1/2")"}, {"/alpha", R"("2.249")"}}),
     "alpha", "T = 1/2, alpha = 2249/1000"},
    {"AlphaTBelowNamesTheOverride", Set(Base, {{"/T", R"("1/2")"}, {"/alpha", R"("2.249")"}}),
     "alpha", "allow_alpha_T_violation"},
    // 3.4833333 * 0.3 = 1.04499999 < 1.045.
    {"AlphaTJustBelow", Set(Base, {{"/T", R"("0.3")"}, {"/alpha", R"("3.4833333")"}}), "alpha",
     "eqn:alpha_T"},
    {"AlphaTFarBelow", Set(Base, {{"/T", R"("0.3")"}, {"/alpha", R"("1")"}}), "alpha",
     "eqn:alpha_T"},
    {"AlphaTAbove", Set(Base, {{"/T", R"("1/2")"}, {"/alpha", R"("3.751")"}}), "alpha",
     "eqn:alpha_T"},
    {"AlphaTAboveQuotesAlpha", Set(Base, {{"/T", R"("1/2")"}, {"/alpha", R"("3.751")"}}), "alpha",
     "alpha = 3751/1000"},
    // 6.5166667 * 0.3 = 1.95500001 > 1.955.
    {"AlphaTJustAbove", Set(Base, {{"/T", R"("0.3")"}, {"/alpha", R"("6.5166667")"}}), "alpha",
     "eqn:alpha_T"},
    // T = 2: 1 + 2 = 3 > 2 - 2 = 0, no alpha satisfies the condition.
    {"AlphaTNoAlphaForT", Set(Base, {{"/T", "2"}, {"/alpha", R"("3/4")"}}), "alpha", "eqn:alpha_T"},
    {"AlphaTOverrideOff",
     Set(Base, {{"/T", "2"}, {"/alpha", R"("100")"}, {"/allow_alpha_T_violation", "false"}}),
     "alpha", "eqn:alpha_T"},
    // The override does not lift alpha > 0 or T > 0.
    {"AlphaTOverrideKeepsAlphaPositive",
     Set(Base, {{"/T", "2"}, {"/alpha", "0"}, {"/allow_alpha_T_violation", "true"}}), "alpha",
     "must be > 0"},
    {"TauNegative", Set(Base, "/tau", "-1"), "tau", "must be >= 0, got -1"},
    {"StepsMissing", Erase(Base, "/steps"), "steps", "missing"},
    {"StepsNegative", Set(Base, "/steps", "-5"), "steps", "must be >= 0, got -5"},
    // Written explicitly: out of range, not "missing".
    {"StepsMinusOne", Set(Base, "/steps", "-1"), "steps", "must be >= 0, got -1"},
    {"X0TooShort", Erase(Base, "/x0/4"), "x0", "has 4 entries, expected one per agent (5)"},
    {"X0TooLong", Set(Base, "/x0", "[1, 2, 3, 4, 5, 6]"), "x0", "has 6 entries"},
    {"V0Empty", Set(Base, "/v0", "[]"), "v0", "has 0 entries, expected one per agent (5)"},
    {"DeltaTooShort", Set(Base, "/delta", "[0, 0, 0]"), "delta",
     "has 3 entries, expected one per agent (5)"},
    {"HistoryTooShort", Set(Base, {{"/tau", "2"}, {"/history", "[[1,2,3,4,5]]"}}), "history",
     "has 1 rows, expected tau = 2 rows"},
    {"HistoryRowTooShort", Set(Base, {{"/tau", "2"}, {"/history", "[[1,2,3,4,5], [1,2,3,4]]"}}),
     "history[1]", "has 4 entries, expected 5"},
    {"HistoryWithoutTau", Set(Base, {{"/tau", "0"}, {"/history", "[[1,2,3,4,5], [1,2,3,4,5]]"}}),
     "history", "has 2 rows, expected tau = 0 rows"},
    {"MaliciousTargetIsMalicious",
     Set(Base, {{"/malicious/1", R"({"strategy": "inside-trim", "targets": [2, 3]})"},
                {"/malicious/3", R"({"positions": ["0"]})"}}),
     "malicious.1.targets", "agent 3 is not a normal agent"},
    {"MaliciousTwoFacedTargetOnBothSides",
     Set(Base, "/malicious/1", R"({"strategy": "two-faced", "up": [2, 3], "down": [3]})"),
     "malicious.1.down", "agent 3 is also in \"up\""},
    {"MaliciousEmptyPositions", Set(Base, "/malicious/1/positions", "[]"), "malicious.1.positions",
     "the list is empty"},
    {"PeriodicUpdatesForAMaliciousAgent", Set(Base, "/updates", R"({"1": {"period": 2}})"),
     "updates.1", "agent is malicious"},
    {"TimedUpdatesForAMaliciousAgent", Set(Base, "/updates", R"({"1": {"times": [0, 3]}})"),
     "updates.1", "agent is malicious"},
    {"DelayNegative", Set(Base, {{"/tau", "3"}, {"/delays", R"([{"edge": [4,2], "delay": -1}])"}}),
     "delays (4,2)", "delay -1 is outside [0, tau = 3]"},
    {"DelayAboveTau", Set(Base, {{"/tau", "3"}, {"/delays", R"([{"edge": [4,2], "delay": 4}])"}}),
     "delays (4,2)", "delay 4 is outside [0, tau = 3]"},
    {"DelayListAboveTau",
     Set(Base, {{"/tau", "3"}, {"/delays", R"([{"edge": [4,2], "delay": [0, 1, 5]}])"}}),
     "delays (4,2)", "delay 5 is outside [0, tau = 3]"},
    // No tau at all: every delay must be 0.
    {"DelayWithoutTau", Set(Base, "/delays", R"([{"edge": [4,2], "delay": 1}])"), "delays (4,2)",
     "delay 1 is outside [0, tau = 0]"},
    // Agent 2 updates at 0, 2, 5, ...: at k = 4 it holds x[2].
    {"HeldPositionOlderThanTau",
     Set(Base, {{"/updates", R"({"2": {"period": 3, "offset": 2}})"}, {"/tau", "1"}}), "tau",
     "agent 2 at time 4 uses a position sampled at time 2"},
    // Agent 3 updates at 0, 3, 6, ...: at k = 2 it still uses the positions
    // sampled at 0, two steps old.
    {"EffectiveDelayFromHoldingBetweenUpdates",
     Set(Base, {{"/updates", R"({"3": {"period": 3}})"}, {"/tau", "1"}}), "tau",
     "agent 3 at time 2 uses a position sampled at time 0: effective delay 2 exceeds tau = 1"},
    // Agent 2 updates at even k and samples agent 4 with delay 2: at k = 1 it
    // uses x_4[-2], three steps old.
    {"EffectiveDelayAddsTheSamplingDelay",
     Set(Base, {{"/updates", R"({"2": {"period": 2}})"},
                {"/delays", R"([{"edge": [4,2], "delay": 2}])"},
                {"/tau", "2"}}),
     "tau",
     "agent 2 at time 1 uses a position sampled at time -2 (from agent 4): effective delay 3 "
     "exceeds tau = 2"},
    // Agent 2 updates at 0, 9, 21 with delay 3 from agent 4: from k = 9 on it
    // holds x_4[6] until k = 20, which is 14 steps old.
    {"EffectiveDelayOfTheEveryKeyExample", Set(EveryKey, "/tau", "13"), "tau",
     "agent 2 at time 20 uses a position sampled at time 6 (from agent 4): effective delay 14 "
     "exceeds tau = 13"},
    {"WeightZero", SmallWithWeights("1/4", "1/4", "0", "1/4"), "weights",
     "a_ij for edge (1,2) is 0, outside (0, 1)"},
    {"WeightOne", SmallWithWeights("1/4", "1/4", "1", "1/4"), "weights",
     "a_ij for edge (1,2) is 1, outside (0, 1)"},
    {"WeightNegative", SmallWithWeights("1/4", "1/4", "-1/2", "1/4"), "weights",
     "a_ij for edge (1,2) is -1/2, outside (0, 1)"},
    {"WeightAboveOne", SmallWithWeights("1/4", "1/4", "3/2", "1/4"), "weights",
     "a_ij for edge (1,2) is 3/2, outside (0, 1)"},
    {"WeightsRowSumAboveOne", SmallWithWeights("1/2", "2/3", "1/2", "1/2"), "weights",
     "the weights into agent 1 sum to 7/6 > 1"},
    {"EdgeSetNotASubgraph",
     Set(Base, "/edge_sets",
         R"([{"from": 0, "edges": [[1,2]]}, {"from": 4, "edges": [[2,1],[3,1]]}])"),
     "edge_sets[1].edges", "(3,1) is not an edge of \"edges\""},
    {"EdgeSetFirstPieceNotAtZero", Set(Base, "/edge_sets", R"([{"from": 2, "edges": [[1,2]]}])"),
     "edge_sets[0].from", "the first piece must start at 0"},
    {"EdgeSetFromRepeated",
     Set(Base, "/edge_sets",
         R"([{"from": 0, "edges": []}, {"from": 5, "edges": []}, {"from": 5, "edges": [[1,2]]}])"),
     "edge_sets[2].from", "strictly increasing"},
    {"EdgeSetFromDecreasing",
     Set(Base, "/edge_sets",
         R"([{"from": 0, "edges": []}, {"from": 5, "edges": []}, {"from": 3, "edges": [[1,2]]}])"),
     "edge_sets[2].from", "strictly increasing"},
    {"EdgeSetPeriodWithoutEdgeSets", Set(Base, "/edge_set_period", "4"), "edge_set_period",
     "given without \"edge_sets\""},
    {"EdgeSetPieceStartsAtThePeriod",
     Set(Base, {{"/edge_sets", R"([{"from": 0, "edges": []}, {"from": 4, "edges": [[1,2]]}])"},
                {"/edge_set_period", "4"}}),
     "edge_sets[1].from", "edge_set_period = 4"},
};

INSTANTIATE_TEST_SUITE_P(Validation, BadScenarioTest,
                         testing::ValuesIn(AtStage(Stage::kValidate, kValidationErrors)),
                         RowName<BadScenario>);

struct AcceptedScenario {
  const char* name;
  Input input;
};

void PrintTo(const AcceptedScenario& row, std::ostream* os) { *os << row.name; }

// Valid scenarios close to a bad one: each passes ParseScenario and Validate.
class AcceptedScenarioTest : public testing::TestWithParam<AcceptedScenario> {};

TEST_P(AcceptedScenarioTest, Valid) {
  const std::string text = GetParam().input();
  SCOPED_TRACE(text);
  EXPECT_NO_THROW(Validate(ParseScenario(text, "test.json")));
}

const AcceptedScenario kAccepted[] = {
    {"Base", Edit(Base, [](json&) {})},
    {"EveryKeyExample", Edit(EveryKey, [](json&) {})},
    {"ExplicitWeights", SmallWithWeights("1/2", "1/2", "1/2", "0.5")},
    // Directed, [1,2] and [2,1] are two different edges.
    {"BothDirectionsListed", Set(Base, "/edges", "[[1,2],[2,1]]")},
    {"MaliciousStrategyPositions", Set(Base, "/malicious/1/strategy", R"("positions")")},
    {"MaliciousTwoFacedWithSides",
     Set(Base, "/malicious/1", R"({"strategy": "two-faced", "up": [2, 3], "down": [4, 5]})")},
    {"FZero", Set(Base, "/f", "0")},
    {"FEqualToAgents", Set(Base, "/f", "5")},
    {"TauAtBound", Set(Base, "/tau", "10000000")},
    {"StepsTimesAgentsAtBound", Set(Base, "/steps", "922337203685477580")},
    {"StepsZero", Set(Base, "/steps", "0")},
    {"AlphaTLowerBoundary", Set(Base, {{"/T", R"("1/2")"}, {"/alpha", R"("9/4")"}})},
    {"AlphaTUpperBoundary", Set(Base, {{"/T", R"("1/2")"}, {"/alpha", R"("15/4")"}})},
    {"AlphaTInside", Set(Base, {{"/T", R"("1/2")"}, {"/alpha", R"("3")"}})},
    // Exact: as doubles these products are not on the boundary.
    {"AlphaTLowerBoundaryExact", Set(Base, {{"/T", "0.3"}, {"/alpha", R"("209/60")"}})},
    {"AlphaTUpperBoundaryExact", Set(Base, {{"/T", "0.3"}, {"/alpha", R"("391/60")"}})},
    {"AlphaTOverrideBelow",
     Set(Base,
         {{"/T", R"("1/2")"}, {"/alpha", R"("2.249")"}, {"/allow_alpha_T_violation", "true"}})},
    {"AlphaTOverrideAbove",
     Set(Base, {{"/T", R"("1/2")"}, {"/alpha", R"("100")"}, {"/allow_alpha_T_violation", "true"}})},
    {"AlphaTOverrideNoAlphaForT",
     Set(Base, {{"/T", "2"}, {"/alpha", R"("100")"}, {"/allow_alpha_T_violation", "true"}})},
    {"HistoryOfTauRows", Set(Base, {{"/tau", "2"}, {"/history", "[[1,2,3,4,5], [1,2,3,4,5]]"}})},
    // A delay equal to tau on an agent that updates at every step.
    {"DelayEqualToTau",
     Set(Base, {{"/tau", "3"}, {"/delays", R"([{"edge": [4,2], "delay": 3}])"}})},
    {"HeldPositionWithinTau",
     Set(Base, {{"/updates", R"({"2": {"period": 3, "offset": 2}})"}, {"/tau", "2"}})},
    {"EffectiveDelayFromHoldingWithinTau",
     Set(Base, {{"/updates", R"({"3": {"period": 3}})"}, {"/tau", "2"}})},
    // Only steps 0..steps-1 are computed: with steps = 2, k = 2 never uses it.
    {"EffectiveDelayBeyondTheLastStep",
     Set(Base, {{"/updates", R"({"3": {"period": 3}})"}, {"/tau", "1"}, {"/steps", "2"}})},
    {"EffectiveDelayWithSamplingWithinTau",
     Set(Base, {{"/updates", R"({"2": {"period": 2}})"},
                {"/delays", R"([{"edge": [4,2], "delay": 2}])"},
                {"/tau", "3"}})},
    {"EdgeSetSubgraph",
     Set(Base, "/edge_sets",
         R"([{"from": 0, "edges": [[1,2]]}, {"from": 4, "edges": [[2,1],[4,1]]}])")},
    {"EdgeSetPieceBeforeThePeriod",
     Set(Base, {{"/edge_sets", R"([{"from": 0, "edges": []}, {"from": 4, "edges": [[1,2]]}])"},
                {"/edge_set_period", "5"}})},
};

INSTANTIATE_TEST_SUITE_P(Validation, AcceptedScenarioTest, testing::ValuesIn(kAccepted),
                         RowName<AcceptedScenario>);

// Scenarios built in code, which ParseScenario cannot produce.

TEST(ValidateTest, FewerThanTwoAgents) {
  // ParseScenario already refuses "agents" < 2; Validate checks it too for
  // scenarios built in code.
  Scenario s = Parse(Base());
  s.graph = Digraph(1, {});
  try {
    Validate(s);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "agents");
    EXPECT_THAT(e.what(), HasSubstr("got 1"));
  }
}

TEST(ValidateTest, MaliciousAgentsNotDistinct) {
  Scenario s = Parse(Base());
  s.malicious.push_back(s.malicious[0]);  // agent 1 twice
  try {
    Validate(s);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "malicious.1");
    EXPECT_THAT(e.what(), HasSubstr("distinct"));
  }
}

TEST(ValidateTest, BadSchedulesBuiltInCode) {
  // ParseScenario refuses these already; Validate checks scenarios built in code.
  Scenario s = Parse(Base());
  s.updates[1].kind = UpdateSchedule::Kind::kPeriodic;
  s.updates[1].period = 0;
  EXPECT_EQ(ValidationField(s), "updates.2");
  s.updates[1].period = 3;
  s.updates[1].offset = 3;
  EXPECT_EQ(ValidationField(s), "updates.2");
  s.updates[1].offset = -1;
  EXPECT_EQ(ValidationField(s), "updates.2");
  s.updates[1] = UpdateSchedule{};
  s.updates[1].kind = UpdateSchedule::Kind::kTimes;
  s.updates[1].times = {0, 4, 4};
  EXPECT_EQ(ValidationField(s), "updates.2.times");
  s.updates.pop_back();  // four schedules for five agents
  EXPECT_EQ(ValidationField(s), "updates");
}

TEST(ValidateTest, ExplicitWeightsCountBuiltInCode) {
  Scenario s = ParseScenario(SmallWithWeights("1/2", "1/2", "1/2", "1/2")(), "test.json");
  s.edge_weights.pop_back();
  try {
    Validate(s);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "weights");
  }
}

// Model warnings.

TEST(ModelWarningsTest, FTotal) {
  json j = Base();
  EXPECT_THAT(ModelWarnings(Parse(j)), IsEmpty());  // 1 malicious, f = 1
  j["malicious"]["5"] = {{"positions", json::array({"0"})}};
  const std::vector<std::string> warnings = ModelWarnings(Parse(j));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("2 malicious agents exceed f = 1"));
  EXPECT_THAT(warnings[0], HasSubstr("f-total"));
  EXPECT_NO_THROW(Validate(Parse(j)));  // a warning, not an error
  j["f"] = 2;
  EXPECT_THAT(ModelWarnings(Parse(j)), IsEmpty());
}

// Malicious 1 and 2, f = 1. N2 = {1} (malicious itself), N3 = {1,2},
// N4 = {1,3}, N5 = {2,4}: only agent 3 has more than f malicious neighbours.
json FLocalScenario() {
  return json::parse(R"({"agents": 5, "edges": [[1,2],[1,3],[2,3],[1,4],[3,4],[2,5],[4,5]],
    "T": "0.3", "alpha": "3.67", "f": 1, "model": "f-local",
    "x0": [0,0,0,0,0], "v0": [0,0,0,0,0],
    "malicious": {"1": {"positions": ["1"]}, "2": {"positions": ["-1"]}},
    "steps": 3})");
}

TEST(ModelWarningsTest, FLocalWarnsForTheOverexposedAgentOnly) {
  const std::vector<std::string> warnings = ModelWarnings(Parse(FLocalScenario()));
  ASSERT_EQ(warnings.size(), 1u);  // no f-total warning although 2 > f
  EXPECT_THAT(warnings[0], HasSubstr("normal agent 3 has 2 malicious in-neighbours"));
  EXPECT_THAT(warnings[0], HasSubstr("f = 1"));
  EXPECT_NO_THROW(Validate(Parse(FLocalScenario())));
}

TEST(ModelWarningsTest, FLocalQuietWhenEveryNeighbourhoodHasAtMostF) {
  json j = FLocalScenario();
  // Replace (2,3) by (4,3): N3 = {1,4} has one malicious neighbour.
  j["edges"] = json::parse("[[1,2],[1,3],[4,3],[1,4],[3,4],[2,5],[4,5]]");
  EXPECT_THAT(ModelWarnings(Parse(j)), IsEmpty());
  // The same graph under f-total warns: 2 malicious in all.
  j["model"] = "f-total";
  EXPECT_EQ(ModelWarnings(Parse(j)).size(), 1u);
  // Back to the overexposed graph with f = 2: quiet.
  j = FLocalScenario();
  j["f"] = 2;
  EXPECT_THAT(ModelWarnings(Parse(j)), IsEmpty());
}

TEST(ModelWarningsTest, FLocalCountsEveryOverexposedAgent) {
  json j = FLocalScenario();
  // Add (2,4): now N4 = {1,2,3} has two malicious neighbours too.
  j["edges"].push_back(json::array({2, 4}));
  const std::vector<std::string> warnings = ModelWarnings(Parse(j));
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_THAT(warnings[0], HasSubstr("normal agent 3 has 2"));
  EXPECT_THAT(warnings[1], HasSubstr("normal agent 4 has 2"));
}

// Warnings on useless values. In Base the normal agents 2..5 receive 2, 3,
// 2 and 3 agents (edges [1,2],[4,2]; [2,3],[4,3],[5,3]; [1,4],[2,4];
// [1,5],[2,5],[4,5]).

TEST(UselessValueWarningsTest, QuietOnTheBase) {
  EXPECT_THAT(UselessValueWarnings(Parse(Base())), IsEmpty());
}

TEST(UselessValueWarningsTest, FAtLeastEveryNormalInDegree) {
  json j = Base();
  j["f"] = 2;  // agents 3 and 5 still use a neighbour
  EXPECT_THAT(UselessValueWarnings(Parse(j)), IsEmpty());
  j["f"] = 3;
  const std::vector<std::string> warnings = UselessValueWarnings(Parse(j));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("f: f = 3 is at least the in-degree of every normal agent "
                                     "(at most 3)"));
  EXPECT_NO_THROW(Validate(Parse(j)));  // a warning, not an error
  j["algorithm"] = "conventional";      // no trimming: f is not used
  EXPECT_THAT(UselessValueWarnings(Parse(j)), IsEmpty());
}

TEST(UselessValueWarningsTest, StepsZero) {
  json j = Base();
  j["steps"] = 0;
  const std::vector<std::string> warnings = UselessValueWarnings(Parse(j));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("steps: 0: no step is run"));
}

}  // namespace
}  // namespace dpmsr::test
