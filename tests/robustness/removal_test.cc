// FindNonRobustRemoval on graphs worked out by hand in the comments, its
// certificates re-checked by the independent checker on G - F, its bad
// arguments, and the condition it decides (r = f + 1 = 2) on every digraph
// on 5 agents: between 3-robustness and (2,2)-robustness, with the counts of
// the recorded asynchronous verification (docs/verification.md: 5 graphs
// 3-robust; of the 501 (2,2)-robust only, 470 split by the gap attack and
// confirmed by exact runs, 31 where nothing was found).
#include "robustness/removal.h"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

// The certificate maps back to G, avoids F and proves G - F not r-robust.
void ExpectCertifies(const Digraph& g, const RemovalRefutation& found, int r) {
  std::vector<int> kept;
  const Digraph rest = WithoutAgents(g, found.removed, kept);
  std::vector<int> index(g.num_agents(), -1);
  for (size_t i = 0; i < kept.size(); ++i) index[kept[i]] = static_cast<int>(i);
  auto local = [&](const std::vector<int>& agents) {
    std::vector<int> out;
    for (int a : agents) {
      EXPECT_GE(index[a], 0) << "agent " << a << " of the certificate was removed";
      out.push_back(index[a]);
    }
    return out;
  };
  RobustnessPair pair = found.certificate;
  pair.s1 = local(pair.s1);
  pair.s2 = local(pair.s2);
  pair.x1 = local(pair.x1);
  pair.x2 = local(pair.x2);
  EXPECT_EQ(CheckCertificate(rest, r, 1, pair), "");
}

// K4 - v = K3: in K3 every agent has 2 in-neighbours outside a set of one
// and each agent of a pair has 1 outside it while the other set (one
// agent) has 2: 2-robust, so no F of at most one agent works.
TEST(FindNonRobustRemoval, CompleteGraphOnFourStaysTwoRobust) {
  EXPECT_FALSE(FindNonRobustRemoval(CompleteGraph(4), 1, 2).has_value());
  EXPECT_FALSE(FindNonRobustRemoval(CompleteGraph(5), 1, 2).has_value());
}

// Fig. 1 (1-based in-neighbours N1={2,4}, N2={1,4}, N3={2,4,5}, N4={1,2},
// N5={1,2,4}) is (2,2)-robust, so F = {} fails; removing agent 1 leaves
// agent 2 with the one in-neighbour 4 and {3, 4, 5} with only 2 outside:
// not 2-robust, so F = {1} (0-based {0}), the first set of size one.
TEST(FindNonRobustRemoval, Fig1FallsApartWithoutAgentOne) {
  const Digraph g = Fig1Graph();
  const auto found = FindNonRobustRemoval(g, 1, 2);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->removed, (std::vector<int>{0}));
  ExpectCertifies(g, *found, 2);
  // With f = 0 only F = {} is tried, and Fig. 1 is 2-robust.
  EXPECT_FALSE(FindNonRobustRemoval(g, 0, 2).has_value());
}

// The undirected path 1-2-3-4 is not 2-robust ({1} and {4} have one
// neighbour each outside): F = {} already.
TEST(FindNonRobustRemoval, PathFailsWithoutRemoval) {
  const Digraph path(4, {{0, 1}, {1, 0}, {1, 2}, {2, 1}, {2, 3}, {3, 2}});
  const auto found = FindNonRobustRemoval(path, 1, 2);
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(found->removed.empty());
  ExpectCertifies(path, *found, 2);
}

// On two agents a removal leaves one agent, where no two nonempty sets
// exist: only F = {} is decided (K2: each agent has one in-neighbour, not
// 2-robust, but 1-robust).
TEST(FindNonRobustRemoval, RemovalsLeavingOneAgentAreSkipped) {
  EXPECT_TRUE(FindNonRobustRemoval(CompleteGraph(2), 1, 2).has_value());
  EXPECT_FALSE(FindNonRobustRemoval(CompleteGraph(2), 1, 1).has_value());
}

TEST(FindNonRobustRemoval, RefusesImpossibleArguments) {
  try {
    FindNonRobustRemoval(CompleteGraph(4), 4, 2);
    FAIL() << "f = 4 on 4 agents accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "f");
  }
  try {
    FindNonRobustRemoval(CompleteGraph(4), 1, 0);
    FAIL() << "r = 0 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "r");
  }
}

// The two implications of robustness/removal.h hold on every digraph on 5
// agents, and the condition splits the (2,2)-robust, not 3-robust ones as
// the recorded runs did. A check that can fail: "(2,2)-robust implies the
// condition" is refuted by the 470 graphs it counts.
TEST(FindNonRobustRemoval, EveryDigraphOnFiveSitsBetweenTheConditions) {
  std::ifstream in(DPMSR_DIGRAPHS5);
  ASSERT_TRUE(in) << DPMSR_DIGRAPHS5;
  int graphs = 0, three_robust = 0, gap_fails = 0, gap_holds = 0;
  std::string line;
  while (std::getline(in, line)) {
    const Digraph g = ParseDigraph6(line, "digraphs5.d6");
    ++graphs;
    const bool condition = !FindNonRobustRemoval(g, 1, 2).has_value();
    const bool robust3 = IsRobust(g, 3, 1);
    const bool robust22 = IsRobust(g, 2, 2);
    EXPECT_TRUE(!robust3 || condition) << line << ": 3-robust but some G - F is not 2-robust";
    EXPECT_TRUE(!condition || robust22) << line << ": the condition holds, not (2,2)-robust";
    three_robust += robust3;
    if (robust22 && !robust3) ++(condition ? gap_holds : gap_fails);
  }
  EXPECT_EQ(graphs, 9608);
  EXPECT_EQ(three_robust, 5);
  EXPECT_EQ(gap_fails, 470);
  EXPECT_EQ(gap_holds, 31);
}

}  // namespace
}  // namespace dpmsr
