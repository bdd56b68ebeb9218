// Certified runs (verification/certified.h): the trimming decision from
// bounded doubles against step 2 of DP-MSR on the exact values
// (reference/trimming.h, the definition), by hand, on seeded random
// near-ties, and with a bound too small, which must give a wrong decision
// (so the agreement of the decision with the exact one is a check that can
// fail); a run whose trimming has a near tie that the filter cannot decide
// (two agents whose states stay equal) going to the exact path; and the
// counts of runs decided in doubles and exactly on a whole graph, with the
// verdicts of both arithmetics equal.
#include "verification/certified.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "adversaries/attack_run.h"
#include "adversaries/attack_setup.h"
#include "adversaries/necessity.h"
#include "model/rational.h"
#include "reference/exact_engine.h"
#include "reference/trimming.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"
#include "verification/verify.h"

namespace dpmsr {
namespace {

// The exact decision: the agents IgnoredByDpMsr drops from the exact values.
std::vector<int> ExactIgnored(const Rational& own, const std::vector<int>& agents,
                              const std::vector<Rational>& values, int trim) {
  std::vector<Rational> relative;
  for (const Rational& v : values) relative.push_back(v - own);
  const std::vector<bool> ignored =
      IgnoredByDpMsr<Rational>(std::span<const Rational>(relative), trim);
  std::vector<int> out;
  for (size_t q = 0; q < agents.size(); ++q) {
    if (ignored[q]) out.push_back(agents[q]);
  }
  return out;
}

TEST(CertainIgnoredTest, ExactValuesDecideAsStepTwoByHand) {
  // own 0: above 2 and 3 (drop the larger, agent 3), below -1 (agent 2).
  EXPECT_EQ(CertainIgnored(0, 0, {{1, 2.0, 0}, {2, -1.0, 0}, {3, 3.0, 0}}, 1),
            (std::vector<int>{2, 3}));
  // An exact tie between neighbours: the smaller number goes first.
  EXPECT_EQ(CertainIgnored(0, 0, {{1, 1.0, 0}, {2, 1.0, 0}}, 1), (std::vector<int>{1}));
  // An exact zero is on both sides and dropped once.
  EXPECT_EQ(CertainIgnored(0, 0, {{1, 0.0, 0}}, 1), (std::vector<int>{1}));
  // Fewer than f above: all of them.
  EXPECT_EQ(CertainIgnored(0, 0, {{1, 1.0, 0}, {2, 2.0, 0}}, 2), (std::vector<int>{1, 2}));
}

TEST(CertainIgnoredTest, SeparatedValuesAreDecidedNearTiesAreNot) {
  EXPECT_EQ(CertainIgnored(0, 1e-12, {{1, 1.0, 1e-12}, {2, 1.5, 1e-12}}, 1), (std::vector<int>{2}));
  // The two largest within their bounds: which one is dropped is open.
  EXPECT_EQ(CertainIgnored(0, 1e-12, {{1, 1.0, 1e-12}, {2, 1.0 + 1e-13, 1e-12}}, 1), std::nullopt);
  // A sign within the bounds that decides: agent 1 alone above (dropped)
  // or the largest below (kept).
  EXPECT_EQ(CertainIgnored(0, 1e-12, {{1, 5e-13, 0}, {2, -1.0, 0}, {3, -2.0, 0}}, 1), std::nullopt);
  // A sign within the bounds that does not: agent 1 is dropped above, below
  // and at 0 (alone, on both sides), agents 2 and 3 as the extremes.
  EXPECT_EQ(CertainIgnored(0, 1e-12, {{1, 5e-13, 0}}, 1), (std::vector<int>{1}));
  EXPECT_EQ(CertainIgnored(0, 1e-12, {{1, 5e-13, 0}, {2, 3.0, 0}, {3, -2.0, 0}}, 1),
            (std::vector<int>{2, 3}));
  // Equal doubles that are not exact: a near tie, not the tie rule.
  EXPECT_EQ(CertainIgnored(0, 0, {{1, 1.0, 1e-15}, {2, 1.0, 1e-15}}, 1), std::nullopt);
  // A decision only the kept order needs: the third value is far from the
  // second, and the two near ones are both dropped.
  EXPECT_EQ(CertainIgnored(0, 0, {{1, 2.0, 1e-12}, {2, 2.0, 1e-12}, {3, 1.0, 0}}, 2),
            (std::vector<int>{1, 2}));
}

// b = 1 + 2^-60 is 1.0 in double; with its true bound the decision is
// open, with bound 0 the filter believes in a tie that the tie rule gives
// to agent 1, while the exact values drop agent 2.
TEST(CertainIgnoredTest, ABoundTooSmallGivesAWrongDecision) {
  const Rational a(1), b = Rational(1) + Rational(1, 1L << 60);
  const std::vector<int> exact = ExactIgnored(0, {1, 2}, {a, b}, 1);
  ASSERT_EQ(exact, (std::vector<int>{2}));
  const double error_b = ToDouble(b - FromDouble(ToDouble(b)));
  EXPECT_EQ(CertainIgnored(0, 0, {{1, ToDouble(a), 0}, {2, ToDouble(b), error_b}}, 1),
            std::nullopt);
  const std::optional<std::vector<int>> wrong =
      CertainIgnored(0, 0, {{1, ToDouble(a), 0}, {2, ToDouble(b), 0}}, 1);
  ASSERT_TRUE(wrong);
  EXPECT_NE(*wrong, exact);
}

// Seeded random exact values on fine grids around a few centres (many
// near ties, many equal doubles of different exact values), rounded to
// doubles moved by up to 3e-14 with their true bounds: every decided case
// is the exact decision.
TEST(CertainIgnoredTest, RandomNearTiesAreUndecidedOrExact) {
  std::mt19937_64 random(20261223);
  int decided = 0, open = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int m = 1 + static_cast<int>(random() % 6);
    const int trim = static_cast<int>(random() % 3);
    auto value = [&] {
      // centre in {-1, 0, 1}, offsets multiples of 3^-30 (about 5e-15) and
      // of 3^-38 (about 7e-19, below the doubles' spacing near 1)
      const long centre = static_cast<long>(random() % 3) - 1;
      const long coarse = static_cast<long>(random() % 41) - 20;
      const long fine = static_cast<long>(random() % 41) - 20;
      return Rational(centre) + Rational(coarse, 205891132094649L) +
             Rational(fine, 1350851717672992089L);
    };
    const Rational own = value();
    std::vector<int> agents;
    std::vector<Rational> values;
    std::vector<BoundedSample> samples;
    // A double within a few 1e-14 of x, as an engine's accumulated error
    // leaves it (so doubles need not keep the exact values' order), with
    // its true bound |double - x| and, for half of them, a random extra.
    auto sample = [&](int agent, const Rational& x) {
      const double error = 1e-15 * (static_cast<double>(random() % 61) - 30);
      const double d = ToDouble(x) + error;
      const Rational e = FromDouble(d) - x;
      return BoundedSample{agent, d,
                           ToDouble(e < 0 ? Rational(-e) : e) * (1 + 0x1p-40) +
                               (random() % 2 ? 1e-14 * static_cast<double>(random() % 10) : 0.0)};
    };
    for (int q = 0; q < m; ++q) {
      agents.push_back(q);
      values.push_back(value());
      samples.push_back(sample(q, values.back()));
    }
    const BoundedSample self = sample(-1, own);
    const std::optional<std::vector<int>> got =
        CertainIgnored(self.value, self.error, samples, trim);
    if (!got) {
      ++open;
      continue;
    }
    ++decided;
    ASSERT_EQ(*got, ExactIgnored(own, agents, values, trim)) << "trial " << trial;
  }
  // Both kinds occur, so the comparison is exercised.
  EXPECT_GT(decided, 1000);
  EXPECT_GT(open, 1000);
}

// K4 with agent 4 malicious at 0, agent 2 at 8 and agent 3 at x3. With
// x3 = 8 the two keep the same neighbours and stay equal for ever. In a
// synchronous run they are one class of equal states (equal states and
// in-neighbours), their values an exact tie at every step, which the tie
// rule decides. With delay bound tau = 1 (every agent still updating at
// every step, no delay) the filter knows no such classes: agent 1 ranks
// two equal doubles known only within the bound from k = 1 on, a near tie
// it cannot decide, and the run goes to the exact path, which decides it.
// With agent 3 at 9 the same run is decided in doubles.
Scenario K4Run(const Rational& x3, int64_t tau = 0) {
  Scenario s;
  s.graph = CompleteGraph(4);
  s.T = Rational(3, 10);
  s.alpha = Rational(367, 100);
  s.f = 1;
  s.steps = 3000;
  s.tau = tau;
  s.x0 = {Rational(1, 2), Rational(8), x3, Rational(0)};
  s.v0.assign(4, Rational(0));
  s.delta.assign(4, Rational(0));
  s.updates.assign(4, UpdateSchedule{});
  MaliciousAgent m;
  m.agent = 3;
  m.strategy = MaliciousAgent::Strategy::kConstant;
  m.value = Rational(0);
  s.malicious = {m};
  return s;
}

TEST(CertifiedRunTest, ANearTieInTheTrimmingGoesToTheExactPath) {
  const Scenario near = K4Run(Rational(8), 1);
  const CertifiedRun tie = RunCertified(near, 3000);
  EXPECT_FALSE(tie.decided);
  EXPECT_NE(tie.undecided.find("near tie"), std::string::npos) << tie.undecided;
  // An exact tie stays one in long double too.
  const CertifiedRun finer = RunCertified(near, 3000, Precision::kLongDouble);
  EXPECT_FALSE(finer.decided);
  EXPECT_NE(finer.undecided.find("near tie"), std::string::npos) << finer.undecided;
  const AgreementRun run = RunToAgreement(near, 3000, Arithmetic::kCertified);
  EXPECT_FALSE(run.in_doubles);
  EXPECT_FALSE(run.in_long_double);
  EXPECT_EQ(run.failure, "");
  EXPECT_EQ(run.steps, RunToAgreement(near, 3000).steps);

  const CertifiedRun apart = RunCertified(K4Run(Rational(9)), 3000);
  EXPECT_TRUE(apart.decided) << apart.undecided;
  EXPECT_TRUE(RunToAgreement(K4Run(Rational(9)), 3000, Arithmetic::kCertified).in_doubles);
  EXPECT_EQ(RunToAgreement(K4Run(Rational(9)), 3000).failure, "");
}

TEST(CertifiedRunTest, AgentsWithEqualStatesAndNeighbourhoodsAreExactTies) {
  const CertifiedRun equal = RunCertified(K4Run(Rational(8)), 3000);
  EXPECT_TRUE(equal.decided) << equal.undecided;
  EXPECT_EQ(RunToAgreement(K4Run(Rational(8)), 3000).failure, "");
  // Equal states whose in-neighbourhoods differ are no class: in K4 minus
  // the edge 1 -> 2, agents 2 and 3 start equal but agent 2 no longer
  // hears agent 1, and the run is still certified or left to the exact
  // path, never decided by a tie that does not hold.
  Scenario s = K4Run(Rational(8));
  std::vector<Edge> edges;
  for (const Edge& e : s.graph.edges()) {
    if (!(e.from == 0 && e.to == 1)) edges.push_back(e);
  }
  s.graph = Digraph(4, edges);
  const AgreementRun exact = RunToAgreement(s, 3000);
  const AgreementRun certified = RunToAgreement(s, 3000, Arithmetic::kCertified);
  EXPECT_EQ(certified.failure, exact.failure);
}

// What the monotone check takes of an agent that keeps no neighbour, on
// the exact engine as the oracle: agent 1 hears agent 2 alone and trims it
// (f = 1), agent 2 hears no one, so u = -alpha v for both at every step;
// under 1 <= alpha T < 2 (eqn:alpha_T: 1.101 at the paper's gains, and
// its ends) x[k] lies between x[k-1] and x[k-2] at every k >= 2. At
// alpha T = 0.9 (outside eqn:alpha_T) the velocity keeps its sign and the
// statement is false at every step, so the rule needs its hypothesis.
TEST(CertifiedRunTest, AnAgentThatKeepsNoNeighbourLiesBetweenItsLastTwoPositions) {
  auto signs = [](const Rational& alpha) {
    Scenario s;
    s.graph = Digraph(2, {{1, 0}});
    s.T = Rational(3, 10);
    s.alpha = alpha;
    s.f = 1;
    s.steps = 60;
    s.x0 = {Rational(0), Rational(5)};
    s.v0 = {Rational(1), Rational(-1, 2)};
    s.delta.assign(2, Rational(0));
    s.updates.assign(2, UpdateSchedule{});
    s.allow_alpha_T_violation = true;  // alpha T = 1 and 0.9
    ExactEngine e(s);
    std::vector<std::vector<Rational>> x = {{e.position(0), e.position(1)}};
    int between = 0, outside = 0;
    for (int k = 1; k <= 60; ++k) {
      e.Step();
      x.push_back({e.position(0), e.position(1)});
      for (int i = 0; i < 2 && k >= 2; ++i) {
        const Rational d1 = x[k][i] - x[k - 1][i], d2 = x[k][i] - x[k - 2][i];
        (d1 * d2 <= 0 ? between : outside) += 1;
      }
    }
    return std::pair{between, outside};
  };
  // alpha T = 1.101, 1 + T^2/2, 2 - T^2/2, 1.
  for (const Rational& alpha :
       {Rational(367, 100), Rational(109, 30), Rational(191, 30), Rational(10, 3)}) {
    EXPECT_EQ(signs(alpha), std::pair(118, 0)) << alpha;
  }
  EXPECT_EQ(signs(Rational(3)), std::pair(0, 118));
}

// The top agent of this run trims both its neighbours from the start, so
// its velocity decays by |1 - alpha T| = 0.101 a step and underflows near
// k = 328, where no bound tells the sign of its steps: the monotone check
// is decided by its place between its last two positions (above), and the
// run is certified as the exact path finds it.
TEST(CertifiedRunTest, AnAgentWhoseVelocityUnderflowsIsDecidedInDoubles) {
  Scenario s =
      AttackScenario(ParseDigraph6("&EFECrl[", "test"), 1, MaliciousModel::kFTotal, 3000, 1);
  const InitialState uniform = InitialStates(6, {InitialStateKind::kUniform}, 0)[0];
  s.x0 = uniform.x0;
  s.v0 = uniform.v0;
  SetMalicious(s, {4}, Adversaries()[1].strategy);  // constant 10
  const CertifiedRun certified = RunCertified(s, 3000);
  EXPECT_TRUE(certified.decided) << certified.undecided;
  const AgreementRun exact = RunToAgreement(s, 3000);
  EXPECT_EQ(exact.failure, "");
  EXPECT_EQ(certified.steps, exact.steps);
}

// Digraph `graph` (digraph6) on 6 agents from the uniform state, f = 1,
// cap 3000, with agent `bad` (0-based) the named adversary of Adversaries().
Scenario UniformRun(const char* graph, int bad, const std::string& adversary) {
  Scenario s = AttackScenario(ParseDigraph6(graph, "test"), 1, MaliciousModel::kFTotal, 3000, 1);
  const InitialState uniform = InitialStates(6, {InitialStateKind::kUniform}, 0)[0];
  s.x0 = uniform.x0;
  s.v0 = uniform.v0;
  const std::vector<NamedAdversary> adversaries = Adversaries();
  const auto a = std::find_if(adversaries.begin(), adversaries.end(),
                              [&](const NamedAdversary& x) { return x.name == adversary; });
  if (a == adversaries.end()) throw std::invalid_argument("no adversary " + adversary);
  SetMalicious(s, {bad}, a->strategy);
  return s;
}

// Two agents of this run converge on each other late (their difference is
// below the double bound by k = 293, where agent 4 must tell which of them
// is above it): the double run is undecided there, a near tie; in long
// double, whose bound is 2^11 times smaller, every decision and check is
// proven, and the run is certified as the exact path finds it (the same
// attack: a constant one).
TEST(CertifiedRunTest, WhatDoublesLeaveOpenLongDoubleDecides) {
  const Scenario s = UniformRun("&EMIbrl{", 5, "constant 0");
  const CertifiedRun coarse = RunCertified(s, 3000);
  EXPECT_FALSE(coarse.decided);
  EXPECT_TRUE(coarse.close);
  EXPECT_NE(coarse.undecided.find("near tie"), std::string::npos) << coarse.undecided;
  const CertifiedRun fine = RunCertified(s, 3000, Precision::kLongDouble);
  EXPECT_TRUE(fine.decided) << fine.undecided;
  const AgreementRun exact = RunToAgreement(s, 3000);
  EXPECT_EQ(exact.failure, "");
  EXPECT_EQ(fine.steps, exact.steps);
  const AgreementRun certified = RunToAgreement(s, 3000, Arithmetic::kCertified);
  EXPECT_TRUE(certified.in_long_double);
  EXPECT_FALSE(certified.in_doubles);
}

// An attack on the tie rule: inside-trim moves agent 6 onto a breakpoint
// (a normal agent's position as the double twin has it), which the double
// and the long double bounds cannot tell from the exact position (near
// ties at k = 60 and later); 192 bits can, and certify the run. The
// oracle: the exact run of that very attack (ChosenInDoubles, the same in
// every precision) agrees at the same step with every check holding.
TEST(CertifiedRunTest, WhatLongDoubleLeavesOpen192BitsDecides) {
  const Scenario s = UniformRun("&ENCezSY", 5, "inside-trim down");
  const CertifiedRun coarse = RunCertified(s, 3000);
  EXPECT_FALSE(coarse.decided);
  EXPECT_NE(coarse.undecided.find("near tie"), std::string::npos) << coarse.undecided;
  const CertifiedRun finer = RunCertified(s, 3000, Precision::kLongDouble);
  EXPECT_FALSE(finer.decided);
  EXPECT_TRUE(finer.close);
  const CertifiedRun finest = RunCertified(s, 3000, Precision::kWide);
  ASSERT_TRUE(finest.decided) << finest.undecided;
  const Scenario attack = ChosenInDoubles(s, finest.steps, Precision::kWide);
  EXPECT_EQ(attack.malicious[0].positions, ChosenInDoubles(s, finest.steps).malicious[0].positions);
  const AgreementRun exact = RunToAgreement(attack, 3000);
  EXPECT_EQ(exact.failure, "");
  EXPECT_EQ(exact.steps, finest.steps);
  EXPECT_TRUE(RunToAgreement(s, 3000, Arithmetic::kCertified).in_192_bits);
}

// The adaptive adversaries of a long double run read the same double twin
// as those of the double run, so both certify one attack: on the 6-agent
// digraph `&EIM`b|w`, whose inside-trim and two-faced attacks move onto
// breakpoints (near ties in both precisions), each adaptive strategy's 300
// moves are the same in both.
TEST(CertifiedRunTest, BothPrecisionsCertifyTheSameAdaptiveAttack) {
  const InitialState uniform = InitialStates(6, {InitialStateKind::kUniform}, 0)[0];
  int adaptive = 0;
  for (const NamedAdversary& a : Adversaries(2)) {
    Scenario s =
        AttackScenario(ParseDigraph6("&EIM`b|w", "test"), 1, MaliciousModel::kFTotal, 300, 1);
    s.x0 = uniform.x0;
    s.v0 = uniform.v0;
    SetMalicious(s, {5}, a.strategy);
    if (s.malicious[0].strategy == MaliciousAgent::Strategy::kConstant ||
        s.malicious[0].strategy == MaliciousAgent::Strategy::kRandom) {
      continue;
    }
    SCOPED_TRACE(a.name);
    ++adaptive;
    const Scenario coarse = ChosenInDoubles(s, 300);
    const Scenario fine = ChosenInDoubles(s, 300, Precision::kLongDouble);
    ASSERT_EQ(coarse.steps, 300);
    EXPECT_EQ(coarse.malicious[0].positions, fine.malicious[0].positions);
  }
  EXPECT_GE(adaptive, 4);
}

// Symmetric initial states against the exact path, with the oblivious
// adversaries (the same attack in both): two clusters at 0 and 10, and the
// same with opposite velocities, on two (2,2)-robust 6-agent digraphs,
// every malicious agent. Agents of one cluster keep the same values while
// their neighbourhoods differ (ties the classes of the run decide: a class
// that split and were still called one would give the wrong trimming), and
// an agent that keeps nothing from the end of the range at the extreme
// velocity lands exactly on the end of S at k = 1 (decided on its exact
// state). Every run certified must be the exact path's, to the step, and
// most are certified.
TEST(CertifiedRunTest, SymmetricStatesAreDecidedAsTheExactPathDecidesThem) {
  int runs = 0, certified = 0;
  for (const char* graph : {"&EFECrl[", "&EMBbrX{"}) {
    for (const InitialState& state :
         InitialStates(6, {InitialStateKind::kClusters, InitialStateKind::kVelocities}, 0)) {
      for (int bad = 0; bad < 6; ++bad) {
        for (const char* name : {"constant 0", "constant 10"}) {
          SCOPED_TRACE(fmt::format("{} {} agent {} {}", graph, state.name, bad + 1, name));
          Scenario s =
              AttackScenario(ParseDigraph6(graph, "test"), 1, MaliciousModel::kFTotal, 3000, 1);
          s.x0 = state.x0;
          s.v0 = state.v0;
          const std::vector<NamedAdversary> adversaries = Adversaries();
          const auto a = std::find_if(adversaries.begin(), adversaries.end(),
                                      [&](const NamedAdversary& x) { return x.name == name; });
          ASSERT_NE(a, adversaries.end());
          SetMalicious(s, {bad}, a->strategy);
          ++runs;
          const CertifiedRun run = RunCertified(s, 3000);
          if (!run.decided) continue;
          ++certified;
          const AgreementRun exact = RunToAgreement(s, 3000);
          EXPECT_EQ(exact.failure, "");
          EXPECT_EQ(run.steps, exact.steps);
        }
      }
    }
  }
  EXPECT_EQ(runs, 48);
  EXPECT_GE(certified, runs / 2);  // not vacuous: 28 of the 48 when written
}

// A tie rule between samples of one class, whatever their doubles: the
// first in list order is dropped, as between equal exact values.
TEST(CertainIgnoredTest, SamplesOfOneClassAreTies) {
  EXPECT_EQ(CertainIgnored(0, 1e-12, {{1, 1.0 + 1e-13, 1e-12, 0}, {2, 1.0, 1e-12, 0}}, 1),
            (std::vector<int>{1}));
  EXPECT_EQ(CertainIgnored(0, 1e-12, {{1, 1.0 + 1e-13, 1e-12}, {2, 1.0, 1e-12}}, 1), std::nullopt);
  // A sample of the own class is level with it (relative position 0): on
  // both sides, so dropped as the smallest of the lower side, while agent 2
  // is the largest of the upper side.
  EXPECT_EQ(CertainIgnored(1.0, 1e-12, {{1, 1.0, 1e-12, 3}, {2, 2.0, 1e-12}}, 1, 3),
            (std::vector<int>{1, 2}));
  EXPECT_EQ(CertainIgnored(1.0, 1e-12, {{1, 1.0, 1e-12}, {2, 2.0, 1e-12}}, 1), std::nullopt);
}

TEST(CertifiedRunTest, VerifyCountsTheRunsOfBothArithmeticsWithTheSameVerdicts) {
  VerifyOptions certified, exact;
  exact.arithmetic = Arithmetic::kExact;
  for (const Digraph& g : {CompleteGraph(4), CompleteGraph(5)}) {
    const GraphVerdict c = VerifySynchronous(g, certified);
    const GraphVerdict e = VerifySynchronous(g, exact);
    EXPECT_EQ(c.holds, e.holds);
    EXPECT_EQ(c.violation, e.violation);
    EXPECT_EQ(c.checks, e.checks);
    EXPECT_EQ(c.runs_in_doubles + c.runs_in_long_double + c.runs_exact, c.checks);
    EXPECT_GT(c.runs_in_doubles, 0);
    EXPECT_EQ(e.runs_in_doubles, 0);
    EXPECT_EQ(e.runs_in_long_double, 0);
    EXPECT_EQ(e.runs_exact, e.checks);
  }
}

// A violation is never decided in doubles: two steps cannot bring
// agreement, and the exact path reports it as without the filter.
TEST(CertifiedRunTest, AViolationIsReportedByTheExactPath) {
  VerifyOptions certified, exact;
  certified.max_steps = exact.max_steps = 2;
  exact.arithmetic = Arithmetic::kExact;
  const GraphVerdict c = VerifySynchronous(CompleteGraph(4), certified);
  const GraphVerdict e = VerifySynchronous(CompleteGraph(4), exact);
  EXPECT_FALSE(c.holds);
  EXPECT_EQ(c.violation, e.violation);
  EXPECT_EQ(c.runs_exact, 1);
  ASSERT_TRUE(c.counterexample);
}

// The necessity attack's frozen groups proven in doubles, against the exact
// run as the oracle: on the undirected path of 6 agents (not (2,2)-robust),
// f = 1, 400 steps, every normal agent claimed frozen at its x0 alone is
// certified only if the exact run keeps it there at every step (some
// agent does not stay), and the agents of both groups are certified; a
// group agent claimed at the other group's value is not. verify then decides the graph in doubles
// with the exact path's verdict.
TEST(CertifiedFrozenTest, ProvesTheGroupsTheExactRunFreezesAndNothingElse) {
  std::vector<Edge> edges;
  for (int i = 0; i + 1 < 6; ++i) {
    edges.push_back({i, i + 1});
    edges.push_back({i + 1, i});
  }
  const Digraph path(6, edges);
  const NecessityAttack attack =
      BuildNecessityAttack(path, 1, Rational(3, 10), Rational(367, 100), 400);
  const Scenario& s = attack.scenario;
  AttackRun run(s);
  std::vector<bool> stays(6, true);
  while (run.engine().k() < 400) {
    run.Step();
    for (int i = 0; i < 6; ++i) stays[i] = stays[i] && run.engine().position(i) == s.x0[i];
  }
  int groups = 0;
  for (int i = 0; i < 6; ++i) {
    if (s.IsMalicious(i)) continue;
    const bool certified = CertifiedFrozen(s, 400, {{i, s.x0[i]}});
    if (certified) {
      EXPECT_TRUE(stays[i]) << "agent " << i + 1;
    }
    const bool grouped =
        std::count(attack.certificate.s1.begin(), attack.certificate.s1.end(), i) +
            std::count(attack.certificate.s2.begin(), attack.certificate.s2.end(), i) >
        0;
    if (grouped) {
      ++groups;
      EXPECT_TRUE(certified) << "agent " << i + 1;
      const Rational& other = s.x0[i] == attack.a ? attack.b : attack.a;
      EXPECT_FALSE(CertifiedFrozen(s, 400, {{i, other}})) << "agent " << i + 1;
    }
  }
  EXPECT_GT(groups, 0);
  EXPECT_NE(std::count(stays.begin(), stays.end(), false), 0);
  VerifyOptions certified, exact;
  exact.arithmetic = Arithmetic::kExact;
  const GraphVerdict c = VerifySynchronous(path, certified);
  const GraphVerdict e = VerifySynchronous(path, exact);
  EXPECT_EQ(c.graph_class, GraphClass::kNeither);
  EXPECT_TRUE(c.holds);
  EXPECT_EQ(c.holds, e.holds);
  EXPECT_EQ(c.runs_in_doubles, 1);
  EXPECT_EQ(e.runs_exact, 1);
}

}  // namespace
}  // namespace dpmsr
