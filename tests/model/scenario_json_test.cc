// The JSON scenario format (model/scenario_json.h): reading every key
// exactly, defaults, ToJson round trips, files and generated scenarios. The
// inputs it refuses are the rows of scenario_reader_errors_test.cc.
#include "model/scenario_json.h"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/input_error.h"
#include "model/scenario.h"
#include "model/validation.h"
#include "scenario_test_cases.h"
#include "test_support/examples.h"

namespace dpmsr::test {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

Rational Q(long p, long q = 1) { return Rational(BigInt(p), BigInt(q)); }

std::vector<Rational> Qs(std::initializer_list<Rational> values) { return values; }

std::vector<int> Neighbours(const Digraph& g, int i) {
  const auto span = g.in_neighbours(i);
  return {span.begin(), span.end()};
}

Scenario Parse(const json& j) { return ParseScenario(j.dump(), "test.json"); }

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
    EXPECT_EQ(a.updates[i].at_zero, b.updates[i].at_zero) << i;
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

TEST(ParseScenarioTest, EveryKeyExampleEveryField) {
  const Scenario s = ParseScenario(kEveryKeyExample, "every-key.json");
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
    const Scenario s = LoadExample(name);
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
  // overflows and the JSON library refuses it as a number (a row of
  // BadScenarioTest), so such values must be given as strings, which are
  // exact.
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

// Writing.

TEST(ToJsonTest, RoundTripEveryKeyExample) {
  const Scenario s = ParseScenario(kEveryKeyExample, "every-key.json");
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
    "updates": {"2": {"period": 3, "offset": 1, "at_zero": false}, "3": {"times": [0, 2, 4]}},
    "delays": [{"edge": [1,2], "delay": [0, 1]}, {"edge": [4,3], "delay": 1}],
    "edge_sets": [{"from": 0, "edges": [[1,2],[2,3]]}, {"from": 2, "edges": [[3,4]]}],
    "edge_set_period": 4,
    "allow_alpha_T_violation": true})",
                                   "sink.json");
  ASSERT_EQ(s.graph.num_edges(), 8);
  ASSERT_EQ(s.edge_sets[0].graph.num_edges(), 4);  // symmetrized as well
  // Agent 2 without the format's update at k = 0: 1, 4, 7, ...; agent 3's
  // listed times include 0 themselves.
  EXPECT_FALSE(s.updates[1].at_zero);
  EXPECT_FALSE(s.updates[1].IsUpdateTime(0));
  EXPECT_TRUE(s.updates[1].IsUpdateTime(1));
  EXPECT_TRUE(s.updates[2].at_zero);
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
  const json out = json::parse(ToJson(ParseScenario(kEveryKeyExample, "every-key.json")));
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

// Files.

TEST(LoadScenarioFileTest, MissingFile) {
  try {
    LoadScenarioFile("/nonexistent/dir/scenario.json");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/nonexistent/dir/scenario.json");
    EXPECT_THAT(e.what(), HasSubstr("cannot read: No such file or directory"));
  }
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

}  // namespace
}  // namespace dpmsr::test
