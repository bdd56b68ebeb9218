// Unit tests of the JSON scenario format (model/scenario_json.h): reading
// every field exactly, ToJson round trips, one test per validation error
// (each checking InputError::field() and, where the code quotes it, the
// offending value), and the f-total / f-local warnings.
#include "model/scenario_json.h"
#include "model/validation.h"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/scenario.h"
#include "test_support/examples.h"

namespace dpmsr {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using json = nlohmann::json;

Rational Q(long p, long q = 1) { return Rational(BigInt(p), BigInt(q)); }

std::vector<Rational> Qs(std::initializer_list<Rational> values) { return values; }

std::vector<int> Neighbours(const Digraph& g, int i) {
  const auto span = g.in_neighbours(i);
  return {span.begin(), span.end()};
}

// The example of issue 2, verbatim.
constexpr char kIssueExample[] = R"({"agents": 5,
 "edges": [[1,2],[1,4],[1,5],[2,1],[2,3],[2,4],[2,5],[4,1],[4,2],[4,3],[4,5],[5,3]],
 "undirected": false,
 "T": "0.3", "alpha": "3.67", "f": 1,
 "algorithm": "dp-msr",
 "weights": "kept",
 "x0": ["10","4","2.5","1","8"], "v0": ["0","-6","-5","1","4"],
 "delta": [0,0,0,0,0],
 "malicious": {"1": {"positions": ["10"]}},
 "updates": {"2": {"period": 12, "offset": 9}, "3": {"times": [0, 5, 11, 17, 23]}},
 "delays": [{"edge": [4, 2], "delay": 3}],
 "tau": 14,
 "steps": 24})";

// The paper's synchronous example for 10 steps: valid, and the starting
// point that each error test changes in one place.
json Base() {
  return json::parse(R"({"agents": 5,
    "edges": [[1,2],[1,4],[1,5],[2,1],[2,3],[2,4],[2,5],[4,1],[4,2],[4,3],[4,5],[5,3]],
    "T": "0.3", "alpha": "3.67", "f": 1,
    "x0": ["10","4","2.5","1","8"], "v0": ["0","-6","-5","1","4"],
    "malicious": {"1": {"positions": ["10"]}},
    "steps": 10})");
}

// Three agents: N1 = {2,3}, N2 = {1}, N3 = {1}; for explicit weights.
json Small() {
  return json::parse(R"({"agents": 3, "edges": [[2,1],[3,1],[1,2],[1,3]],
    "T": "0.3", "alpha": "3.67", "f": 0,
    "x0": ["0","1","2"], "v0": ["0","0","0"], "steps": 5})");
}

std::string Text(const json& j) { return j.dump(); }
std::string Text(const std::string& s) { return s; }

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

enum class Stage { kParse, kValidate };

// Expects ParseScenario (kParse) or, after a successful parse, Validate
// (kValidate) to throw an InputError naming `field` whose message contains
// `fragment`.
void ExpectInputError(Stage stage, const std::string& text, const std::string& field,
                      const std::string& fragment) {
  Scenario s;
  try {
    s = ParseScenario(text, "test.json");
  } catch (const InputError& e) {
    if (stage != Stage::kParse) {
      ADD_FAILURE() << "ParseScenario already rejected it: " << e.what();
      return;
    }
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(fragment));
    // Every message reads "FIELD: what is wrong".
    EXPECT_THAT(e.what(), ::testing::StartsWith(field + ": "));
    return;
  }
  if (stage == Stage::kParse) {
    ADD_FAILURE() << "ParseScenario accepted it";
    return;
  }
  try {
    Validate(s);
    ADD_FAILURE() << "Validate accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(fragment));
    EXPECT_THAT(e.what(), ::testing::StartsWith(field + ": "));
  }
}

#define EXPECT_PARSE_ERROR(input, field, fragment)                 \
  do {                                                             \
    SCOPED_TRACE("parse error expected");                          \
    ExpectInputError(Stage::kParse, Text(input), field, fragment); \
  } while (0)

#define EXPECT_VALIDATE_ERROR(input, field, fragment)                 \
  do {                                                                \
    SCOPED_TRACE("validation error expected");                        \
    ExpectInputError(Stage::kValidate, Text(input), field, fragment); \
  } while (0)

#define EXPECT_VALID(input)                                             \
  do {                                                                  \
    SCOPED_TRACE("valid scenario expected");                            \
    EXPECT_NO_THROW(Validate(ParseScenario(Text(input), "test.json"))); \
  } while (0)

// Same scenario, field by field.
void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.graph.num_agents(), b.graph.num_agents());
  EXPECT_EQ(a.graph.edges(), b.graph.edges());
  EXPECT_EQ(a.T, b.T);
  EXPECT_EQ(a.alpha, b.alpha);
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.algorithm, b.algorithm);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_EQ(a.edge_weights, b.edge_weights);
  EXPECT_EQ(a.x0, b.x0);
  EXPECT_EQ(a.v0, b.v0);
  EXPECT_EQ(a.delta, b.delta);
  EXPECT_EQ(a.history, b.history);
  ASSERT_EQ(a.malicious.size(), b.malicious.size());
  for (size_t m = 0; m < a.malicious.size(); ++m) {
    EXPECT_EQ(a.malicious[m].agent, b.malicious[m].agent);
    EXPECT_EQ(a.malicious[m].strategy, b.malicious[m].strategy);
    EXPECT_EQ(a.malicious[m].positions, b.malicious[m].positions);
    EXPECT_EQ(a.malicious[m].omit_times, b.malicious[m].omit_times);
  }
  ASSERT_EQ(a.updates.size(), b.updates.size());
  for (size_t i = 0; i < a.updates.size(); ++i) {
    EXPECT_EQ(a.updates[i].kind, b.updates[i].kind) << i;
    EXPECT_EQ(a.updates[i].period, b.updates[i].period) << i;
    EXPECT_EQ(a.updates[i].offset, b.updates[i].offset) << i;
    EXPECT_EQ(a.updates[i].times, b.updates[i].times) << i;
  }
  ASSERT_EQ(a.delays.size(), b.delays.size());
  for (size_t d = 0; d < a.delays.size(); ++d) {
    EXPECT_EQ(a.delays[d].edge, b.delays[d].edge);
    EXPECT_EQ(a.delays[d].delays, b.delays[d].delays);
  }
  EXPECT_EQ(a.tau, b.tau);
  EXPECT_EQ(a.steps, b.steps);
  ASSERT_EQ(a.edge_sets.size(), b.edge_sets.size());
  for (size_t p = 0; p < a.edge_sets.size(); ++p) {
    EXPECT_EQ(a.edge_sets[p].from, b.edge_sets[p].from);
    EXPECT_EQ(a.edge_sets[p].graph.num_agents(), b.edge_sets[p].graph.num_agents());
    EXPECT_EQ(a.edge_sets[p].graph.edges(), b.edge_sets[p].graph.edges());
  }
  EXPECT_EQ(a.edge_set_period, b.edge_set_period);
  EXPECT_EQ(a.allow_alpha_T_violation, b.allow_alpha_T_violation);
}

// ============================================================== reading

TEST(ParseScenarioTest, IssueExampleEveryField) {
  const Scenario s = ParseScenario(kIssueExample, "issue.json");
  EXPECT_EQ(s.num_agents(), 5);
  EXPECT_EQ(s.graph.num_edges(), 12);
  // N1 = {2,4}, N2 = {1,4}, N3 = {2,4,5}, N4 = {1,2}, N5 = {1,2,4}.
  EXPECT_THAT(Neighbours(s.graph, 0), ElementsAre(1, 3));
  EXPECT_THAT(Neighbours(s.graph, 1), ElementsAre(0, 3));
  EXPECT_THAT(Neighbours(s.graph, 2), ElementsAre(1, 3, 4));
  EXPECT_THAT(Neighbours(s.graph, 3), ElementsAre(0, 1));
  EXPECT_THAT(Neighbours(s.graph, 4), ElementsAre(0, 1, 3));
  EXPECT_EQ(s.T, Q(3, 10));
  EXPECT_EQ(s.alpha, Q(367, 100));
  EXPECT_EQ(s.f, 1);
  EXPECT_EQ(s.model, MaliciousModel::kFTotal);
  EXPECT_EQ(s.algorithm, Algorithm::kDpMsr);
  EXPECT_EQ(s.weights, WeightPolicy::kKept);
  EXPECT_THAT(s.edge_weights, IsEmpty());
  EXPECT_EQ(s.x0, Qs({Q(10), Q(4), Q(5, 2), Q(1), Q(8)}));
  EXPECT_EQ(s.v0, Qs({Q(0), Q(-6), Q(-5), Q(1), Q(4)}));
  EXPECT_EQ(s.delta, Qs({Q(0), Q(0), Q(0), Q(0), Q(0)}));
  // No "history": z[0] is x0 repeated for the tau = 14 steps before 0,
  // without materialising the rows.
  EXPECT_THAT(s.history, IsEmpty());
  for (int64_t l = 1; l <= 14; ++l) {
    for (int j = 0; j < 5; ++j) EXPECT_EQ(s.HistoryPosition(l, j), s.x0[j]);
  }
  ASSERT_EQ(s.malicious.size(), 1u);
  EXPECT_EQ(s.malicious[0].agent, 0);
  EXPECT_EQ(s.malicious[0].strategy, MaliciousAgent::Strategy::kPositions);
  EXPECT_EQ(s.malicious[0].positions, Qs({Q(10)}));
  EXPECT_THAT(s.malicious[0].omit_times, IsEmpty());
  EXPECT_TRUE(s.IsMalicious(0));
  EXPECT_FALSE(s.IsMalicious(1));
  ASSERT_EQ(s.updates.size(), 5u);
  EXPECT_EQ(s.updates[0].kind, UpdateSchedule::Kind::kEveryStep);
  EXPECT_EQ(s.updates[1].kind, UpdateSchedule::Kind::kPeriodic);
  EXPECT_EQ(s.updates[1].period, 12);
  EXPECT_EQ(s.updates[1].offset, 9);
  EXPECT_EQ(s.updates[2].kind, UpdateSchedule::Kind::kTimes);
  EXPECT_THAT(s.updates[2].times, ElementsAre(0, 5, 11, 17, 23));
  EXPECT_EQ(s.updates[3].kind, UpdateSchedule::Kind::kEveryStep);
  EXPECT_EQ(s.updates[4].kind, UpdateSchedule::Kind::kEveryStep);
  // Agent 2 updates at 0 (always), then 9, 21, 33, ...
  std::vector<int64_t> agent2;
  for (int64_t k = 0; k <= 33; ++k) {
    if (s.updates[1].IsUpdateTime(k)) agent2.push_back(k);
  }
  EXPECT_THAT(agent2, ElementsAre(0, 9, 21, 33));
  ASSERT_EQ(s.delays.size(), 1u);
  EXPECT_EQ(s.delays[0].edge, (Edge{3, 1}));  // agent 2 receives agent 4
  EXPECT_THAT(s.delays[0].delays, ElementsAre(3));
  EXPECT_EQ(s.tau, 14);
  EXPECT_EQ(s.steps, 24);
  EXPECT_THAT(s.edge_sets, IsEmpty());
  EXPECT_EQ(s.edge_set_period, 0);
  EXPECT_FALSE(s.allow_alpha_T_violation);
  EXPECT_TRUE(s.IsAsynchronous());
  EXPECT_NO_THROW(Validate(s));
  EXPECT_THAT(ModelWarnings(s), IsEmpty());
}

TEST(ParseScenarioTest, ExamplesDirectoryParsesAndValidates) {
  for (const char* name :
       {"paper-sync-dpmsr", "paper-sync-conventional", "paper-sync-not-robust"}) {
    SCOPED_TRACE(name);
    const Scenario s = test::LoadExample(name);
    EXPECT_NO_THROW(Validate(s));
    EXPECT_FALSE(s.IsAsynchronous());
    EXPECT_EQ(s.steps, 400);
  }
}

TEST(ParseScenarioTest, JsonNumbersAreReadExactlyFromTheirText) {
  const Scenario s = ParseScenario(R"({"agents": 5,
    "edges": [[1,2],[1,4],[1,5],[2,1],[2,3],[2,4],[2,5],[4,1],[4,2],[4,3],[4,5],[5,3]],
    "T": 0.3, "alpha": 3.67, "f": 1,
    "x0": [10, 4, 2.5, 1, 8e0], "v0": [0, -6, -5, 1, 4.0],
    "delta": [0.1, -0.25, 1e-3, 1E2, 123456789012345678901234567890]})",
                                   "numbers.json");
  EXPECT_EQ(s.T, Q(3, 10));  // not the double nearest 0.3
  EXPECT_EQ(s.alpha, Q(367, 100));
  EXPECT_EQ(s.x0, Qs({Q(10), Q(4), Q(5, 2), Q(1), Q(8)}));
  EXPECT_EQ(s.v0, Qs({Q(0), Q(-6), Q(-5), Q(1), Q(4)}));
  EXPECT_EQ(s.delta[0], Q(1, 10));
  EXPECT_EQ(s.delta[1], Q(-1, 4));
  EXPECT_EQ(s.delta[2], Q(1, 1000));
  EXPECT_EQ(s.delta[3], Q(100));
  // Beyond 64 bits, still exact.
  EXPECT_EQ(s.delta[4], Rational(BigInt(std::string("123456789012345678901234567890"))));
}

TEST(ParseScenarioTest, NumbersBeyondDoubleRange) {
  // 1e-400 underflows a double but is read exactly from its text; 1e400
  // overflows and the JSON library refuses it as a number (the message
  // quotes it), so such values must be given as strings, which are exact.
  BigInt p400 = 1;
  for (int k = 0; k < 400; ++k) p400 *= 10;
  const std::string t = "\"T\":\"0.3\"";
  std::string text = Base().dump();
  ASSERT_NE(text.find(t), std::string::npos);
  text.replace(text.find(t), t.size(), "\"T\":0.3,\"delta\":[1e-400,\"1e400\",\"-1e-400\",0,0]");
  const Scenario s = ParseScenario(text, "big.json");
  EXPECT_EQ(s.delta[0], Rational(BigInt(1), p400));
  EXPECT_EQ(s.delta[1], Rational(p400));
  EXPECT_EQ(s.delta[2], Rational(BigInt(-1), p400));
  std::string overflow = text;
  overflow.replace(overflow.find("\"1e400\""), 7, "1e400");
  EXPECT_PARSE_ERROR(overflow, "test.json", "1e400");
  // Beyond kMaxDecimalExponent even a string is refused, naming the field.
  text.replace(text.find("1e400"), 5, "1e99999");
  EXPECT_PARSE_ERROR(text, "delta[1]", "exceeds 4000");
}

TEST(ParseScenarioTest, NumbersAsStringsAndAsJsonNumbersAgree) {
  const Scenario as_numbers = ParseScenario(R"({"agents": 2, "edges": [[1,2],[2,1]],
    "T": 0.3, "alpha": 3.67, "f": 0, "x0": [0.19, -1.5e-3], "v0": [0.25, 0.0625]})",
                                            "a");
  const Scenario as_strings = ParseScenario(R"({"agents": 2, "edges": [[1,2],[2,1]],
    "T": "3/10", "alpha": "367/100", "f": 0, "x0": ["19/100", "-3/2000"],
    "v0": ["1/4", "1/16"]})",
                                            "b");
  ExpectSameScenario(as_numbers, as_strings);
  EXPECT_EQ(as_numbers.x0[0], Q(19, 100));
  EXPECT_EQ(as_numbers.v0[0], Q(1, 4));  // "0.25" is not octal 025 = 21
}

TEST(ParseScenarioTest, Undirected) {
  const Scenario s = ParseScenario(R"({"agents": 3, "edges": [[1,2],[2,3]],
    "undirected": true, "T": "0.3", "alpha": "3.67", "f": 0,
    "x0": [0,0,0], "v0": [0,0,0]})",
                                   "u");
  EXPECT_EQ(s.graph.num_edges(), 4);
  EXPECT_THAT(Neighbours(s.graph, 0), ElementsAre(1));     // N1 = {2}
  EXPECT_THAT(Neighbours(s.graph, 1), ElementsAre(0, 2));  // N2 = {1,3}
  EXPECT_THAT(Neighbours(s.graph, 2), ElementsAre(1));     // N3 = {2}
  // "undirected": false (the default) keeps the edges as given.
  const Scenario d = ParseScenario(R"({"agents": 3, "edges": [[1,2],[2,3]],
    "T": "0.3", "alpha": "3.67", "f": 0, "x0": [0,0,0], "v0": [0,0,0]})",
                                   "d");
  EXPECT_EQ(d.graph.num_edges(), 2);
  EXPECT_THAT(Neighbours(d.graph, 0), IsEmpty());
  EXPECT_THAT(Neighbours(d.graph, 1), ElementsAre(0));
  EXPECT_THAT(Neighbours(d.graph, 2), ElementsAre(1));
}

TEST(ParseScenarioTest, Defaults) {
  json j = Base();
  j.erase("malicious");
  j.erase("steps");
  const Scenario s = Parse(j);
  EXPECT_EQ(s.model, MaliciousModel::kFTotal);
  EXPECT_EQ(s.algorithm, Algorithm::kDpMsr);
  EXPECT_EQ(s.weights, WeightPolicy::kKept);
  EXPECT_EQ(s.delta, Qs({Q(0), Q(0), Q(0), Q(0), Q(0)}));
  EXPECT_EQ(s.tau, 0);
  EXPECT_THAT(s.history, IsEmpty());
  EXPECT_THAT(s.malicious, IsEmpty());
  EXPECT_THAT(s.delays, IsEmpty());
  ASSERT_EQ(s.updates.size(), 5u);
  for (const UpdateSchedule& u : s.updates) EXPECT_EQ(u.kind, UpdateSchedule::Kind::kEveryStep);
  EXPECT_EQ(s.steps, kStepsNotGiven);  // missing: the caller supplies it (--steps)
  EXPECT_FALSE(s.allow_alpha_T_violation);
  EXPECT_FALSE(s.IsAsynchronous());
}

TEST(ParseScenarioTest, OptionalKeys) {
  const Scenario s = ParseScenario(R"({"description": "anything",
    "agents": 3, "edges": [[2,1],[3,1],[1,2],[1,3]],
    "T": "0.3", "alpha": "3.67", "f": 1, "model": "f-local", "algorithm": "conventional",
    "weights": [{"edge": [3,1], "weight": "1/4"}, {"edge": [2,1], "weight": 0.5},
                {"edge": [1,2], "weight": "1/3"}, {"edge": [1,3], "weight": "0.2"}],
    "x0": [1,2,3], "v0": [0,0,0], "delta": ["1/2", 0, -1],
    "tau": 2, "history": [[4,5,6], ["7/2", 8, 9]],
    "malicious": {"3": {"strategy": "positions", "positions": [1, "2"], "omit": [2, 5]}},
    "delays": [{"edge": [2,1], "delay": [0, 2, 1]}],
    "edge_sets": [{"from": 0, "edges": [[2,1]]}, {"from": 3, "edges": [[1,2],[3,1]]}],
    "edge_set_period": 5,
    "allow_alpha_T_violation": true,
    "steps": 0})",
                                   "optional.json");
  EXPECT_EQ(s.model, MaliciousModel::kFLocal);
  EXPECT_EQ(s.algorithm, Algorithm::kConventional);
  EXPECT_EQ(s.weights, WeightPolicy::kExplicit);
  // One weight per edge, in the order of graph.edges(): (2,1) (3,1) (1,2) (1,3).
  EXPECT_EQ(s.edge_weights, Qs({Q(1, 2), Q(1, 4), Q(1, 3), Q(1, 5)}));
  EXPECT_EQ(s.delta, Qs({Q(1, 2), Q(0), Q(-1)}));
  ASSERT_EQ(s.history.size(), 2u);
  EXPECT_EQ(s.history[0], Qs({Q(4), Q(5), Q(6)}));     // x[-1]
  EXPECT_EQ(s.history[1], Qs({Q(7, 2), Q(8), Q(9)}));  // x[-2]
  ASSERT_EQ(s.malicious.size(), 1u);
  EXPECT_EQ(s.malicious[0].agent, 2);
  EXPECT_EQ(s.malicious[0].positions, Qs({Q(1), Q(2)}));
  EXPECT_THAT(s.malicious[0].omit_times, ElementsAre(2, 5));
  EXPECT_TRUE(s.malicious[0].OmitsAt(5));
  EXPECT_FALSE(s.malicious[0].OmitsAt(3));
  ASSERT_EQ(s.delays.size(), 1u);
  EXPECT_THAT(s.delays[0].delays, ElementsAre(0, 2, 1));
  EXPECT_EQ(s.delays[0].At(4), 2);  // 4 mod 3 = 1
  ASSERT_EQ(s.edge_sets.size(), 2u);
  EXPECT_EQ(s.edge_sets[1].from, 3);
  EXPECT_EQ(s.edge_set_period, 5);
  // G0[k]: k mod 5 in [0,3) -> piece 0, in [3,5) -> piece 1.
  EXPECT_EQ(GraphAt(s, 2).num_edges(), 1);
  EXPECT_EQ(GraphAt(s, 3).num_edges(), 2);
  EXPECT_EQ(GraphAt(s, 7).num_edges(), 1);
  EXPECT_EQ(GraphAt(s, 9).num_edges(), 2);
  EXPECT_TRUE(s.allow_alpha_T_violation);
  EXPECT_EQ(s.steps, 0);
  EXPECT_NO_THROW(Validate(s));
}

// ============================================================ ToJson

TEST(ToJsonTest, RoundTripIssueExample) {
  const Scenario s = ParseScenario(kIssueExample, "issue.json");
  const std::string text = ToJson(s);
  ExpectSameScenario(ParseScenario(text, "round-trip"), s);
  EXPECT_EQ(ToJson(ParseScenario(text, "round-trip")), text);
}

TEST(ToJsonTest, RoundTripEveryFeature) {
  const Scenario s = ParseScenario(R"({"agents": 4,
    "edges": [[1,2],[2,3],[3,4],[4,1]], "undirected": true,
    "T": 0.5, "alpha": "3", "f": 1, "model": "f-local", "algorithm": "conventional",
    "weights": [{"edge":[2,1],"weight":"1/3"}, {"edge":[4,1],"weight":"1/4"},
                {"edge":[1,2],"weight":"1/3"}, {"edge":[3,2],"weight":"1/3"},
                {"edge":[2,3],"weight":"1/3"}, {"edge":[4,3],"weight":"1/3"},
                {"edge":[1,4],"weight":"1/3"}, {"edge":[3,4],"weight":"1/5"}],
    "x0": ["1","2","3","-1/7"], "v0": [0, 0.5, "-1", 2], "delta": ["0","1","2","3"],
    "tau": 2, "history": [["1","2","3","4"], ["0","0","0","1/9"]],
    "malicious": {"4": {"strategy": "positions", "positions": ["5", "-5"], "omit": [1, 4]}},
    "updates": {"2": {"period": 3, "offset": 1}, "3": {"times": [0, 2, 4]}},
    "delays": [{"edge": [1,2], "delay": [0, 1]}, {"edge": [4,3], "delay": 1}],
    "edge_sets": [{"from": 0, "edges": [[1,2],[2,3]]}, {"from": 2, "edges": [[3,4]]}],
    "edge_set_period": 4,
    "allow_alpha_T_violation": true})",
                                   "sink.json");
  ASSERT_EQ(s.graph.num_edges(), 8);
  ASSERT_EQ(s.edge_sets[0].graph.num_edges(), 4);  // symmetrized as well
  const std::string text = ToJson(s);
  ExpectSameScenario(ParseScenario(text, "round-trip"), s);
  EXPECT_EQ(ToJson(ParseScenario(text, "round-trip")), text);
}

TEST(ToJsonTest, RoundTripDegreeWeightsAndDefaults) {
  json j = Base();
  j["weights"] = "degree";
  j["model"] = "f-total";
  j.erase("steps");
  const Scenario s = Parse(j);
  ExpectSameScenario(ParseScenario(ToJson(s), "round-trip"), s);
}

TEST(ToJsonTest, WritesExactStringsAndOneBasedAgents) {
  const json out = json::parse(ToJson(ParseScenario(kIssueExample, "issue.json")));
  EXPECT_EQ(out["agents"], 5);
  EXPECT_EQ(out["T"], "3/10");
  EXPECT_EQ(out["alpha"], "367/100");
  EXPECT_EQ(out["x0"], json::array({"10", "4", "5/2", "1", "8"}));
  EXPECT_EQ(out["v0"][1], "-6");
  // Edges sorted by receiver: the first is [2,1] (agent 1 receives agent 2).
  EXPECT_EQ(out["edges"][0], json::array({2, 1}));
  EXPECT_EQ(out["edges"].size(), 12u);
  EXPECT_EQ(out["malicious"]["1"]["positions"], json::array({"10"}));
  EXPECT_EQ(out["updates"]["2"]["period"], 12);
  EXPECT_EQ(out["updates"]["2"]["offset"], 9);
  EXPECT_EQ(out["delays"][0]["edge"], json::array({4, 2}));
  EXPECT_EQ(out["delays"][0]["delay"], 3);
  EXPECT_EQ(out["tau"], 14);
  EXPECT_EQ(out["steps"], 24);
  EXPECT_FALSE(out.contains("allow_alpha_T_violation"));
}

// ===================================================== parse errors

TEST(ParseErrorTest, MalformedJson) {
  EXPECT_PARSE_ERROR(std::string("{"), "test.json", "invalid JSON");
  EXPECT_PARSE_ERROR(std::string(""), "test.json", "invalid JSON");
  EXPECT_PARSE_ERROR(std::string(R"({"agents": 5,})"), "test.json", "invalid JSON");
  EXPECT_PARSE_ERROR(std::string(R"({"agents": 5} trailing)"), "test.json", "invalid JSON");
  EXPECT_PARSE_ERROR(std::string(R"({'agents': 5})"), "test.json", "invalid JSON");
  EXPECT_PARSE_ERROR(std::string(R"({"T": NaN})"), "test.json", "invalid JSON");
}

TEST(ParseErrorTest, NotAnObject) {
  EXPECT_PARSE_ERROR(std::string("[1, 2]"), "test.json", "expected an object");
  EXPECT_PARSE_ERROR(std::string("5"), "test.json", "expected an object");
}

TEST(ParseErrorTest, DuplicateKeyTopLevel) {
  std::string text = Base().dump();
  text.insert(1, R"("f": 1, )");  // "f" now appears twice
  EXPECT_PARSE_ERROR(text, "f", "twice");
}

TEST(ParseErrorTest, DuplicateKeyNested) {
  // The field is the full path of the repeated key.
  json j = Base();
  j.erase("malicious");
  std::string text = j.dump();
  text.insert(1, R"("malicious": {"1": {"positions": ["10"], "positions": ["9"]}}, )");
  EXPECT_PARSE_ERROR(text, "malicious.1.positions", "twice");
  text = j.dump();
  text.insert(1, R"("malicious": {"1": {"positions": ["10"]}, "1": {"positions": ["9"]}}, )");
  EXPECT_PARSE_ERROR(text, "malicious.1", "twice");
  text = j.dump();
  text.insert(1, R"("delays": [{"edge": [4,2], "delay": 0}, {"edge": [4,2], "edge": [1,2]}], )");
  EXPECT_PARSE_ERROR(text, "delays[1].edge", "twice");
  text = j.dump();
  text.insert(1, R"("history": [[{"a": 1, "a": 2}]], )");
  EXPECT_PARSE_ERROR(text, "history[0][0].a", "twice");
}

TEST(ParseErrorTest, UnknownKeyTopLevel) {
  json j = Base();
  j["stpes"] = 3;
  EXPECT_PARSE_ERROR(j, "stpes", "unknown key");
  j = Base();
  j["Alpha"] = "3.67";  // keys are case-sensitive
  EXPECT_PARSE_ERROR(j, "Alpha", "unknown key");
}

TEST(ParseErrorTest, UnknownKeyNested) {
  json j = Base();
  j["malicious"]["1"]["bogus"] = 1;
  EXPECT_PARSE_ERROR(j, "malicious.1.bogus", "unknown key");
  j = Base();
  j["updates"] = {{"2", {{"period", 2}, {"phase", 1}}}};
  EXPECT_PARSE_ERROR(j, "updates.2.phase", "unknown key");
  j = Base();
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": 0, "lag": 1}])");
  EXPECT_PARSE_ERROR(j, "delays[0].lag", "unknown key");
  j = Base();
  j["edge_sets"] = json::parse(R"([{"from": 0, "edges": [], "until": 4}])");
  EXPECT_PARSE_ERROR(j, "edge_sets[0].until", "unknown key");
  j = Small();
  j["weights"] = json::parse(R"([{"edge": [2,1], "weight": "1/2", "w": 1}])");
  EXPECT_PARSE_ERROR(j, "weights[0].w", "unknown key");
}

TEST(ParseErrorTest, MissingRequiredKeys) {
  for (const char* key : {"agents", "edges", "T", "alpha", "f", "x0", "v0"}) {
    SCOPED_TRACE(key);
    json j = Base();
    j.erase(key);
    EXPECT_PARSE_ERROR(j, key, "missing");
  }
}

TEST(ParseErrorTest, TooFewAgents) {
  for (int n : {1, 0, -3}) {
    json j = Base();
    j["agents"] = n;
    EXPECT_PARSE_ERROR(j, "agents", std::to_string(n) + " is outside [2,");
  }
  json j = Base();
  j["agents"] = "5";
  EXPECT_PARSE_ERROR(j, "agents", "expected an integer");
  j["agents"] = 2.5;
  EXPECT_PARSE_ERROR(j, "agents", "expected an integer");
}

TEST(ParseErrorTest, EdgeNamesUnknownAgent) {
  json j = Base();
  j["edges"] = json::parse("[[1,2],[6,1]]");
  EXPECT_PARSE_ERROR(j, "edges[1]", "edge [6,1] names an unknown agent (agents are 1..5)");
  j["edges"] = json::parse("[[0,1]]");
  EXPECT_PARSE_ERROR(j, "edges[0]", "edge [0,1] names an unknown agent");
  j["edges"] = json::parse("[[1,-2]]");
  EXPECT_PARSE_ERROR(j, "edges[0]", "edge [1,-2] names an unknown agent");
}

TEST(ParseErrorTest, MalformedEdge) {
  json j = Base();
  j["edges"] = json::parse("[[1,2,3]]");
  EXPECT_PARSE_ERROR(j, "edges[0]", "expected an edge [j, i]");
  j["edges"] = json::parse(R"([["1",2]])");
  EXPECT_PARSE_ERROR(j, "edges[0][0]", "expected an integer");
  j["edges"] = json::parse(R"({"1": 2})");
  EXPECT_PARSE_ERROR(j, "edges", "expected a list");
}

TEST(ParseErrorTest, SelfLoop) {
  json j = Base();
  j["edges"] = json::parse("[[1,2],[3,3]]");
  EXPECT_PARSE_ERROR(j, "edges", "edge [3,3] is a self-loop");
}

TEST(ParseErrorTest, DuplicateEdge) {
  json j = Base();
  j["edges"] = json::parse("[[1,2],[2,3],[1,2]]");
  EXPECT_PARSE_ERROR(j, "edges", "edge [1,2] is listed twice");
}

TEST(ParseErrorTest, DuplicateEdgeViaUndirected) {
  json j = Base();
  j["edges"] = json::parse("[[1,2],[2,1]]");
  EXPECT_VALID(j);  // directed: two different edges
  j["undirected"] = true;
  EXPECT_PARSE_ERROR(j, "edges", "is listed twice");
  EXPECT_PARSE_ERROR(j, "edges", "undirected");
}

TEST(ParseErrorTest, NonNumericValues) {
  json j = Base();
  j["x0"][1] = "abc";
  EXPECT_PARSE_ERROR(j, "x0[1]", "\"abc\" is not an exact number");
  j = Base();
  j["v0"][0] = true;
  EXPECT_PARSE_ERROR(j, "v0[0]", "expected a number, got true");
  j = Base();
  j["T"] = nullptr;
  EXPECT_PARSE_ERROR(j, "T", "expected a number, got null");
  j = Base();
  j["alpha"] = json::array({3});
  EXPECT_PARSE_ERROR(j, "alpha", "expected a number");
  j = Base();
  j["delta"] = "0";
  EXPECT_PARSE_ERROR(j, "delta", "expected a list");
  j = Base();
  j["x0"][4] = "1/0";
  EXPECT_PARSE_ERROR(j, "x0[4]", "the denominator is zero");
  j = Base();
  j["malicious"]["1"]["positions"] = json::array({"10", "ten"});
  EXPECT_PARSE_ERROR(j, "malicious.1.positions[1]", "\"ten\"");
}

TEST(ParseErrorTest, NonFiniteValues) {
  json j = Base();
  j["x0"][2] = "nan";
  EXPECT_PARSE_ERROR(j, "x0[2]", "\"nan\"");
  EXPECT_PARSE_ERROR(j, "x0[2]", "non-finite");
  j = Base();
  j["T"] = "inf";
  EXPECT_PARSE_ERROR(j, "T", "non-finite");
  j = Base();
  j["v0"][4] = "-Infinity";
  EXPECT_PARSE_ERROR(j, "v0[4]", "\"-Infinity\"");
  j = Base();
  j["alpha"] = "1e99999";
  EXPECT_PARSE_ERROR(j, "alpha", "exponent");
  j = Base();
  j["tau"] = 1;
  j["history"] = json::parse(R"([["1","2","NaN","4","5"]])");
  EXPECT_PARSE_ERROR(j, "history[0][2]", "non-finite");
}

TEST(ParseErrorTest, IntegerFieldsRejectNonIntegers) {
  json j = Base();
  j["f"] = "1";
  EXPECT_PARSE_ERROR(j, "f", "expected an integer");
  j["f"] = 1.5;
  EXPECT_PARSE_ERROR(j, "f", "expected an integer");
  j = Base();
  j["steps"] = "10";
  EXPECT_PARSE_ERROR(j, "steps", "expected an integer");
  j = Base();
  j["tau"] = 0.5;
  EXPECT_PARSE_ERROR(j, "tau", "expected an integer");
}

TEST(ParseErrorTest, EnumsAndBooleans) {
  json j = Base();
  j["model"] = "f-global";
  EXPECT_PARSE_ERROR(j, "model", "\"f-global\"");
  j = Base();
  j["algorithm"] = "msr";
  EXPECT_PARSE_ERROR(j, "algorithm", "\"msr\"");
  j = Base();
  j["weights"] = "uniform";
  EXPECT_PARSE_ERROR(j, "weights", "\"uniform\"");
  j = Base();
  j["undirected"] = "yes";
  EXPECT_PARSE_ERROR(j, "undirected", "true or false");
  j = Base();
  j["allow_alpha_T_violation"] = 1;
  EXPECT_PARSE_ERROR(j, "allow_alpha_T_violation", "true or false");
}

TEST(ParseErrorTest, MaliciousKeyNotAnAgent) {
  for (const char* key : {"6", "0", "x", "-1", "1.0"}) {
    SCOPED_TRACE(key);
    json j = Base();
    j["malicious"] = {{key, {{"positions", json::array({"10"})}}}};
    EXPECT_PARSE_ERROR(j, std::string("malicious.") + key,
                       std::string("\"") + key + "\" is not an agent number in 1..5");
  }
}

TEST(ParseErrorTest, MaliciousUnknownStrategy) {
  json j = Base();
  j["malicious"]["1"]["strategy"] = "random";
  EXPECT_PARSE_ERROR(j, "malicious.1.strategy", "expected \"positions\", got \"random\"");
  j["malicious"]["1"]["strategy"] = "positions";
  EXPECT_VALID(j);
}

TEST(ParseErrorTest, MaliciousWithoutPositions) {
  json j = Base();
  j["malicious"]["1"].erase("positions");
  EXPECT_PARSE_ERROR(j, "malicious.1.positions", "missing (required)");
  j = Base();
  j["malicious"]["1"] = "10";
  EXPECT_PARSE_ERROR(j, "malicious.1", "expected an object");
  j = Base();
  j["malicious"]["1"]["positions"] = "10";
  EXPECT_PARSE_ERROR(j, "malicious.1.positions", "expected a list");
  j = Base();
  j["malicious"] = json::array({1});
  EXPECT_PARSE_ERROR(j, "malicious", "expected an object");
}

TEST(ParseErrorTest, MaliciousOmitTimes) {
  json j = Base();
  j["malicious"]["1"]["omit"] = json::array({3, 3});
  EXPECT_PARSE_ERROR(j, "malicious.1.omit[1]", "strictly increasing");
  j["malicious"]["1"]["omit"] = json::array({-1});
  EXPECT_PARSE_ERROR(j, "malicious.1.omit[0]", "-1 is outside");
}

TEST(ParseErrorTest, UpdatesKeyNotAnAgent) {
  json j = Base();
  j["updates"] = {{"9", {{"period", 2}}}};
  EXPECT_PARSE_ERROR(j, "updates.9", "\"9\" is not an agent number in 1..5");
}

TEST(ParseErrorTest, UpdatePeriodZero) {
  json j = Base();
  j["updates"] = {{"2", {{"period", 0}}}};
  EXPECT_PARSE_ERROR(j, "updates.2.period", "0 is outside [1,");
  j["updates"] = {{"2", {{"period", -3}}}};
  EXPECT_PARSE_ERROR(j, "updates.2.period", "-3 is outside [1,");
}

TEST(ParseErrorTest, UpdateOffsetNotBelowPeriod) {
  json j = Base();
  j["updates"] = {{"2", {{"period", 3}, {"offset", 3}}}};
  EXPECT_PARSE_ERROR(j, "updates.2.offset", "3 is outside [0, 2]");
  j["updates"] = {{"2", {{"period", 3}, {"offset", -1}}}};
  EXPECT_PARSE_ERROR(j, "updates.2.offset", "-1 is outside [0, 2]");
  j["updates"] = {{"2", {{"period", 3}, {"offset", 2}}}};
  j["tau"] = 2;  // updates at 0, 2, 5, ...: at k = 4 it holds x[2]
  EXPECT_VALID(j);
  j["tau"] = 1;
  EXPECT_VALIDATE_ERROR(j, "tau", "agent 2 at time 4 uses a position sampled at time 2");
}

TEST(ParseErrorTest, UpdateTimesNotIncreasing) {
  json j = Base();
  j["updates"] = {{"2", {{"times", {0, 5, 5}}}}};
  EXPECT_PARSE_ERROR(j, "updates.2.times[2]", "strictly increasing");
  j["updates"] = {{"2", {{"times", {0, 5, 4}}}}};
  EXPECT_PARSE_ERROR(j, "updates.2.times[2]", "strictly increasing");
  j["updates"] = {{"2", {{"times", {-2, 5}}}}};
  EXPECT_PARSE_ERROR(j, "updates.2.times[0]", "-2 is outside");
}

TEST(ParseErrorTest, UpdateBothTimesAndPeriod) {
  json j = Base();
  j["updates"] = {{"2", {{"times", {0, 1}}, {"period", 2}}}};
  EXPECT_PARSE_ERROR(j, "updates.2", "not both");
  j["updates"] = {{"2", {{"times", {0, 1}}, {"offset", 0}}}};
  EXPECT_PARSE_ERROR(j, "updates.2", "not both");
  j["updates"] = {{"2", {{"offset", 1}}}};
  EXPECT_PARSE_ERROR(j, "updates.2", "needs \"period\" or \"times\"");
  j["updates"] = {{"2", json::object()}};
  EXPECT_PARSE_ERROR(j, "updates.2", "needs \"period\" or \"times\"");
}

TEST(ParseErrorTest, DelayOnANonEdge) {
  json j = Base();
  j["tau"] = 2;
  j["delays"] = json::parse(R"([{"edge": [3,1], "delay": 1}])");  // agent 3 sends to nobody
  EXPECT_PARSE_ERROR(j, "delays[0].edge", "(3,1) is not an edge of the graph");
  j["delays"] = json::parse(R"([{"edge": [9,1], "delay": 1}])");
  EXPECT_PARSE_ERROR(j, "delays[0].edge", "edge [9,1] names an unknown agent");
}

TEST(ParseErrorTest, MalformedDelays) {
  json j = Base();
  j["tau"] = 2;
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": 1}, {"edge": [4,2], "delay": 2}])");
  EXPECT_PARSE_ERROR(j, "delays[1].edge", "(4,2) has two delay entries");
  j["delays"] = json::parse(R"([{"edge": [4,2]}])");
  EXPECT_PARSE_ERROR(j, "delays[0].delay", "missing (required)");
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": []}])");
  EXPECT_PARSE_ERROR(j, "delays[0].delay", "empty");
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": "1"}])");
  EXPECT_PARSE_ERROR(j, "delays[0].delay", "expected an integer");
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": [1, 0.5]}])");
  EXPECT_PARSE_ERROR(j, "delays[0].delay[1]", "expected an integer");
  j["delays"] = json::parse(R"({"edge": [4,2], "delay": 1})");
  EXPECT_PARSE_ERROR(j, "delays", "expected a list");
}

TEST(ParseErrorTest, ExplicitWeightMissingForAnEdge) {
  json j = Small();
  // No weight for (1,3); edges are checked in the order (2,1) (3,1) (1,2) (1,3).
  j["weights"] = json::parse(R"([{"edge": [2,1], "weight": "1/2"}, {"edge": [3,1], "weight": "1/2"},
                                 {"edge": [1,2], "weight": "1/2"}])");
  EXPECT_PARSE_ERROR(j, "weights", "edge (1,3) has no weight");
}

TEST(ParseErrorTest, ExplicitWeightOnANonEdge) {
  json j = Small();
  j["weights"] = json::parse(R"([{"edge": [2,1], "weight": "1/2"}, {"edge": [3,1], "weight": "1/2"},
                                 {"edge": [1,2], "weight": "1/2"}, {"edge": [1,3], "weight": "1/2"},
                                 {"edge": [2,3], "weight": "1/2"}])");
  EXPECT_PARSE_ERROR(j, "weights[4].edge", "(2,3) is not an edge of the graph");
}

TEST(ParseErrorTest, MalformedExplicitWeights) {
  json j = Small();
  j["weights"] = json::parse(R"([[2,1,"1/2"]])");
  EXPECT_PARSE_ERROR(j, "weights[0]", "expected an object");
  j["weights"] =
      json::parse(R"([{"edge": [2,1], "weight": "1/2"}, {"edge": [2,1], "weight": "1/3"}])");
  EXPECT_PARSE_ERROR(j, "weights[1].edge", "(2,1) has two weights");
  j["weights"] = json::parse(R"([{"edge": [2,1]}])");
  EXPECT_PARSE_ERROR(j, "weights[0].weight", "missing (required)");
  j["weights"] = json::parse(R"([{"edge": [2,1], "weight": "half"}])");
  EXPECT_PARSE_ERROR(j, "weights[0].weight", "\"half\"");
  j["weights"] = json::parse(R"([{"edge": [2,1], "weight": "nan"}])");
  EXPECT_PARSE_ERROR(j, "weights[0].weight", "non-finite");
}

TEST(ParseErrorTest, MalformedEdgeSets) {
  json j = Base();
  j["edge_sets"] = json::parse(R"([{"edges": [[1,2]]}])");
  EXPECT_PARSE_ERROR(j, "edge_sets[0].from", "missing (required)");
  j["edge_sets"] = json::parse(R"([{"from": -1, "edges": [[1,2]]}])");
  EXPECT_PARSE_ERROR(j, "edge_sets[0].from", "-1 is outside");
  j["edge_sets"] = json::parse(R"([{"from": 0, "edges": [[2,2]]}])");
  EXPECT_PARSE_ERROR(j, "edge_sets[0].edges", "edge [2,2] is a self-loop");
  j["edge_sets"] = json::parse(R"([{"from": 0, "edges": [[1,7]]}])");
  EXPECT_PARSE_ERROR(j, "edge_sets[0].edges[0]", "unknown agent");
  j = Base();
  j["edge_sets"] = json::parse(R"([{"from": 0, "edges": [[1,2]]}])");
  j["edge_set_period"] = 0;
  EXPECT_PARSE_ERROR(j, "edge_set_period", "0 is outside [1,");
}

// ================================================ validation errors

TEST(ValidateTest, BaseScenarioIsValid) { EXPECT_VALID(Base()); }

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

TEST(ValidateTest, FNegative) {
  json j = Base();
  j["f"] = -1;
  EXPECT_VALIDATE_ERROR(j, "f", "must be >= 0, got -1");
  j["f"] = 0;
  EXPECT_VALID(j);
}

TEST(ValidateTest, TNotPositive) {
  json j = Base();
  j["T"] = "0";
  EXPECT_VALIDATE_ERROR(j, "T", "must be > 0, got 0");
  j["T"] = "-0.3";
  EXPECT_VALIDATE_ERROR(j, "T", "must be > 0, got -3/10");
}

TEST(ValidateTest, AlphaNotPositive) {
  json j = Base();
  j["alpha"] = 0;
  EXPECT_VALIDATE_ERROR(j, "alpha", "must be > 0, got 0");
  j["alpha"] = "-367/100";
  EXPECT_VALIDATE_ERROR(j, "alpha", "must be > 0, got -367/100");
}

// Condition eqn:alpha_T: 1 + T^2/2 <= alpha T <= 2 - T^2/2.
TEST(ValidateTest, AlphaTBoundariesAreAllowed) {
  json j = Base();
  // T = 1/2: T^2/2 = 1/8, so 9/8 <= alpha/2 <= 15/8, i.e. 9/4 <= alpha <= 15/4.
  j["T"] = "1/2";
  j["alpha"] = "9/4";
  EXPECT_VALID(j);
  j["alpha"] = "15/4";
  EXPECT_VALID(j);
  j["alpha"] = "3";
  EXPECT_VALID(j);
  // T = 3/10: T^2/2 = 9/200, so 209/200 <= 3 alpha / 10 <= 391/200, i.e.
  // 209/60 <= alpha <= 391/60. Exact: as doubles these products are not.
  j["T"] = 0.3;
  j["alpha"] = "209/60";
  EXPECT_VALID(j);
  j["alpha"] = "391/60";
  EXPECT_VALID(j);
}

TEST(ValidateTest, AlphaTViolatedBelow) {
  json j = Base();
  j["T"] = "1/2";
  j["alpha"] = "2.249";  // 2.249 / 2 = 1.1245 < 9/8
  EXPECT_VALIDATE_ERROR(j, "alpha", "eqn:alpha_T");
  EXPECT_VALIDATE_ERROR(j, "alpha", "T = 1/2, alpha = 2249/1000");
  EXPECT_VALIDATE_ERROR(j, "alpha", "allow_alpha_T_violation");
  // 3.4833333 * 0.3 = 1.04499999 < 1.045.
  j["T"] = "0.3";
  j["alpha"] = "3.4833333";
  EXPECT_VALIDATE_ERROR(j, "alpha", "eqn:alpha_T");
  // Small alpha: 1 * 0.3 = 0.3 < 1.045.
  j["alpha"] = "1";
  EXPECT_VALIDATE_ERROR(j, "alpha", "eqn:alpha_T");
}

TEST(ValidateTest, AlphaTViolatedAbove) {
  json j = Base();
  j["T"] = "1/2";
  j["alpha"] = "3.751";  // 3.751 / 2 = 1.8755 > 15/8
  EXPECT_VALIDATE_ERROR(j, "alpha", "eqn:alpha_T");
  EXPECT_VALIDATE_ERROR(j, "alpha", "alpha = 3751/1000");
  // 6.5166667 * 0.3 = 1.95500001 > 1.955.
  j["T"] = "0.3";
  j["alpha"] = "6.5166667";
  EXPECT_VALIDATE_ERROR(j, "alpha", "eqn:alpha_T");
  // T = 2: 1 + 2 = 3 > 2 - 2 = 0, no alpha satisfies the condition.
  j["T"] = 2;
  j["alpha"] = "3/4";
  EXPECT_VALIDATE_ERROR(j, "alpha", "eqn:alpha_T");
}

TEST(ValidateTest, AlphaTOverride) {
  json j = Base();
  j["T"] = "1/2";
  j["alpha"] = "2.249";
  j["allow_alpha_T_violation"] = true;
  EXPECT_VALID(j);
  j["alpha"] = "100";
  EXPECT_VALID(j);
  j["T"] = 2;
  EXPECT_VALID(j);
  j["allow_alpha_T_violation"] = false;
  EXPECT_VALIDATE_ERROR(j, "alpha", "eqn:alpha_T");
  // The override does not lift alpha > 0 or T > 0.
  j["allow_alpha_T_violation"] = true;
  j["alpha"] = 0;
  EXPECT_VALIDATE_ERROR(j, "alpha", "must be > 0");
}

TEST(ValidateTest, TauNegative) {
  json j = Base();
  j["tau"] = -1;
  EXPECT_VALIDATE_ERROR(j, "tau", "must be >= 0, got -1");
}

TEST(ValidateTest, StepsMissingOrNegative) {
  json j = Base();
  j.erase("steps");
  EXPECT_VALIDATE_ERROR(j, "steps", "missing");
  j["steps"] = -5;
  EXPECT_VALIDATE_ERROR(j, "steps", "must be >= 0, got -5");
  j["steps"] = -1;  // written explicitly: out of range, not "missing"
  EXPECT_VALIDATE_ERROR(j, "steps", "must be >= 0, got -1");
  j["steps"] = 0;
  EXPECT_VALID(j);
}

TEST(ValidateTest, WrongLengthX0) {
  json j = Base();
  j["x0"].erase(4);
  EXPECT_VALIDATE_ERROR(j, "x0", "has 4 entries, expected one per agent (5)");
  j["x0"] = json::array({1, 2, 3, 4, 5, 6});
  EXPECT_VALIDATE_ERROR(j, "x0", "has 6 entries");
}

TEST(ValidateTest, WrongLengthV0) {
  json j = Base();
  j["v0"] = json::array();
  EXPECT_VALIDATE_ERROR(j, "v0", "has 0 entries, expected one per agent (5)");
}

TEST(ValidateTest, WrongLengthDelta) {
  json j = Base();
  j["delta"] = json::array({0, 0, 0});
  EXPECT_VALIDATE_ERROR(j, "delta", "has 3 entries, expected one per agent (5)");
}

TEST(ValidateTest, WrongHistory) {
  json j = Base();
  j["tau"] = 2;
  j["history"] = json::parse(R"([[1,2,3,4,5]])");
  EXPECT_VALIDATE_ERROR(j, "history", "has 1 rows, expected tau = 2 rows");
  j["history"] = json::parse(R"([[1,2,3,4,5], [1,2,3,4]])");
  EXPECT_VALIDATE_ERROR(j, "history[1]", "has 4 entries, expected 5");
  j["history"] = json::parse(R"([[1,2,3,4,5], [1,2,3,4,5]])");
  EXPECT_VALID(j);
  j["tau"] = 0;  // a history without tau
  EXPECT_VALIDATE_ERROR(j, "history", "has 2 rows, expected tau = 0 rows");
}

TEST(ValidateTest, MaliciousEmptyPositions) {
  json j = Base();
  j["malicious"]["1"]["positions"] = json::array();
  EXPECT_VALIDATE_ERROR(j, "malicious.1.positions", "the list is empty");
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
  // From a file, a key with a leading zero ("01", which would name agent 1
  // a second time) is not an agent number.
  json j = Base();
  j["malicious"]["01"] = {{"positions", json::array({"9"})}};
  EXPECT_PARSE_ERROR(j, "malicious.01", "not an agent number");
}

TEST(ValidateTest, UpdatesForAMaliciousAgent) {
  json j = Base();
  j["updates"] = {{"1", {{"period", 2}}}};
  EXPECT_VALIDATE_ERROR(j, "updates.1", "agent is malicious");
  j["updates"] = {{"1", {{"times", {0, 3}}}}};
  EXPECT_VALIDATE_ERROR(j, "updates.1", "agent is malicious");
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

TEST(ValidateTest, NegativeDelay) {
  json j = Base();
  j["tau"] = 3;
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": -1}])");
  EXPECT_VALIDATE_ERROR(j, "delays (4,2)", "delay -1 is outside [0, tau = 3]");
}

TEST(ValidateTest, DelayAboveTau) {
  json j = Base();
  j["tau"] = 3;
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": 4}])");
  EXPECT_VALIDATE_ERROR(j, "delays (4,2)", "delay 4 is outside [0, tau = 3]");
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": [0, 1, 5]}])");
  EXPECT_VALIDATE_ERROR(j, "delays (4,2)", "delay 5 is outside [0, tau = 3]");
  // A delay equal to tau on an agent that updates at every step is fine.
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": 3}])");
  EXPECT_VALID(j);
  // No tau at all: every delay must be 0.
  j.erase("tau");
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": 1}])");
  EXPECT_VALIDATE_ERROR(j, "delays (4,2)", "delay 1 is outside [0, tau = 0]");
}

TEST(ValidateTest, EffectiveDelayFromHoldingBetweenUpdates) {
  // Agent 3 updates at 0, 3, 6, ...: at k = 2 it still uses the positions
  // sampled at 0, two steps old, more than tau = 1.
  json j = Base();
  j["updates"] = {{"3", {{"period", 3}}}};
  j["tau"] = 1;
  EXPECT_VALIDATE_ERROR(j, "tau",
                        "agent 3 at time 2 uses a position sampled at time 0: effective delay 2 "
                        "exceeds tau = 1");
  j["tau"] = 2;
  EXPECT_VALID(j);
  // Only steps 0..steps-1 are computed: with steps = 2, k = 2 never uses it.
  j["tau"] = 1;
  j["steps"] = 2;
  EXPECT_VALID(j);
}

TEST(ValidateTest, EffectiveDelayAddsTheSamplingDelay) {
  // Agent 2 updates at even k and samples agent 4 with delay 2: at k = 1 it
  // uses x_4[-2], three steps old.
  json j = Base();
  j["updates"] = {{"2", {{"period", 2}}}};
  j["delays"] = json::parse(R"([{"edge": [4,2], "delay": 2}])");
  j["tau"] = 2;
  EXPECT_VALIDATE_ERROR(j, "tau",
                        "agent 2 at time 1 uses a position sampled at time -2 (from agent 4): "
                        "effective delay 3 exceeds tau = 2");
  j["tau"] = 3;
  EXPECT_VALID(j);
}

TEST(ValidateTest, EffectiveDelayOfTheIssueExample) {
  // Agent 2 updates at 0, 9, 21 with delay 3 from agent 4: from k = 9 on it
  // holds x_4[6] until k = 20, which is 14 steps old. tau = 14 is exactly
  // enough, tau = 13 is not.
  json j = json::parse(kIssueExample);
  EXPECT_VALID(j);
  j["tau"] = 13;
  EXPECT_VALIDATE_ERROR(j, "tau",
                        "agent 2 at time 20 uses a position sampled at time 6 (from agent 4): "
                        "effective delay 14 exceeds tau = 13");
}

TEST(ValidateTest, ExplicitWeightsValid) {
  json j = Small();
  // Row sums: agent 1: 1/2 + 1/2 = 1 (allowed), agents 2 and 3: 1/2.
  j["weights"] = json::parse(R"([{"edge": [2,1], "weight": "1/2"}, {"edge": [3,1], "weight": "1/2"},
                                 {"edge": [1,2], "weight": "1/2"}, {"edge": [1,3], "weight": "0.5"}])");
  EXPECT_VALID(j);
}

TEST(ValidateTest, ExplicitWeightNotInOpenUnitInterval) {
  for (const char* w : {"0", "1", "-1/2", "3/2"}) {
    SCOPED_TRACE(w);
    json j = Small();
    j["weights"] =
        json::parse(R"([{"edge": [2,1], "weight": "1/4"}, {"edge": [3,1], "weight": "1/4"},
                                   {"edge": [1,2], "weight": "1/4"}, {"edge": [1,3], "weight": "1/4"}])");
    j["weights"][2]["weight"] = w;
    EXPECT_VALIDATE_ERROR(j, "weights",
                          std::string("a_ij for edge (1,2) is ") + w + ", outside (0, 1)");
  }
}

TEST(ValidateTest, ExplicitWeightsRowSumAboveOne) {
  json j = Small();
  j["weights"] = json::parse(R"([{"edge": [2,1], "weight": "1/2"}, {"edge": [3,1], "weight": "2/3"},
                                 {"edge": [1,2], "weight": "1/2"}, {"edge": [1,3], "weight": "1/2"}])");
  EXPECT_VALIDATE_ERROR(j, "weights", "the weights into agent 1 sum to 7/6 > 1");
}

TEST(ValidateTest, ExplicitWeightsCountBuiltInCode) {
  json j = Small();
  j["weights"] = json::parse(R"([{"edge": [2,1], "weight": "1/2"}, {"edge": [3,1], "weight": "1/2"},
                                 {"edge": [1,2], "weight": "1/2"}, {"edge": [1,3], "weight": "1/2"}])");
  Scenario s = Parse(j);
  s.edge_weights.pop_back();
  try {
    Validate(s);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "weights");
  }
}

TEST(ValidateTest, EdgeSetNotASubgraph) {
  json j = Base();
  j["edge_sets"] =
      json::parse(R"([{"from": 0, "edges": [[1,2]]}, {"from": 4, "edges": [[2,1],[3,1]]}])");
  EXPECT_VALIDATE_ERROR(j, "edge_sets[1].edges", "(3,1) is not an edge of \"edges\"");
  j["edge_sets"][1]["edges"] = json::parse("[[2,1],[4,1]]");
  EXPECT_VALID(j);
}

TEST(ValidateTest, EdgeSetFirstPieceNotAtZero) {
  json j = Base();
  j["edge_sets"] = json::parse(R"([{"from": 2, "edges": [[1,2]]}])");
  EXPECT_VALIDATE_ERROR(j, "edge_sets[0].from", "the first piece must start at 0");
}

TEST(ValidateTest, EdgeSetFromNotIncreasing) {
  json j = Base();
  j["edge_sets"] = json::parse(R"([{"from": 0, "edges": []}, {"from": 5, "edges": []},
                                   {"from": 5, "edges": [[1,2]]}])");
  EXPECT_VALIDATE_ERROR(j, "edge_sets[2].from", "strictly increasing");
  j["edge_sets"][2]["from"] = 3;
  EXPECT_VALIDATE_ERROR(j, "edge_sets[2].from", "strictly increasing");
}

TEST(ValidateTest, EdgeSetPeriodWithoutEdgeSets) {
  json j = Base();
  j["edge_set_period"] = 4;
  EXPECT_VALIDATE_ERROR(j, "edge_set_period", "given without \"edge_sets\"");
}

TEST(ValidateTest, EdgeSetPieceStartsAfterThePeriod) {
  json j = Base();
  j["edge_sets"] = json::parse(R"([{"from": 0, "edges": []}, {"from": 4, "edges": [[1,2]]}])");
  j["edge_set_period"] = 4;
  EXPECT_VALIDATE_ERROR(j, "edge_sets[1].from", "edge_set_period = 4");
  j["edge_set_period"] = 5;
  EXPECT_VALID(j);
}

// ================================================== model warnings

TEST(ModelWarningsTest, FTotal) {
  json j = Base();
  EXPECT_THAT(ModelWarnings(Parse(j)), IsEmpty());  // 1 malicious, f = 1
  j["malicious"]["5"] = {{"positions", json::array({"0"})}};
  const std::vector<std::string> warnings = ModelWarnings(Parse(j));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("2 malicious agents exceed f = 1"));
  EXPECT_THAT(warnings[0], HasSubstr("f-total"));
  EXPECT_VALID(j);  // a warning, not an error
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
  EXPECT_VALID(FLocalScenario());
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

// =============================================================== files

TEST(LoadScenarioFileTest, MissingFile) {
  try {
    LoadScenarioFile("/nonexistent/dir/scenario.json");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/nonexistent/dir/scenario.json");
    EXPECT_THAT(e.what(), HasSubstr("cannot read: No such file or directory"));
  }
}

// Generated graphs and initial states (for runs too large to list).
json Generated() {
  return json::parse(R"({"graph": {"generator": "k-in", "agents": 50, "k": 4, "seed": 3},
    "T": "1/4", "alpha": 5, "f": 1,
    "x0": {"generator": "uniform", "lo": -2, "hi": 6, "seed": 9},
    "v0": {"generator": "constant", "value": "1/2"}, "steps": 3})");
}

TEST(GeneratedScenarioTest, GraphAndValuesFromGenerators) {
  const Scenario s = Parse(Generated());
  ASSERT_EQ(s.num_agents(), 50);
  EXPECT_EQ(s.graph.num_edges(), 200);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(s.graph.in_degree(i), 4);
  // x0: lo + (hi - lo) m / 2^20 = -2 + m / 2^17, m in 0..2^20.
  ASSERT_EQ(s.x0.size(), 50u);
  bool spread = false;
  for (const Rational& x : s.x0) {
    EXPECT_GE(x, Q(-2));
    EXPECT_LE(x, Q(6));
    const Rational m = (x + 2) * Q(131072);
    EXPECT_EQ(denominator(m), 1) << FormatExact(x);
    spread = spread || x != s.x0[0];
  }
  EXPECT_TRUE(spread);
  EXPECT_EQ(s.v0, std::vector<Rational>(50, Q(1, 2)));
  EXPECT_NO_THROW(Validate(s));
  // The same spec gives the same scenario; another seed another one.
  EXPECT_EQ(ToJson(Parse(Generated())), ToJson(s));
  json other = Generated();
  other["x0"]["seed"] = 10;
  EXPECT_NE(Parse(other).x0, s.x0);
}

TEST(GeneratedScenarioTest, Errors) {
  json j = Generated();
  j["agents"] = 50;
  EXPECT_PARSE_ERROR(j, "graph", "not both");
  j = Generated();
  j["graph"]["k"] = 50;
  EXPECT_PARSE_ERROR(j, "graph.k", "cannot receive itself");
  j = Generated();
  j["graph"]["generator"] = "small-world";
  EXPECT_PARSE_ERROR(j, "graph.generator", "expected \"k-in\", got \"small-world\"");
  j = Generated();
  j["graph"]["seed"] = -1;
  EXPECT_PARSE_ERROR(j, "graph.seed", "-1 is outside [0,");
  j = Generated();
  j["x0"]["hi"] = -3;
  EXPECT_PARSE_ERROR(j, "x0.hi", "below lo");
  j = Generated();
  j["x0"]["generator"] = "gauss";
  EXPECT_PARSE_ERROR(j, "x0.generator", "constant");
  j = Generated();
  j["v0"].erase("value");
  EXPECT_PARSE_ERROR(j, "v0.value", "missing");
  j = Generated();
  j["x0"]["mean"] = 0;
  EXPECT_PARSE_ERROR(j, "x0.mean", "unknown key");
}

}  // namespace
}  // namespace dpmsr
