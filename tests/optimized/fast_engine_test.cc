// Unit tests of the fast double engine: hand-computed steps and trimming
// decisions, agreement with the exact engine on the paper's examples, and
// the behaviour on values near the limits of double.
#include "optimized/fast_engine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <omp.h>

#include "crosscheck/differential.h"
#include "model/graph_generator.h"
#include "model/input_error.h"
#include "model/scenario_json.h"
#include "optimized/forward_error.h"
#include "reference/exact_engine.h"
#include "test_support/examples.h"

namespace dpmsr {
namespace {

Scenario Parse(const std::string& json) { return ParseScenario(json, "test"); }

Scenario Example(const std::string& name) { return test::LoadExample(name); }

// Two agents that see each other, no trimming, T = 1/2, alpha = 3 (alpha T =
// 3/2 in [9/8, 15/8]). By hand: a_12 = a_21 = 1/2 (one neighbour kept);
// u_1 = (1 - 0)/2 = 1/2, x_1[1] = 0 + 0 + (1/8)(1/2) = 1/16, v_1[1] = 1/4;
// u_2 = -1/2, x_2[1] = 15/16, v_2[1] = -1/4. Step 2: u_1 = (15/16 - 1/16)/2
// - 3/4 = -5/16, x_1[2] = 1/16 + 1/8 - 5/128 = 19/128, v_1[2] = 1/4 - 5/32
// = 3/32. All dyadic, so the double engine must be exact.
TEST(FastEngineTest, TwoAgentStepsByHand) {
  FastEngine e(Parse(R"({"agents": 2, "edges": [[1,2],[2,1]], "T": "1/2", "alpha": 3, "f": 0,
                         "x0": [0, 1], "v0": [0, 0], "steps": 2})"));
  e.Step();
  EXPECT_EQ(e.k(), 1);
  EXPECT_EQ(e.position(0), 1.0 / 16);
  EXPECT_EQ(e.velocity(0), 0.25);
  EXPECT_EQ(e.position(1), 15.0 / 16);
  EXPECT_EQ(e.velocity(1), -0.25);
  ASSERT_EQ(e.kept(0).size(), 1u);
  EXPECT_EQ(e.kept(0)[0].neighbour, 1);
  EXPECT_EQ(e.kept(0)[0].weight, 0.5);
  e.Step();
  EXPECT_EQ(e.position(0), 19.0 / 128);
  EXPECT_EQ(e.velocity(0), 3.0 / 32);
  EXPECT_EQ(e.position_hat(0, 1), 1.0 / 16);  // still in the ring
}

// Agent 1 at 0 receives agents 2..n at the given positions; returns the
// neighbours it ignores at k = 0 (0-based).
std::vector<int> IgnoredAtFirstStep(const std::string& positions, int f) {
  const int n = 1 + static_cast<int>(std::count(positions.begin(), positions.end(), ',')) + 1;
  std::string edges;
  for (int j = 2; j <= n; ++j) edges += (j > 2 ? "," : "") + fmt::format("[{},1]", j);
  std::string zeros;
  for (int j = 1; j <= n; ++j) zeros += j > 1 ? ",0" : "0";
  FastEngine e(Parse(fmt::format(R"({{"agents": {}, "edges": [{}], "T": "1/4", "alpha": 5, "f": {},
                                     "x0": [0,{}], "v0": [{}], "steps": 1}})",
                                 n, edges, f, positions, zeros)));
  e.Step();
  return e.ignored(0);
}

// The step-2 rule by hand (agents 0-based: neighbour q+1 has the q-th value).
TEST(FastEngineTest, TrimmingRuleByHand) {
  // Values 0, 0, 1, 1, -1 and f = 1: the largest >= 0 is 1 (tie: agent 4
  // before 5), the smallest <= 0 is -1.
  EXPECT_EQ(IgnoredAtFirstStep("0,0,1,1,-1", 1), (std::vector<int>{3, 5}));
  // f = 2: both 1s; -1 and then the first 0 (agent 2).
  EXPECT_EQ(IgnoredAtFirstStep("0,0,1,1,-1", 2), (std::vector<int>{1, 3, 4, 5}));
  // All zero, f = 1: both rules pick agent 2; it is dropped once and
  // nothing else is dropped in its place.
  EXPECT_EQ(IgnoredAtFirstStep("0,0,0", 1), (std::vector<int>{1}));
  // Fewer than f values on a side: all of them go; the zero is on both.
  EXPECT_EQ(IgnoredAtFirstStep("0,5", 2), (std::vector<int>{1, 2}));
  // Larger f than neighbours (f = n = 4, the largest f): everything is dropped.
  EXPECT_EQ(IgnoredAtFirstStep("3,-2,7", 4), (std::vector<int>{1, 2, 3}));
  // Many values: the two largest and two smallest of 9, ties by agent.
  EXPECT_EQ(IgnoredAtFirstStep("4,-3,4,2,-3,-3,9,0,1", 2), (std::vector<int>{1, 2, 5, 7}));
}

TEST(FastEngineTest, KeptWeightsAndHeldSamples) {
  // Agent 1 updates at k = 0 and 3 only and samples agent 2 with delay 1:
  // at k = 0 it reads x-hat_2[-1] from history; it holds that until k = 3.
  FastEngine e(Parse(R"({"agents": 2, "edges": [[2,1]], "T": "1/4", "alpha": 5, "f": 0, "tau": 3,
                         "x0": [0, 1], "v0": [0, 0], "history": [[0, 2], [0, 2], [0, 2]],
                         "updates": {"1": {"times": [3]}},
                         "delays": [{"edge": [2, 1], "delay": 1}], "steps": 4})"));
  e.Step();
  ASSERT_EQ(e.kept(0).size(), 1u);
  EXPECT_EQ(e.kept(0)[0].time, -1);
  EXPECT_EQ(e.kept(0)[0].value, 2.0);
  EXPECT_TRUE(e.updated_last_step(0));
  e.Step();
  EXPECT_FALSE(e.updated_last_step(0));
  EXPECT_EQ(e.kept(0)[0].time, -1);
  e.Step();
  e.Step();
  EXPECT_TRUE(e.updated_last_step(0));
  EXPECT_EQ(e.kept(0)[0].time, 2);
}

TEST(FastEngineTest, OmissionsTrimFewer) {
  // Agent 1 (malicious, at 100) omits at k = 0; agent 2 then trims f - 1 = 0
  // values and keeps agent 3 (value 50) although f = 1.
  FastEngine e(Parse(R"({"agents": 3, "edges": [[1,2],[3,2]], "T": "1/4", "alpha": 5, "f": 1,
                         "x0": [100, 0, 50], "v0": [0, 0, 0],
                         "malicious": {"1": {"positions": [100], "omit": [0]}}, "steps": 2})"));
  e.Step();
  EXPECT_EQ(e.missed(1), 1);
  EXPECT_TRUE(e.ignored(1).empty());
  ASSERT_EQ(e.kept(1).size(), 1u);
  EXPECT_EQ(e.kept(1)[0].neighbour, 2);
  e.Step();
  EXPECT_EQ(e.missed(1), 0);
  EXPECT_EQ(e.ignored(1), (std::vector<int>{0}));
}

// Every step of the paper's examples agrees with the exact engine within the
// forward error bound; T = 0.3 and alpha = 3.67 are not dyadic, so this also
// exercises the conversion terms of the bound.
TEST(FastEngineTest, AgreesWithExactEngineOnPaperExamples) {
  for (const char* name :
       {"paper-sync-dpmsr", "paper-sync-conventional", "paper-sync-not-robust"}) {
    SCOPED_TRACE(name);
    const Scenario s = Example(name);
    const DifferentialResult r = RunDifferential(s);
    EXPECT_EQ(r.outcome, DifferentialResult::Outcome::kAgree) << r.message;
    EXPECT_EQ(r.steps_compared, s.steps);
    // The bound grows by about gamma_K times the state size per step; over
    // 400 steps with |x| <= 10 it must stay far below any decision margin.
    EXPECT_LT(r.final_position_bound, 1e-9);
    EXPECT_LE(r.max_position_error, r.final_position_bound);
  }
}

TEST(FastEngineTest, AsynchronousScenarioAgreesWithExactEngine) {
  const Scenario s = Parse(R"({"agents": 5,
    "edges": [[1,2],[1,4],[1,5],[2,1],[2,3],[2,4],[2,5],[4,1],[4,2],[4,3],[4,5],[5,3]],
    "T": "0.3", "alpha": "3.67", "f": 1,
    "x0": ["10","4","2.5","1","8"], "v0": ["0","-6","-5","1","4"],
    "malicious": {"1": {"positions": ["10", "-3", "7.5"], "omit": [4, 5, 9]}},
    "updates": {"2": {"period": 3, "offset": 1}, "3": {"period": 4, "offset": 2}},
    "delays": [{"edge": [4, 2], "delay": [1, 2]}, {"edge": [5, 3], "delay": 1}],
    "tau": 7, "steps": 60})");
  const DifferentialResult r = RunDifferential(s);
  EXPECT_EQ(r.outcome, DifferentialResult::Outcome::kAgree) << r.message;
  EXPECT_EQ(r.steps_compared, 60);
}

// Trims above 2 take the nth_element path (f <= 2, which the differential
// properties draw, the threshold path). Complete graphs with tied integer
// positions, f = 4 and two malicious agents, against the exact engine.
TEST(FastEngineTest, LargeNeighbourhoodsAgreeWithExactEngine) {
  for (int n : {20, 30}) {
    SCOPED_TRACE(n);
    std::string edges, x0, v0;
    for (int i = 1; i <= n; ++i) {
      for (int j = 1; j <= n; ++j) {
        if (i != j) edges += fmt::format("{}[{},{}]", edges.empty() ? "" : ",", j, i);
      }
      x0 += fmt::format("{}{}", i > 1 ? "," : "", (i * 7) % 11 - 5);
      v0 += fmt::format("{}{}", i > 1 ? "," : "", i % 3 - 1);
    }
    const Scenario s = Parse(fmt::format(
        R"({{"agents": {}, "edges": [{}], "T": "1/4", "alpha": 5, "f": 4, "x0": [{}], "v0": [{}],
            "malicious": {{"3": {{"positions": [40, -40]}}, "8": {{"positions": [0]}}}}, "steps": 15}})",
        n, edges, x0, v0));
    const DifferentialResult r = RunDifferential(s);
    EXPECT_EQ(r.outcome, DifferentialResult::Outcome::kAgree) << r.message;
    EXPECT_EQ(r.steps_compared, 15);
  }
}

// A scenario above the parallel threshold (4096 agents): a k-in graph, f = 2,
// two malicious agents (one omitting), schedules and cycling delays.
Scenario LargeScenario() {
  Scenario s;
  const int n = 5000;
  s.graph = GenerateGraph({"k-in", n, 6, 3});
  s.T = Rational(1, 4);
  s.alpha = 5;
  s.f = 2;
  for (int i = 0; i < n; ++i) {
    s.x0.push_back((i * 37) % 101 - 50);
    s.v0.push_back(i % 5 - 2);
  }
  s.delta.assign(n, Rational(0));
  s.updates.assign(n, UpdateSchedule{});
  for (int i = 0; i < n; i += 3) {  // not the malicious agents 10 and 20
    s.updates[i].kind = UpdateSchedule::Kind::kPeriodic;
    s.updates[i].period = 2;
    s.updates[i].offset = i % 2;
  }
  for (size_t e = 0; e < s.graph.edges().size(); e += 7)
    s.delays.push_back({s.graph.edges()[e], {1, 2}});
  s.tau = 3;  // hold 1 + delay 2
  s.history.assign(s.tau, s.x0);
  MaliciousAgent a, b;
  a.agent = 10;
  a.positions = {Rational(100), Rational(-100)};
  b.agent = 20;
  b.positions = {Rational(7)};
  b.omit_times = {1, 3};
  s.malicious = {a, b};
  s.steps = 6;
  return s;
}

// Results do not depend on the number of threads (every sum runs in list
// order), and a thread count raised after construction is capped at the
// scratch buffers made for it.
TEST(FastEngineTest, ThreadCountDoesNotChangeResults) {
  const Scenario s = LargeScenario();
  const int default_threads = omp_get_max_threads();
  omp_set_num_threads(1);
  FastEngine one(s);
  FastEngine raised(s);
  omp_set_num_threads(2);
  FastEngine two(s);
  omp_set_num_threads(4);
  for (int k = 0; k < s.steps; ++k) {
    one.Step();
    two.Step();
    raised.Step();
  }
  omp_set_num_threads(default_threads);
  for (int i = 0; i < s.num_agents(); ++i) {
    ASSERT_EQ(one.position(i), two.position(i)) << i;
    ASSERT_EQ(one.velocity(i), two.velocity(i)) << i;
    ASSERT_EQ(one.position(i), raised.position(i)) << i;
    const std::vector<int> ignored = one.ignored(i);
    ASSERT_EQ(ignored, two.ignored(i)) << i;
  }
}

TEST(FastEngineTest, ParallelScenarioAgreesWithExactEngine) {
  const DifferentialResult r = RunDifferential(LargeScenario());
  EXPECT_EQ(r.outcome, DifferentialResult::Outcome::kAgree) << r.message;
  EXPECT_EQ(r.steps_compared, 6);
}

TEST(FastEngineTest, RefusesValuesBeyondDouble) {
  try {
    FastEngine e(Parse(R"({"agents": 2, "edges": [[1,2]], "T": "1/4", "alpha": 5, "f": 0,
                           "x0": ["1e400", 0], "v0": [0, 0], "steps": 1})"));
    FAIL() << "accepted 1e400";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "x0[1]");
    EXPECT_NE(std::string(e.what()).find("--engine exact"), std::string::npos);
  }
  EXPECT_THROW(FastEngine(Parse(R"({"agents": 2, "edges": [[1,2]], "T": "1/4", "alpha": 5, "f": 1,
                                     "x0": [0, 0], "v0": [0, 0], "malicious": {"1": {"positions": ["-2e308"]}},
                                     "steps": 1})")),
               InputError);
}

// Malicious agents at +-1e300 are finite values and trimmed like any other:
// the normal agents agree with the exact engine within a bound that the huge
// values do not enter (they are never kept).
TEST(FastEngineTest, HugeMaliciousValuesAreTrimmed) {
  const Scenario s = Parse(R"({"agents": 5,
    "edges": [[1,2],[1,4],[1,5],[2,1],[2,3],[2,4],[2,5],[4,1],[4,2],[4,3],[4,5],[5,3]],
    "T": "0.3", "alpha": "3.67", "f": 1,
    "x0": ["1e300","4","2.5","1","8"], "v0": ["0","-6","-5","1","4"],
    "malicious": {"1": {"positions": ["1e300", "-1e300"]}}, "steps": 40})");
  const DifferentialResult r = RunDifferential(s);
  EXPECT_EQ(r.outcome, DifferentialResult::Outcome::kAgree) << r.message;
  EXPECT_LT(r.final_position_bound, 1e-10);
  FastEngine e(s);
  for (int k = 0; k < 40; ++k) {
    e.Step();
    for (int i : {1, 3, 4}) {
      const std::vector<int>& ignored = e.ignored(i);
      EXPECT_TRUE(std::find(ignored.begin(), ignored.end(), 0) != ignored.end())
          << "agent " << i + 1 << " k " << k;
    }
    for (int i = 1; i < 5; ++i)
      EXPECT_TRUE(std::isfinite(e.position(i)) && std::abs(e.position(i)) < 20);
  }
}

// Two untrimmed malicious values of 1.5e308 overflow agent 3's sum: the step
// refuses, naming the agent and the time, instead of carrying inf or NaN.
TEST(FastEngineTest, OverflowIsRefused) {
  FastEngine e(Parse(R"({"agents": 3, "edges": [[1,3],[2,3]], "T": "1/4", "alpha": 5, "f": 0,
                         "x0": ["1.5e308", "1.5e308", 0], "v0": [0, 0, 0],
                         "malicious": {"1": {"positions": ["1.5e308"]}, "2": {"positions": ["1.5e308"]}},
                         "steps": 1})"));
  try {
    e.Step();
    FAIL() << "no overflow reported";
  } catch (const std::overflow_error& err) {
    EXPECT_NE(std::string(err.what()).find("normal agent 3 at k = 1"), std::string::npos)
        << err.what();
  }
}

// The same scenario trimmed (f = 2): the huge values never enter a sum.
TEST(FastEngineTest, NearMaxValuesAreFineWhenTrimmed) {
  FastEngine e(Parse(R"({"agents": 3, "edges": [[1,3],[2,3]], "T": "1/4", "alpha": 5, "f": 2,
                         "x0": ["1.5e308", "-1.5e308", 0], "v0": [0, 0, 0],
                         "malicious": {"1": {"positions": ["1.5e308"]}, "2": {"positions": ["-1.5e308"]}},
                         "steps": 3})"));
  for (int k = 0; k < 3; ++k) e.Step();
  EXPECT_EQ(e.position(2), 0.0);
  EXPECT_EQ(e.ignored(2), (std::vector<int>{0, 1}));
}

TEST(FastEngineTest, BoundRefusesViolatedAlphaT) {
  Scenario s = Parse(R"({"agents": 2, "edges": [[1,2]], "T": "1/4", "alpha": 9, "f": 0,
                         "allow_alpha_T_violation": true, "x0": [0, 1], "v0": [0, 0], "steps": 1})");
  FastEngine e(s);
  EXPECT_THROW(ForwardErrorBound b(e), std::invalid_argument);
}

}  // namespace
}  // namespace dpmsr
