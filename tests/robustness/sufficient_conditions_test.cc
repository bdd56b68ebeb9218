// The sufficient conditions of sufficient_conditions.h on graphs whose
// closures and robustness are worked out by hand in the comments or known
// from the paper and the constructions, the independent checker on wrong
// proofs, soundness against the branch and bound on random digraphs, and
// the portfolio's use of the proofs (decisions beyond the searches' size
// limit). The nauty agreement test checks every proof on every small graph.
#include "robustness/sufficient_conditions.h"

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "robustness/constructions.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

constexpr int64_t kAmpleWork = int64_t{1} << 40;

std::vector<int> Members(const std::vector<char>& inside) {
  std::vector<int> m;
  for (int v = 0; v < static_cast<int>(inside.size()); ++v) {
    if (inside[v]) m.push_back(v);
  }
  return m;
}

// Fig. 1 (1-based): N1={2,4}, N2={1,4}, N3={2,4,5}, N4={1,2}, N5={1,2,4}.
// Threshold 2 from {1,2}: 4 has both, then 3 (2, 4) and 5 (1, 2, 4): all.
// From {3,5}: 1, 2 and 4 each have no in-neighbour in it: stalls at once.
// Threshold 1 from {3}: agent 3 sends to nobody: stays {3}.
TEST(ThresholdClosure, Fig1ByHand) {
  const Digraph g = Fig1Graph();
  EXPECT_EQ(Members(ThresholdClosure(g, {0, 1}, 2)), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(Members(ThresholdClosure(g, {2, 4}, 2)), (std::vector<int>{2, 4}));
  EXPECT_EQ(Members(ThresholdClosure(g, {2}, 1)), (std::vector<int>{2}));
  EXPECT_EQ(Members(ThresholdClosure(g, {}, 1)), (std::vector<int>{}));
}

// K_n is (r,s)-robust for every r <= ceil(n/2) and s <= n (Lemma
// `lemma:robust graphs` (v)); its in-degree n - 1 = floor(n/2) + ceil(n/2)
// - 1 is exactly what the condition needs for r = ceil(n/2).
TEST(MinInDegree, CompleteGraphsReachTheLemma) {
  for (int n = 1; n <= 12; ++n) {
    std::optional<RobustnessProof> p = MinInDegreeProof(CompleteGraph(n));
    ASSERT_TRUE(p.has_value()) << n;
    EXPECT_EQ(p->r, (n + 1) / 2) << n;
    EXPECT_EQ(ProvenS(*p, (n + 1) / 2, n), n);
    EXPECT_EQ(ProvenS(*p, (n + 1) / 2 + 1, n), 0);
    EXPECT_EQ(CheckRobustnessProof(CompleteGraph(n), *p), "");
  }
}

// K_6 without the edge (1, 2): minimum in-degree 4 = floor(6/2) + r - 1
// gives r = 2, one less than K_6's 3.
TEST(MinInDegree, OneMissingEdgeCostsOneR) {
  std::vector<Edge> edges;
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) {
      if (i != j && !(j == 0 && i == 1)) edges.push_back({j, i});
    }
  }
  std::optional<RobustnessProof> p = MinInDegreeProof(Digraph(6, edges));
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->r, 2);
  // The path 1 -> 2 -> 3: agent 1 has no in-neighbour at all.
  EXPECT_FALSE(MinInDegreeProof(Digraph(3, {{0, 1}, {1, 2}})).has_value());
}

// Fig. 1 is (2,2)-robust but not 3-robust (the paper's caption). Seed
// {1,2,4} for r = 2: {1,2} closes to all (above), {1,4} adds 2 (N2 =
// {1,4}) and then as {1,2}, {2,4} adds 1 (N1 = {2,4}). Seed {3,4,5} does
// not close to all itself: 1 and 2 have one in-neighbour in it (4). Seed
// {1,2,3} does (4 and then 5 join), but {1,3} gives each of 2, 4, 5 one
// in-neighbour in it, and stalls.
TEST(PercolatingSeed, Fig1ByHand) {
  const Digraph g = Fig1Graph();
  RobustnessProof good{RobustnessProof::Kind::kPercolatingSeed, 2, {0, 1, 3}};
  EXPECT_EQ(CheckRobustnessProof(g, good), "");
  RobustnessProof bad{RobustnessProof::Kind::kPercolatingSeed, 2, {2, 3, 4}};
  EXPECT_EQ(CheckRobustnessProof(g, bad), "the closure of the seed itself is not all 5 agents");
  bad.seed = {0, 1, 2};
  EXPECT_EQ(CheckRobustnessProof(g, bad), "the closure of {1,3} is not all 5 agents");
  std::optional<RobustnessProof> found = FindPercolatingSeed(g, 2, kAmpleWork);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(CheckRobustnessProof(g, *found), "");
  EXPECT_EQ(ProvenS(*found, 1, 5), 2);  // (1,2) from 2-robustness
  EXPECT_EQ(ProvenS(*found, 2, 5), 1);
  // r = 3 would need in-degree 3 everywhere; agent 1 has 2.
  EXPECT_FALSE(FindPercolatingSeed(g, 3, kAmpleWork).has_value());
}

TEST(PercolatingSeed, CheckerNamesWhatIsWrong) {
  const Digraph g = Fig1Graph();
  using K = RobustnessProof::Kind;
  EXPECT_EQ(CheckRobustnessProof(g, {K::kPercolatingSeed, 2, {0, 1}}),
            "the seed has 2 agents, not 2r - 1 = 3");
  EXPECT_EQ(CheckRobustnessProof(g, {K::kPercolatingSeed, 2, {0, 3, 1}}),
            "the seed is not strictly ascending");
  EXPECT_EQ(CheckRobustnessProof(g, {K::kPercolatingSeed, 2, {0, 1, 7}}),
            "the seed names agent 8 outside 1..5");
  EXPECT_EQ(CheckRobustnessProof(g, {K::kPercolatingSeed, 0, {}}),
            "proves r = 0, not a positive r");
  // Fig. 1's minimum in-degree is 2 (agents 1, 2, 4) and floor(5/2) = 2: r =
  // 1 needs 2 and holds, r = 2 needs 3 and fails first at agent 1.
  EXPECT_EQ(CheckRobustnessProof(g, {K::kMinInDegree, 1, {}}), "");
  EXPECT_EQ(CheckRobustnessProof(g, {K::kMinInDegree, 2, {}}),
            "agent 1 has 2 in-neighbours, fewer than floor(n/2) + r - 1 = 3");
}

// LeBlanc's growth from K_{2r-1} (constructions.h) is r-robust; the first
// candidate, agents 1..2r-1, is the K_{2r-1} it grew from.
TEST(PercolatingSeed, FindsTheSeedOfPreferentialAttachment) {
  for (int r = 1; r <= 6; ++r) {
    const Digraph g = PreferentialAttachmentGraph(80, r, 7);
    std::optional<RobustnessProof> p = FindPercolatingSeed(g, r, kAmpleWork);
    ASSERT_TRUE(p.has_value()) << r;
    EXPECT_EQ(CheckRobustnessProof(g, *p), "");
    if (r >= 2) {
      std::vector<int> first;
      for (int v = 0; v < 2 * r - 1; ++v) first.push_back(v);
      EXPECT_EQ(p->seed, first);
    }
  }
}

// r = 1 is exact: 1 -> 3 <- 2 has two sources ({1} and {2} is a pair with
// empty X sets), adding 1 -> 2 makes agent 1 a root.
TEST(PercolatingSeed, ExactAtROne) {
  EXPECT_FALSE(FindPercolatingSeed(Digraph(3, {{0, 2}, {1, 2}}), 1, kAmpleWork).has_value());
  std::optional<RobustnessProof> p =
      FindPercolatingSeed(Digraph(3, {{0, 2}, {1, 2}, {0, 1}}), 1, kAmpleWork);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->seed, (std::vector<int>{0}));
  // A root that is neither agent 1 nor of high degree: 5 -> 4 -> ... -> 1.
  std::vector<Edge> path;
  for (int v = 4; v > 0; --v) path.push_back({v, v - 1});
  p = FindPercolatingSeed(Digraph(5, path), 1, kAmpleWork);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->seed, (std::vector<int>{4}));
}

// K_7 has a seed for r = 3 (any 5 agents), but not within one step of work.
TEST(PercolatingSeed, StopsWhenOutOfWork) {
  EXPECT_TRUE(FindPercolatingSeed(CompleteGraph(7), 3, kAmpleWork).has_value());
  EXPECT_FALSE(FindPercolatingSeed(CompleteGraph(7), 3, 1).has_value());
}

// Every proof on random digraphs of 10 to 16 agents is confirmed by the
// branch and bound: the graph is (r, ProvenS)-robust for each r it covers.
TEST(ProveRobustness, SoundOnRandomDigraphs) {
  int seeds_proved = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    const int n = 10 + static_cast<int>(seed % 7);
    const double p = 0.3 + 0.1 * static_cast<double>(seed % 7);
    const Digraph g = ErdosRenyiDigraph(n, p, seed);
    for (const RobustnessProof& proof : ProveRobustness(g, kAmpleWork)) {
      EXPECT_EQ(CheckRobustnessProof(g, proof), "");
      seeds_proved += proof.kind == RobustnessProof::Kind::kPercolatingSeed && proof.r >= 2;
      for (int r = 1; r <= proof.r; ++r) {
        EXPECT_TRUE(IsRobust(g, r, ProvenS(proof, r, n)))
            << "seed " << seed << ", r = " << r << ", " << ProofKindName(proof.kind);
      }
    }
  }
  EXPECT_GT(seeds_proved, 10);  // the test exercises seeds, not only degrees
}

// The portfolio answers from a proof where the searches could not run: a
// grown graph of kMaxSat + 1 agents, past every search's size limit, is
// 3-robust by its seed; (4,1) is not proved, and then the limit applies.
TEST(ProveRobustness, PortfolioDecidesFromProofs) {
  const Digraph g = PreferentialAttachmentGraph(kMaxSat + 1, 3, 5);
  RobustnessDecision d = DecideRobustness(g, 3, 1);
  EXPECT_EQ(d.verdict, Verdict::kRobust);
  ASSERT_TRUE(d.proof.has_value());
  EXPECT_EQ(d.proof->kind, RobustnessProof::Kind::kPercolatingSeed);
  d = DecideRobustness(g, 2, 2);  // from 3-robustness by the Lemma
  EXPECT_EQ(d.verdict, Verdict::kRobust);
  EXPECT_THROW(DecideRobustness(g, 4, 1), InputError);
  RobustnessOptions bnb;
  bnb.algorithm = RobustnessAlgorithm::kBranchAndBound;
  EXPECT_THROW(DecideRobustness(g, 3, 1, bnb), InputError);  // no proofs but the portfolio's
  // A complete profile without any search: K_300 by its in-degrees.
  RobustnessProfile p = ComputeProfile(CompleteGraph(300));
  EXPECT_TRUE(p.complete());
  EXPECT_EQ(p.max_r_upper, 150);
  EXPECT_EQ(p.s_upper, std::vector<int>(150, 300));
  ASSERT_EQ(p.proofs.size(), 1u);
  EXPECT_EQ(p.proofs[0].kind, RobustnessProof::Kind::kMinInDegree);
}

}  // namespace
}  // namespace dpmsr
