// What only the fast double engine does: agreement with the exact engine
// within its forward error bound on the paper's examples, large
// neighbourhoods and a scenario above the parallel threshold, results
// independent of the thread count, huge malicious values, and the bound's
// refusal of a violated alpha T; and the naive engine in long double within
// its own, finer bound. Its hand-computed steps and trimming
// decisions, and the values a double cannot hold, run with the other
// engines' in tests/engines/engine_test.cc.
#include "optimized/fast_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <omp.h>

#include "crosscheck/differential.h"
#include "model/graph_generator.h"
#include "model/scenario_json.h"
#include "optimized/forward_error.h"
#include "reference/exact_engine.h"
#include "test_support/examples.h"

namespace dpmsr {
namespace {

Scenario Parse(const std::string& json) { return ParseScenario(json, "test"); }

Scenario Example(const std::string& name) { return test::LoadExample(name); }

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

TEST(FastEngineTest, BoundRefusesViolatedAlphaT) {
  Scenario s = Parse(R"({"agents": 2, "edges": [[1,2]], "T": "1/4", "alpha": 9, "f": 0,
                         "allow_alpha_T_violation": true, "x0": [0, 1], "v0": [0, 0], "steps": 1})");
  FastEngine e(s);
  EXPECT_THROW(ForwardErrorBound b(e), std::invalid_argument);
}

// The naive engine in long double against the exact engine on the paper's
// examples (T = 0.3 and alpha = 3.67, not dyadic; the asynchronous one with
// tau = 11): at every step the exact trimming decisions and every normal
// position within its bound, a bound below 2^-10 of the fast engine's,
// and which the fast engine's actual error exceeds somewhere, so the long
// double run is finer than any double run (a conversion through double
// would fail this).
TEST(LongDoubleEngineTest, StaysWithinItsBoundWhichTheDoubleErrorExceeds) {
  auto abs = [](const Rational& r) { return r < 0 ? Rational(-r) : r; };
  for (const char* name : {"paper-sync-dpmsr", "paper-async-dpmsr"}) {
    SCOPED_TRACE(name);
    const Scenario s = Example(name);
    ExactEngine exact(s);
    LongDoubleEngine fine(s);
    FastEngine fast(s);
    BasicForwardErrorBound<LongDoubleEngine> fine_bound(fine);
    ForwardErrorBound fast_bound(fast);
    bool finer = false;
    for (int64_t k = 0; k < s.steps; ++k) {
      exact.Step();
      fine_bound.Step(fine);
      fast_bound.Step(fast);
      ASSERT_LT(fine_bound.position_hat_error(), fast_bound.position_hat_error() / 1024)
          << "k " << k + 1;
      const Rational bound = FromDouble(fine_bound.position_hat_error());
      for (int i = 0; i < s.num_agents(); ++i) {
        if (s.IsMalicious(i)) continue;
        ASSERT_EQ(fine.ignored(i), exact.ignored(i)) << "agent " << i + 1 << " k " << k + 1;
        const Rational x = exact.position_hat(i, exact.k());
        ASSERT_LE(abs(FromLongDouble(fine.position_hat(i, fine.k())) - x), bound)
            << "agent " << i + 1 << " k " << k + 1;
        finer = finer || abs(FromDouble(fast.position_hat(i, fast.k())) - x) > bound;
      }
    }
    EXPECT_TRUE(finer);
  }
}

// The naive engine in 192 bits against the exact engine on the paper's
// synchronous example: every normal position within its bound at every
// step, a bound below 2^-100 of the long double engine's.
TEST(WideEngineTest, StaysWithinItsBoundFarBelowLongDoubles) {
  auto abs = [](const Rational& r) { return r < 0 ? Rational(-r) : r; };
  const Scenario s = Example("paper-sync-dpmsr");
  ExactEngine exact(s);
  WideEngine wide(s);
  LongDoubleEngine fine(s);
  BasicForwardErrorBound<WideEngine> wide_bound(wide);
  BasicForwardErrorBound<LongDoubleEngine> fine_bound(fine);
  for (int64_t k = 0; k < s.steps; ++k) {
    exact.Step();
    wide_bound.Step(wide);
    fine_bound.Step(fine);
    ASSERT_LT(wide_bound.position_hat_error(), std::ldexp(fine_bound.position_hat_error(), -100))
        << "k " << k + 1;
    const Rational bound = FromDouble(wide_bound.position_hat_error());
    for (int i = 0; i < s.num_agents(); ++i) {
      if (s.IsMalicious(i)) continue;
      ASSERT_EQ(wide.ignored(i), exact.ignored(i)) << "agent " << i + 1 << " k " << k + 1;
      ASSERT_LE(abs(FromFloat(wide.position_hat(i, wide.k())) - exact.position_hat(i, exact.k())),
                bound)
          << "agent " << i + 1 << " k " << k + 1;
    }
  }
}

}  // namespace
}  // namespace dpmsr
