// Unit tests of the naive double engine (first steps computed by hand,
// with ties, f = 1 and 2, held samples, omissions, refused inputs), and the
// three engines of the differential check (crosscheck/differential.h) on the
// paper's scripted examples and on generated scenarios covering the whole
// scripted model.
#include "optimized/naive_engine.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "crosscheck/differential.h"
#include "model/graph_generator.h"
#include "model/input_error.h"
#include "model/random.h"
#include "model/scenario_json.h"
#include "test_support/examples.h"

namespace dpmsr {
namespace {

Scenario Parse(const std::string& json) { return ParseScenario(json, "test"); }

// Agent 1 (at 0, velocity v) receives agents 2..n at positions `others`;
// T = 1/2, alpha = 3, so h = T^2/2 = 1/8. Agents 2..n receive nothing and
// have v0 = 0.
NaiveEngine StarEngine(const std::vector<int>& others, int f, int v) {
  std::string edges, x0 = "0", v0 = std::to_string(v);
  for (size_t q = 0; q < others.size(); ++q) {
    edges += fmt::format("{}[{},1]", q > 0 ? "," : "", q + 2);
    x0 += fmt::format(",{}", others[q]);
    v0 += ",0";
  }
  return NaiveEngine(Parse(fmt::format(R"({{"agents": {}, "edges": [{}], "T": "1/2", "alpha": 3,
                                           "f": {}, "x0": [{}], "v0": [{}], "steps": 1}})",
                                       others.size() + 1, edges, f, x0, v0)));
}

std::vector<int> KeptNeighbours(const NaiveEngine& e, int i) {
  std::vector<int> out;
  for (const NaiveSample& s : e.kept(i)) out.push_back(s.neighbour);
  return out;
}

// Agents 2..6 at 2, 2, -1, 0, -1 (relative values, agent 1 is at 0), f = 1.
// Largest >= 0: 2 (agents 2 and 3 tie: agent 2 goes). Smallest <= 0: -1
// (agents 4 and 6 tie: agent 4 goes). Kept 3, 5, 6 with a = 1/4: u = (2 + 0
// - 1)/4 = 1/4, x_1[1] = h u = 1/32, v_1[1] = T u = 1/8.
TEST(NaiveEngineTest, FirstStepWithTiesByHandFOne) {
  NaiveEngine e = StarEngine({2, 2, -1, 0, -1}, 1, 0);
  e.Step();
  EXPECT_EQ(e.ignored(0), (std::vector<int>{1, 3}));
  EXPECT_EQ(KeptNeighbours(e, 0), (std::vector<int>{2, 4, 5}));
  for (const NaiveSample& s : e.kept(0)) {
    EXPECT_EQ(s.weight, 0.25);
    EXPECT_EQ(s.time, 0);
  }
  EXPECT_EQ(e.kept(0)[2].value, -1.0);
  EXPECT_EQ(e.missed(0), 0);
  EXPECT_TRUE(e.updated_last_step(0));
  EXPECT_EQ(e.position(0), 1.0 / 32);
  EXPECT_EQ(e.velocity(0), 1.0 / 8);
  EXPECT_EQ(e.position(1), 2.0);  // receives nothing, v = 0
}

// Agents 2..8 at 1, 3, -1, 1, -2, -1, 1, f = 2, v_1[0] = 1. Upper: 3 (agent
// 3), then the tied 1s in agent order: agent 2 goes, 5 and 8 stay. Lower:
// -2 (agent 6), then the tied -1s: agent 4 goes, 7 stays. Kept 5, 7, 8:
// u = (1 - 1 + 1)/4 - 3 = -11/4, x_1[1] = T v + h u = 1/2 - 11/32 = 5/32,
// v_1[1] = 1 - 11/8 = -3/8.
TEST(NaiveEngineTest, FirstStepWithTiesByHandFTwo) {
  NaiveEngine e = StarEngine({1, 3, -1, 1, -2, -1, 1}, 2, 1);
  e.Step();
  EXPECT_EQ(e.ignored(0), (std::vector<int>{1, 2, 3, 5}));
  EXPECT_EQ(KeptNeighbours(e, 0), (std::vector<int>{4, 6, 7}));
  EXPECT_EQ(e.position(0), 5.0 / 32);
  EXPECT_EQ(e.velocity(0), -3.0 / 8);
}

// Agents 2..5 at 0, 0, 4, -4, f = 2: upper drops 4 and agent 2's zero,
// lower drops -4 and the same zero, which goes once and is not replaced:
// agent 3's zero is kept, a = 1/2. u = 0 - 3 = -3, x_1[1] = 1/2 - 3/8 = 1/8,
// v_1[1] = 1 - 3/2 = -1/2.
TEST(NaiveEngineTest, ZeroTakenByBothRulesIsDroppedOnce) {
  NaiveEngine e = StarEngine({0, 0, 4, -4}, 2, 1);
  e.Step();
  EXPECT_EQ(e.ignored(0), (std::vector<int>{1, 3, 4}));
  ASSERT_EQ(e.kept(0).size(), 1u);
  EXPECT_EQ(e.kept(0)[0].neighbour, 2);
  EXPECT_EQ(e.kept(0)[0].weight, 0.5);
  EXPECT_EQ(e.position(0), 1.0 / 8);
  EXPECT_EQ(e.velocity(0), -0.5);
}

// Agent 1 updates at k = 0 and 3 only and samples agent 2 with delay 1; T =
// 1/4, alpha = 5, h = 1/32. At k = 0 it reads x-hat_2[-1] = 2 from the
// history: u = 2/2 = 1, x_1[1] = 1/32, v_1[1] = 1/4. At k = 1 it holds that
// sample against its own new position: u = (2 - 1/32)/2 - 5/4 = -17/64,
// x_1[2] = 1/32 + 1/16 - 17/2048 = 175/2048, v_1[2] = 1/4 - 17/256 = 47/256.
TEST(NaiveEngineTest, HeldDelayedSampleByHand) {
  NaiveEngine e(Parse(R"({"agents": 2, "edges": [[2,1]], "T": "1/4", "alpha": 5, "f": 0, "tau": 3,
                          "x0": [0, 1], "v0": [0, 0], "history": [[0, 2], [0, 2], [0, 2]],
                          "updates": {"1": {"times": [3]}},
                          "delays": [{"edge": [2, 1], "delay": 1}], "steps": 4})"));
  e.Step();
  ASSERT_EQ(e.kept(0).size(), 1u);
  EXPECT_EQ(e.kept(0)[0].time, -1);
  EXPECT_EQ(e.kept(0)[0].value, 2.0);
  EXPECT_EQ(e.position(0), 1.0 / 32);
  EXPECT_EQ(e.velocity(0), 0.25);
  e.Step();
  EXPECT_FALSE(e.updated_last_step(0));
  EXPECT_EQ(e.kept(0)[0].time, -1);
  EXPECT_EQ(e.position(0), 175.0 / 2048);
  EXPECT_EQ(e.velocity(0), 47.0 / 256);
  EXPECT_EQ(e.position_hat(0, 1), 1.0 / 32);
  EXPECT_THROW(e.position_hat(0, 3), std::out_of_range);
  e.Step();
  e.Step();
  EXPECT_TRUE(e.updated_last_step(0));
  EXPECT_EQ(e.kept(0)[0].time, 2);
}

// Agent 1 (malicious, at 100) omits at k = 0: agent 2 then trims f - 1 = 0
// values and keeps agent 3 although f = 1; at k = 1 it receives both and
// trims the malicious value.
TEST(NaiveEngineTest, OmissionsTrimFewer) {
  NaiveEngine e(Parse(R"({"agents": 3, "edges": [[1,2],[3,2]], "T": "1/4", "alpha": 5, "f": 1,
                          "x0": [100, 0, 50], "v0": [0, 0, 0],
                          "malicious": {"1": {"positions": [100, -20], "omit": [0]}},
                          "steps": 2})"));
  e.Step();
  EXPECT_EQ(e.missed(1), 1);
  EXPECT_TRUE(e.ignored(1).empty());
  EXPECT_EQ(KeptNeighbours(e, 1), (std::vector<int>{2}));
  EXPECT_EQ(e.position(0), 100.0);
  EXPECT_FALSE(e.updated_last_step(0));
  EXPECT_TRUE(e.kept(0).empty());
  e.Step();
  EXPECT_EQ(e.missed(1), 0);
  EXPECT_EQ(e.ignored(1), (std::vector<int>{0}));
  EXPECT_EQ(e.position(0), -20.0);
}

TEST(NaiveEngineTest, RefusesWhatDoubleCannotHold) {
  try {
    NaiveEngine e(Parse(R"({"agents": 2, "edges": [[1,2]], "T": "1/4", "alpha": 5, "f": 0,
                            "x0": ["1e400", 0], "v0": [0, 0], "steps": 1})"));
    FAIL() << "accepted 1e400";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "x0[1]");
  }
  // Two untrimmed malicious values of 1.5e308 overflow agent 3's sum.
  NaiveEngine e(Parse(R"({"agents": 3, "edges": [[1,3],[2,3]], "T": "1/4", "alpha": 5, "f": 0,
                          "x0": ["1.5e308", "1.5e308", 0], "v0": [0, 0, 0],
                          "malicious": {"1": {"positions": ["1.5e308"]},
                                        "2": {"positions": ["1.5e308"]}}, "steps": 1})"));
  try {
    e.Step();
    FAIL() << "no overflow reported";
  } catch (const std::overflow_error& err) {
    EXPECT_NE(std::string(err.what()).find("agent 3 at k = 1"), std::string::npos) << err.what();
  }
}

// The three engines agree on the first `steps` steps of `s`.
void ExpectAllAgree(const Scenario& s, int64_t steps) {
  const DifferentialResult r = RunDifferential(s, steps);
  EXPECT_EQ(r.outcome, DifferentialResult::Outcome::kAgree) << r.message;
  EXPECT_EQ(r.pair, DifferentialResult::Pair::kNone);
  EXPECT_EQ(r.steps_compared, steps);
  EXPECT_LE(r.naive_max_position_error, r.naive_final_position_bound);
  // The naive bound follows the fast one up to a term of relative size
  // gamma_K C per step (differential.h): over a few hundred steps it stays
  // within a factor 2 of it, and far below any decision margin.
  EXPECT_LE(r.final_position_bound, r.naive_final_position_bound);
  EXPECT_LE(r.naive_final_position_bound, 2 * r.final_position_bound + 0x1p-1000);
  EXPECT_LT(r.naive_final_position_bound, 1e-9);
}

// Every scripted example of examples/, every step: T = 0.3 and alpha = 3.67
// are not dyadic, so the bounds' conversion terms are exercised. Except
// that paper-async-complete converges so far that at k = 273 two values an
// agent compares are closer than the fast engine's bound (about 4e-12) and
// its decision legitimately differs (a near tie, which ends a comparison):
// it is compared over its first 250 steps.
TEST(ThreeEngineTest, PaperExamples) {
  int scripted = 0;
  for (const std::string& name : test::ExampleNames()) {
    const Scenario s = test::LoadExample(name);
    if (!s.IsScripted()) continue;
    SCOPED_TRACE(name);
    ++scripted;
    ExpectAllAgree(s, name == "paper-async-complete" ? 250 : s.steps);
  }
  EXPECT_GE(scripted, 5);
}

// The asynchronous example without the scenario format's update at k = 0:
// agents 1, 5 hold no sample (u = -alpha v) until their first update.
TEST(ThreeEngineTest, NoUpdateAtZero) {
  Scenario s = test::LoadExample("paper-async-dpmsr");
  for (UpdateSchedule& u : s.updates) u.at_zero = false;
  ExpectAllAgree(s, s.steps);
}

// A k-in graph on 40 agents (in-degree 5), decimal initial values, the
// paper's gains, two malicious agents with scripted (one non-dyadic)
// positions, and by variant: 0 synchronous with offsets delta; 1
// asynchronous, delays and omissions; 2 degree weights on a time-varying
// graph; 3 explicit weights with delays.
Scenario Generated(int f, uint64_t seed, int variant) {
  const int n = 40;
  Random random(seed);
  Scenario s;
  s.graph = KInDigraph(n, 5, seed);
  s.T = Rational(3, 10);
  s.alpha = Rational(367, 100);
  s.f = f;
  for (int i = 0; i < n; ++i) {
    s.x0.push_back(Rational(static_cast<long>(random.Below(2001)) - 1000, 100));
    s.v0.push_back(Rational(static_cast<long>(random.Below(201)) - 100, 10));
    s.delta.push_back(variant == 0 ? Rational(i % 3, 4) : Rational(0));
  }
  s.updates.assign(n, UpdateSchedule{});
  MaliciousAgent a, b;
  a.agent = 0;
  a.positions = {Rational(50), Rational(-50), Rational(1, 3)};
  b.agent = n / 2;
  b.positions = {Rational(7, 10)};
  if (variant == 1) b.omit_times = {2, 5, 6};
  s.malicious = {a, b};
  s.steps = 25;
  if (variant == 1) {
    for (int i = 1; i < n; i += 3) {
      if (s.IsMalicious(i)) continue;
      s.updates[i].kind = UpdateSchedule::Kind::kPeriodic;
      s.updates[i].period = 3;
      s.updates[i].offset = i % 3;
    }
    for (size_t e = 0; e < s.graph.edges().size(); e += 5)
      s.delays.push_back({s.graph.edges()[e], {1, 2}});
    s.tau = 4;  // hold 2 + delay 2
  }
  if (variant == 2) {
    s.weights = WeightPolicy::kDegree;
    std::vector<Edge> half;
    for (size_t e = 0; e < s.graph.edges().size(); e += 2) half.push_back(s.graph.edges()[e]);
    s.edge_sets = {{0, s.graph}, {3, Digraph(n, half)}};
    s.edge_set_period = 6;
  }
  if (variant == 3) {
    s.weights = WeightPolicy::kExplicit;
    for (const Edge& e : s.graph.edges())
      s.edge_weights.push_back(Rational(1, 2 * s.graph.in_degree(e.to)));
    for (size_t e = 0; e < s.graph.edges().size(); e += 4)
      s.delays.push_back({s.graph.edges()[e], {1}});
    s.tau = 1;
  }
  return s;
}

TEST(ThreeEngineTest, GeneratedScenarios) {
  for (int variant = 0; variant < 4; ++variant) {
    for (int f : {1, 2}) {
      for (uint64_t seed : {1, 2}) {
        SCOPED_TRACE(fmt::format("variant {}, f = {}, seed {}", variant, f, seed));
        const Scenario s = Generated(f, seed, variant);
        ExpectAllAgree(s, s.steps);
      }
    }
  }
}

}  // namespace
}  // namespace dpmsr
