// The verification of Theorems `NecSufSynch` and `Theorem: DelaySuf` on graphs whose class is known
// by hand or from the paper: the complete graphs K4 ((2,2)-robust, not
// 3-robust: r <= ceil(n/2)) and K5 (3-robust), the path on 4 agents
// (neither), Fig. 1 ((2,2)-robust but not 3-robust, Section
// `sect: simulations`) and Fig. 1 without edge (2,5) (not (2,2)-robust);
// the runs each class implies; and a violation, forced by a step cap too
// short for agreement, reported with a frozen attack that replays.
#include "verification/verify.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "adversaries/attack_setup.h"
#include "model/input_error.h"
#include "model/scenario_json.h"
#include "reference/exact_engine.h"
#include "robustness/constructions.h"
#include "test_support/examples.h"

namespace dpmsr {
namespace {

Digraph Path4() { return Digraph(4, {{0, 1}, {1, 0}, {1, 2}, {2, 1}, {2, 3}, {3, 2}}); }

Digraph Fig1WithoutEdge25() {
  const Scenario fig1 = test::LoadExample("paper-sync-dpmsr");
  std::vector<Edge> edges;
  for (const Edge& e : fig1.graph.edges()) {
    if (!(e.from == 1 && e.to == 4)) edges.push_back(e);
  }
  return Digraph(5, edges);
}

TEST(ClassifyTest, GraphsOfKnownClass) {
  EXPECT_EQ(Classify(CompleteGraph(4), 1), GraphClass::kSyncRobustOnly);
  EXPECT_EQ(Classify(CompleteGraph(5), 1), GraphClass::kAsyncRobust);
  EXPECT_EQ(Classify(Path4(), 1), GraphClass::kNeither);
  EXPECT_EQ(Classify(test::LoadExample("paper-sync-dpmsr").graph, 1), GraphClass::kSyncRobustOnly);
  EXPECT_EQ(Classify(Fig1WithoutEdge25(), 1), GraphClass::kNeither);
  EXPECT_EQ(GraphClassName(GraphClass::kAsyncRobust, 1), "3-robust");
  EXPECT_EQ(GraphClassName(GraphClass::kSyncRobustOnly, 2), "(3,3)-robust only");
  EXPECT_THROW(Classify(CompleteGraph(3), 3), InputError);
}

TEST(VerifySynchronousTest, RobustGraphRunsEveryMaliciousSetAgainstEveryAdversary) {
  VerifyOptions o;
  o.f = 1;
  const GraphVerdict v = VerifySynchronous(CompleteGraph(4), o);
  EXPECT_TRUE(v.holds) << v.violation;
  EXPECT_EQ(v.checks, 4 * static_cast<int>(Adversaries().size()));
  EXPECT_FALSE(v.counterexample);
}

TEST(VerifySynchronousTest, NonRobustGraphGetsTheNecessityAttack) {
  const GraphVerdict v = VerifySynchronous(Fig1WithoutEdge25(), VerifyOptions{});
  EXPECT_TRUE(v.holds) << v.violation;
  EXPECT_EQ(v.checks, 1);
}

// Two steps cannot bring agreement to V(1)/64: the first run fails there,
// and its frozen attack replays on the engine.
TEST(VerifySynchronousTest, AViolationComesWithAFrozenAttackThatReplays) {
  VerifyOptions o;
  o.max_steps = 2;
  const GraphVerdict v = VerifySynchronous(CompleteGraph(4), o);
  EXPECT_FALSE(v.holds);
  EXPECT_EQ(v.violation,
            "constant 0, malicious {1}, initial state uniform: no agreement to V(1)/64 within 2 "
            "steps");
  ASSERT_TRUE(v.counterexample);
  ExactEngine replay(ParseScenario(ToJson(*v.counterexample), "frozen"));
  replay.Step();
  replay.Step();
  EXPECT_EQ(replay.k(), 2);
}

// Asynchronous: the gap graph Fig. 1 is split by the gap attack at tau = 1
// (the paper's own example fails at tau = 11, Section `sect: simulations`),
// and its frozen run replays; a graph that is not (2,2)-robust gets the
// necessity attack, as synchronously.
TEST(VerifyAsynchronousTest, Fig1IsSplitAtTauOne) {
  const GraphVerdict v =
      VerifyAsynchronous(test::LoadExample("paper-sync-dpmsr").graph, VerifyOptions{});
  EXPECT_TRUE(v.holds) << v.violation;
  EXPECT_EQ(v.graph_class, GraphClass::kSyncRobustOnly);
  EXPECT_EQ(v.gap.outcome, GapOutcome::kSplit);
  EXPECT_EQ(v.gap.tau, 1);
  EXPECT_EQ(v.gap.how, "gap attack, malicious {1}, S1 = {3,4,5}, S2 = {2}");
  ASSERT_TRUE(v.gap.counterexample);
  ExactEngine replay(ParseScenario(ToJson(*v.gap.counterexample), "frozen"));
  for (int k = 0; k < 400; ++k) replay.Step();
  EXPECT_EQ(replay.position(1), Rational(10));
  EXPECT_EQ(replay.position(2), Rational(0));

  const GraphVerdict n = VerifyAsynchronous(Fig1WithoutEdge25(), VerifyOptions{});
  EXPECT_TRUE(n.holds) << n.violation;
  EXPECT_EQ(n.checked, std::vector<std::string>{"necessity"});
  EXPECT_EQ(n.gap.outcome, GapOutcome::kNotSearched);
}

// On a 3-robust graph every run must agree; two steps are too few, so the
// first run (constant 0, staggered schedule, tau = 1) is the violation.
TEST(VerifyAsynchronousTest, ThreeRobustGraphDemandsAgreement) {
  VerifyOptions o;
  o.max_steps = 2;
  const GraphVerdict v = VerifyAsynchronous(CompleteGraph(5), o);
  EXPECT_FALSE(v.holds);
  EXPECT_EQ(v.violation,
            "constant 0, staggered schedule, tau = 1, malicious {1}, initial state uniform: no "
            "agreement to V(1)/64 within 2 steps");
  EXPECT_EQ(v.gap.outcome, GapOutcome::kNotSearched);
  o.tau_max = 0;
  EXPECT_THROW(VerifyAsynchronous(CompleteGraph(5), o), InputError);
}

// The initial states by hand on 4 agents: the uniform one is the attack
// scenario's of seed 1, the others as documented (verify.h).
TEST(InitialStatesTest, EachKindAsDocumented) {
  using K = InitialStateKind;
  const std::vector<InitialState> states =
      InitialStates(4, {K::kUniform, K::kClusters, K::kApart, K::kVelocities, K::kRandom}, 2);
  std::vector<std::string> names;
  for (const InitialState& s : states) names.push_back(s.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"uniform", "clusters", "apart 1", "apart 2", "apart 3",
                                      "apart 4", "velocities", "random seed 2", "random seed 3"}));
  const std::vector<Rational> still(4, Rational(0));
  EXPECT_EQ(states[0].x0, AttackScenario(CompleteGraph(4), 1, MaliciousModel::kFTotal, 1, 1).x0);
  EXPECT_EQ(states[0].v0, still);
  const std::vector<Rational> clusters = {Rational(0), Rational(0), Rational(10), Rational(10)};
  EXPECT_EQ(states[1].x0, clusters);
  EXPECT_EQ(states[1].v0, still);
  EXPECT_EQ(states[4].x0,
            (std::vector<Rational>{Rational(0), Rational(0), Rational(10), Rational(0)}));
  EXPECT_EQ(states[4].v0, still);
  EXPECT_EQ(states[6].x0, clusters);
  EXPECT_EQ(states[6].v0,
            (std::vector<Rational>{Rational(-1), Rational(-1), Rational(1), Rational(1)}));
  // Random: on the dyadic grids (denominators powers of two), within the
  // ranges, the two seeds different and moving.
  for (int q : {7, 8}) {
    for (int i = 0; i < 4; ++i) {
      for (const Rational& x : {states[q].x0[i], states[q].v0[i]}) {
        const BigInt d = denominator(x);
        EXPECT_TRUE((d & (d - 1)) == 0) << states[q].name;
      }
      EXPECT_GE(states[q].x0[i], 0);
      EXPECT_LE(states[q].x0[i], 10);
      EXPECT_GE(states[q].v0[i], -1);
      EXPECT_LE(states[q].v0[i], 1);
    }
    EXPECT_NE(states[q].v0, still);
  }
  EXPECT_NE(states[7].x0, states[8].x0);
}

// Every state reruns every malicious set against every adversary: on K4
// with clusters and each agent apart, 5 states * 4 sets * 7 adversaries;
// the look-ahead is the worst-case search's horizon; the cap grows by
// steps_per_tau per unit of tau.
TEST(VerifySynchronousTest, EachInitialStateRerunsEverySetAgainstEveryAdversary) {
  VerifyOptions o;
  o.initial_states = {InitialStateKind::kClusters, InitialStateKind::kApart};
  o.look_ahead = 2;
  const GraphVerdict v = VerifySynchronous(CompleteGraph(4), o);
  EXPECT_TRUE(v.holds) << v.violation;
  EXPECT_EQ(v.checks, 5 * 4 * 7);
  EXPECT_EQ(v.initial_states,
            (std::vector<std::string>{"clusters", "apart 1", "apart 2", "apart 3", "apart 4"}));
  const std::vector<NamedAdversary> two = Adversaries(2);
  EXPECT_EQ(two.back().name, "worst-case spread, look-ahead 2");
  EXPECT_EQ(two.back().strategy.horizon, 2);
  EXPECT_EQ(Adversaries().back().strategy.horizon, 1);
  o.steps_per_tau = 1000;
  EXPECT_EQ(StepCap(o, 0), 3000);
  EXPECT_EQ(StepCap(o, 11), 14000);
}

// The gap search starts from the states in their order: on K4 (no set F
// leaves a graph that is not 2-robust, so no gap attack) with a cap of 2
// steps, the first run, from the first state, has not agreed, and the
// finding names that state and the cap.
TEST(VerifyAsynchronousTest, TheGapSearchRunsFromTheInitialStates) {
  VerifyOptions o;
  o.tau_max = 1;
  o.max_steps = 2;
  o.initial_states = {InitialStateKind::kVelocities, InitialStateKind::kUniform};
  const GraphVerdict v = VerifyAsynchronous(CompleteGraph(4), o);
  EXPECT_TRUE(v.holds) << v.violation;
  EXPECT_EQ(v.gap.outcome, GapOutcome::kUnagreed);
  EXPECT_EQ(v.checks, 1);
  EXPECT_EQ(v.gap.how,
            "worst-case spread with adversarial timing, tau = 1, malicious {1}, initial state "
            "velocities: no agreement within 2 steps");
  EXPECT_EQ(v.initial_states, (std::vector<std::string>{"velocities", "uniform"}));
}

TEST(VerifyOptionsTest, BadOptionsNameTheField) {
  const auto field = [](const VerifyOptions& o) {
    try {
      VerifySynchronous(CompleteGraph(4), o);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  VerifyOptions o;
  o.look_ahead = 0;
  EXPECT_EQ(field(o), "look_ahead");
  o.look_ahead = 17;
  EXPECT_EQ(field(o), "look_ahead");
  o = VerifyOptions{};
  o.initial_states = {};
  EXPECT_EQ(field(o), "initial_states");
  o = VerifyOptions{};
  o.random_states = -1;
  EXPECT_EQ(field(o), "random_states");
  o = VerifyOptions{};
  o.steps_per_tau = -1;
  EXPECT_EQ(field(o), "steps_per_tau");
}

// The schedules stay within tau: the staggered one holds each agent for at
// most tau steps after an update, the delayed one uses every delay 0..tau.
TEST(SchedulesTest, StayWithinTau) {
  const Digraph g = CompleteGraph(4);
  for (int64_t tau = 1; tau <= 3; ++tau) {
    const std::vector<NamedSchedule> s = Schedules(g, tau);
    ASSERT_EQ(s.size(), 2u);
    for (int i = 0; i < 4; ++i) {
      int64_t last = 0;
      for (int64_t k = 0; k < 20; ++k) {
        if (s[0].updates[i].IsUpdateTime(k)) last = k;
        EXPECT_LE(k - last, tau) << "agent " << i << " k " << k;
      }
    }
    for (const EdgeDelay& d : s[1].delays) {
      std::vector<int64_t> sorted = d.delays;
      std::sort(sorted.begin(), sorted.end());
      for (int64_t q = 0; q <= tau; ++q) EXPECT_EQ(sorted[q], q);
    }
  }
  EXPECT_THROW(Schedules(g, 0), std::invalid_argument);
}

}  // namespace
}  // namespace dpmsr
