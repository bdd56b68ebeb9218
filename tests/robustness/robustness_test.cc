// Unit tests of the decision, profile and certificate checker on graphs whose
// robustness is computed by hand in the comments.
#include "robustness/robustness.h"

#include <csignal>
#include <vector>

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "model/interrupt.h"
#include "robustness/constructions.h"

namespace dpmsr {
namespace {

const RobustnessAlgorithm kAll[] = {RobustnessAlgorithm::kExhaustive,
                                    RobustnessAlgorithm::kBranchAndBound, RobustnessAlgorithm::kSat,
                                    RobustnessAlgorithm::kPortfolio};

RobustnessOptions With(RobustnessAlgorithm a) {
  RobustnessOptions o;
  o.algorithm = a;
  return o;
}

// Path 1 -> 2 -> 3. r = 1: a cost-0 pair needs two disjoint sets closed
// under in-neighbours; every set without agent 1 that holds 2 has 2 in X,
// and {3} alone has 3 in X, so none; ({1}, {2,3}) costs 1 (X = {2}).
// r = 2: ({1}, {2}) has X = {} twice. Profile {1: 1, 2: 0}, max r 1.
TEST(Profile, PathByHand) {
  Digraph g(3, {{0, 1}, {1, 2}});
  for (auto a : kAll) {
    RobustnessProfile p = ComputeProfile(g, With(a));
    ASSERT_TRUE(p.complete());
    EXPECT_EQ(p.s_upper, (std::vector<int>{1, 0})) << AlgorithmName(a);
    EXPECT_EQ(p.max_r_lower, 1);
    EXPECT_EQ(p.max_r_upper, 1);
    ASSERT_TRUE(p.witness[0].has_value());
    EXPECT_EQ(CheckCertificate(g, 1, 2, *p.witness[0]), "");
  }
}

// Two agents, no edge: ({1}, {2}) has empty X sets: not 1-robust.
TEST(Profile, TwoIsolatedAgents) {
  Digraph g(2, {});
  for (auto a : kAll) {
    RobustnessProfile p = ComputeProfile(g, With(a));
    EXPECT_EQ(p.s_upper, std::vector<int>{0});
    EXPECT_EQ(p.max_r_upper, 0);
  }
}

// One agent: there is no pair of disjoint nonempty sets, so every (r,s).
TEST(Profile, SingleAgent) {
  Digraph g(1, {});
  for (auto a : kAll) {
    RobustnessProfile p = ComputeProfile(g, With(a));
    EXPECT_EQ(p.s_upper, std::vector<int>{1});
    EXPECT_EQ(p.max_r_upper, 1);
    EXPECT_EQ(DecideRobustness(g, 5, 1, With(a)).verdict, Verdict::kRobust);
  }
}

// K_n: sets of sizes k1, k2 fail conditions 1 and 2 only if
// n - k1 < r and n - k2 < r, so k1 + k2 > 2(n - r) >= n for r <= n/2, and
// for odd n, r = (n+1)/2: k1 + k2 >= n + 1. No admissible pair: s = n.
// For r = ceil(n/2) + 1 two sets of size ceil(n/2) - 1... any two sets of
// size >= n - r + 1 with empty X exist, so K_n is not (ceil(n/2)+1)-robust.
TEST(Profile, CompleteGraphs) {
  for (int n = 1; n <= 9; ++n) {
    Digraph g = CompleteGraph(n);
    for (auto a : kAll) {
      RobustnessProfile p = ComputeProfile(g, With(a));
      EXPECT_EQ(p.s_upper, std::vector<int>((n + 1) / 2, n)) << n;
      EXPECT_EQ(p.max_r_lower, (n + 1) / 2);
      if (n >= 2) {
        EXPECT_EQ(DecideRobustness(g, (n + 1) / 2 + 1, 1, With(a)).verdict, Verdict::kNotRobust)
            << n << " " << AlgorithmName(a);
      }
    }
  }
}

TEST(Decide, CertificateIsCheckedIndependently) {
  Digraph g(3, {{0, 1}, {1, 2}});
  for (auto a : kAll) {
    RobustnessDecision d = DecideRobustness(g, 1, 2, With(a));
    ASSERT_EQ(d.verdict, Verdict::kNotRobust);
    EXPECT_EQ(CheckCertificate(g, 1, 2, *d.certificate), "");
    EXPECT_EQ(DecideRobustness(g, 1, 1, With(a)).verdict, Verdict::kRobust);
  }
}

TEST(CheckCertificate, RejectsWrongClaims) {
  Digraph g(3, {{0, 1}, {1, 2}});
  RobustnessPair good{1, {0}, {1, 2}, {}, {1}};
  EXPECT_EQ(CheckCertificate(g, 1, 2, good), "");
  EXPECT_NE(CheckCertificate(g, 1, 1, good), "");  // cost 1 is not < 1
  EXPECT_NE(CheckCertificate(g, 2, 2, good), "");  // wrong r
  RobustnessPair wrong_x = good;
  wrong_x.x2 = {};
  EXPECT_NE(CheckCertificate(g, 1, 2, wrong_x), "");
  RobustnessPair overlap{1, {0, 1}, {1, 2}, {}, {1}};
  EXPECT_NE(CheckCertificate(g, 1, 3, overlap), "");
  RobustnessPair empty{1, {}, {1, 2}, {}, {1}};
  EXPECT_NE(CheckCertificate(g, 1, 3, empty), "");
  // ({2}, {3}): X_{2} = {2} = S1, condition 1 holds: no certificate.
  RobustnessPair full{1, {1}, {2}, {1}, {2}};
  EXPECT_NE(CheckCertificate(g, 1, 3, full), "");
  RobustnessPair outside{1, {0}, {7}, {}, {}};
  EXPECT_NE(CheckCertificate(g, 1, 3, outside), "");
}

TEST(Decide, RejectsBadParameters) {
  Digraph g = CompleteGraph(4);
  EXPECT_THROW(DecideRobustness(g, 0, 1), InputError);
  EXPECT_THROW(DecideRobustness(g, 1, 0), InputError);
  EXPECT_THROW(DecideRobustness(g, 1, 5), InputError);
  EXPECT_FALSE(FindNamed(kRobustnessAlgorithmNames, "magic").has_value());
  EXPECT_EQ(AlgorithmName(RobustnessAlgorithm::kBranchAndBound), "bnb");
  RobustnessOptions ex = With(RobustnessAlgorithm::kExhaustive);
  EXPECT_THROW(ComputeProfile(CompleteGraph(kMaxExhaustive + 1), ex), InputError);
  EXPECT_THROW(ComputeProfile(CompleteGraph(kMaxBranchAndBound + 1),
                              With(RobustnessAlgorithm::kBranchAndBound)),
               InputError);
  for (auto a : {RobustnessAlgorithm::kSat, RobustnessAlgorithm::kPortfolio}) {
    EXPECT_THROW(ComputeProfile(Digraph(kMaxSat + 1, {}), With(a)), InputError);
  }
  // K_300 at r = 150: 2 * 300 * 299 * 150 = 26.9 million clauses for the
  // closedness constraints alone, beyond kMaxSatClauses.
  EXPECT_THROW(DecideRobustness(CompleteGraph(300), 150, 1, With(RobustnessAlgorithm::kSat)),
               InputError);
}

// A deadline already passed gives bounds, never a claimed value.
TEST(Deadline, PassedDeadlineIsUndecided) {
  Digraph g = ErdosRenyiDigraph(40, 0.5, 1);
  RobustnessOptions o;
  o.deadline = std::chrono::steady_clock::now();
  RobustnessProfile p = ComputeProfile(g, o);
  EXPECT_FALSE(p.complete());
  for (size_t i = 0; i < p.s_lower.size(); ++i) {
    EXPECT_LE(p.s_lower[i], p.s_upper[i]);
  }
  EXPECT_EQ(DecideRobustness(g, 3, 2, o).verdict, Verdict::kUndecided);
  // The largest r is then bounded by the minimum in-degree (4 here, with
  // ceil(n/2) = 20): an agent with fewer than r in-neighbours refutes r.
  const Digraph kin = KInDigraph(40, 4, 1);
  MaxRResult m = MaxRobustness(kin, o);
  EXPECT_EQ(m.lower, 0);
  EXPECT_EQ(m.upper, 4);
  // Where the portfolio looks for percolating seeds (above
  // large_graph_agents agents; here all), r = 1 is proved without search
  // (sufficient_conditions.h: an agent reaches all), which no deadline stops.
  o.large_graph_agents = 0;
  m = MaxRobustness(kin, o);
  EXPECT_EQ(m.lower, 1);
  EXPECT_EQ(m.upper, 4);
  // Beyond the branch and bound's 256 agents the portfolio starts with the
  // local search, which stops at the deadline: still undecided, for a graph
  // that is not 5-robust (the local search finds a pair without one).
  Digraph large = KInDigraph(300, 8, 1);
  EXPECT_EQ(DecideRobustness(large, 5, 1, o).verdict, Verdict::kUndecided);
  EXPECT_EQ(DecideRobustness(large, 5, 1).verdict, Verdict::kNotRobust);
  Digraph k4 = KInDigraph(12, 4, 3);
  for (int r = 5; r <= 6; ++r) {
    EXPECT_EQ(DecideRobustness(k4, r, 1).verdict, Verdict::kNotRobust) << r;
  }
}

// A received SIGINT acts as a passed deadline where the options ask for it
// (the CLI), and nowhere else: a caller without a deadline gets decided
// answers. The bounds are handed to on_profile_bounds as they change.
TEST(Deadline, ASignalStopsTheSearchesOnlyWithStopAtSignal) {
  ClearInterrupt();
  InstallInterruptHandlers();
  ASSERT_EQ(std::raise(SIGINT), 0);
  const Digraph g = ErdosRenyiDigraph(12, 0.5, 1);
  RobustnessOptions o;
  o.stop_at_signal = true;
  std::vector<RobustnessProfile> published;
  o.on_profile_bounds = [&](const RobustnessProfile& bounds) { published.push_back(bounds); };
  const RobustnessProfile stopped = ComputeProfile(g, o);
  EXPECT_FALSE(stopped.complete());
  ASSERT_FALSE(published.empty());
  EXPECT_EQ(published.back().s_lower, stopped.s_lower);
  EXPECT_EQ(published.back().s_upper, stopped.s_upper);
  EXPECT_EQ(published.back().max_r_lower, stopped.max_r_lower);
  EXPECT_EQ(published.back().max_r_upper, stopped.max_r_upper);
  EXPECT_EQ(DecideRobustness(g, 2, 1, o).verdict, Verdict::kUndecided);
  // The same graph, the same signal, without stop_at_signal: decided, and
  // the stopped bounds hold the decided values.
  const RobustnessProfile full = ComputeProfile(g);
  EXPECT_TRUE(full.complete());
  for (size_t i = 0; i < full.s_upper.size(); ++i) {
    EXPECT_LE(stopped.s_lower[i], full.s_upper[i]) << i;
    EXPECT_GE(stopped.s_upper[i], full.s_upper[i]) << i;
  }
  EXPECT_NE(DecideRobustness(g, 2, 1).verdict, Verdict::kUndecided);
  ClearInterrupt();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace
}  // namespace dpmsr
