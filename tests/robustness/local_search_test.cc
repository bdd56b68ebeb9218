// The local search for two disjoint closed sets (local_search.h): every pair
// it returns is checked by CheckCertificate and against the exhaustive
// verdict; it finds planted pairs and near-bisection pairs of large graphs,
// and invents none where the exhaustive search proves there is none.
#include "robustness/local_search.h"

#include <gtest/gtest.h>

#include "robustness/constructions.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

using internal::LocalSearchClosedPair;

constexpr int64_t kSteps = 20000;

RobustnessPair AsPair(const Digraph& g, int r,
                      const std::pair<std::vector<int>, std::vector<int>>& p) {
  RobustnessPair pair;
  pair.r = r;
  pair.s1 = p.first;
  pair.s2 = p.second;
  pair.x1 = ReachableSet(g, p.first, r);
  pair.x2 = ReachableSet(g, p.second, r);
  return pair;
}

// Every answer on 300 small random digraphs (100 moves per agent) is a
// certificate of "not (r,1)-robust" that the exhaustive search agrees with;
// on graphs that are r-robust there is never an answer.
TEST(LocalSearch, AnswersAreClosedPairsOnSmallGraphs) {
  RobustnessOptions ex;
  ex.algorithm = RobustnessAlgorithm::kExhaustive;
  int found = 0, not_robust = 0;
  for (int seed = 1; seed <= 300; ++seed) {
    const int n = 4 + seed % 9;
    const Digraph g = ErdosRenyiDigraph(n, 0.2 + 0.1 * (seed % 7), seed);
    for (int r = 1; r <= (n + 1) / 2; ++r) {
      const bool robust = DecideRobustness(g, r, 1, ex).verdict == Verdict::kRobust;
      not_robust += !robust;
      auto p = LocalSearchClosedPair(g, r, 100 * n, std::nullopt);
      if (!p) continue;
      ++found;
      EXPECT_FALSE(robust) << "seed " << seed << " r " << r;
      EXPECT_EQ(CheckCertificate(g, r, 1, AsPair(g, r, *p)), "") << "seed " << seed << " r " << r;
    }
  }
  // The search is incomplete, yet with the portfolio's budget it finds a
  // pair for all 713 of these (measured); demand at least 95%.
  EXPECT_GE(20 * found, 19 * not_robust) << found << " of " << not_robust;
}

// Two complete digraphs on 6 agents, each agent with one in-neighbour in the
// other: each half has one outside in-neighbour per agent, so it is closed
// for r = 2, and the pair exists.
TEST(LocalSearch, FindsPlantedHalves) {
  std::vector<Edge> edges;
  for (int h = 0; h < 2; ++h) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (i != j) edges.push_back({6 * h + i, 6 * h + j});
      }
      edges.push_back({6 * (1 - h) + i, 6 * h + i});
    }
  }
  const Digraph g(12, edges);
  auto p = LocalSearchClosedPair(g, 2, kSteps, std::nullopt);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(CheckCertificate(g, 2, 1, AsPair(g, 2, *p)), "");
}

// A 100-agent 8-in digraph at r = 5, beyond the exhaustive search: the pair
// found is checked by CheckCertificate, and the same call repeats it.
TEST(LocalSearch, FindsNearBisectionOfKInDigraph) {
  const Digraph g = KInDigraph(100, 8, 1);
  auto p = LocalSearchClosedPair(g, 5, kSteps, std::nullopt);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(CheckCertificate(g, 5, 1, AsPair(g, 5, *p)), "");
  EXPECT_GE(p->first.size() + p->second.size(), 80u);
  EXPECT_EQ(LocalSearchClosedPair(g, 5, kSteps, std::nullopt), p);
}

TEST(LocalSearch, NoStepsNoAnswer) {
  const Digraph g = KInDigraph(100, 8, 1);
  EXPECT_FALSE(LocalSearchClosedPair(g, 5, 0, std::nullopt).has_value());
  EXPECT_FALSE(LocalSearchClosedPair(Digraph(1, {}), 1, kSteps, std::nullopt).has_value());
}

TEST(LocalSearch, StopsAtPassedDeadline) {
  const Digraph g = KInDigraph(100, 9, 1);
  EXPECT_FALSE(
      LocalSearchClosedPair(g, 5, int64_t{1} << 40, std::chrono::steady_clock::now()).has_value());
}

}  // namespace
}  // namespace dpmsr
