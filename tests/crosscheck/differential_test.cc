// The three engines of the differential check (crosscheck/differential.h)
// on the paper's scripted examples and on generated scenarios covering the
// whole scripted model. The naive engine's hand-computed steps run with the
// other engines' in tests/engines/engine_test.cc.
#include "crosscheck/differential.h"

#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "model/graph_generator.h"
#include "model/random.h"
#include "test_support/examples.h"

namespace dpmsr {
namespace {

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
