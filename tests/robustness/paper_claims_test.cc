// The robustness claims of Dibaji & Ishii (2017), checked exhaustively.
// True claims are asserted as stated; claims found false are asserted as
// findings, each with its counterexample re-checked by CheckCertificate (see
// docs/robustness.md).
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "robustness/constructions.h"
#include "robustness/graph_io.h"
#include "robustness/robustness.h"
#include "test_support/child_process.h"

namespace dpmsr {
namespace {

const RobustnessAlgorithm kBoth[] = {RobustnessAlgorithm::kExhaustive,
                                     RobustnessAlgorithm::kBranchAndBound};

Verdict Decide(const Digraph& g, int r, int s, RobustnessAlgorithm a) {
  RobustnessOptions o;
  o.algorithm = a;
  RobustnessDecision d = DecideRobustness(g, r, s, o);
  if (d.certificate) {
    EXPECT_EQ(CheckCertificate(g, r, s, *d.certificate), "");
  }
  return d.verdict;
}

Digraph Without(const Digraph& g, const Edge& drop) {
  std::vector<Edge> edges;
  for (const Edge& e : g.edges()) {
    if (!(e == drop)) edges.push_back(e);
  }
  return Digraph(g.num_agents(), edges);
}

// Section `graphnot`: "The graph with five nodes in Fig. 1 is (2,2)-robust,
// but not 3-robust; further, removing any edge destroys its
// (2,2)-robustness." Holds.
TEST(PaperClaims, Fig1) {
  Digraph g = Fig1Graph();
  for (auto a : kBoth) {
    EXPECT_EQ(Decide(g, 2, 2, a), Verdict::kRobust);
    EXPECT_EQ(Decide(g, 3, 1, a), Verdict::kNotRobust);
    for (const Edge& e : g.edges()) {
      EXPECT_EQ(Decide(Without(g, e), 2, 2, a), Verdict::kNotRobust) << EdgeName(e);
    }
  }
  // Section `sect: simulations`: without edge (2,5) "the graph is in fact no
  // longer (2,2)-robust" and agent 5 has two neighbours. Holds.
  Digraph h = Without(g, {1, 4});
  EXPECT_EQ(h.in_degree(4), 2);
  EXPECT_EQ(Decide(h, 2, 2, RobustnessAlgorithm::kExhaustive), Verdict::kNotRobust);
}

// Section `sect: simulations`: the complete graph "is the only 3-robust
// graph with 5 nodes". Finding: false. Among all 9608 digraphs on 5 agents
// (up to isomorphism) five are 3-robust: K5, K5 minus one edge, K5 minus
// both edges between two agents (so also false for undirected graphs), K5
// minus the edges (4,5),(5,3), and K5 minus the directed 3-cycle
// (3,5),(5,4),(4,3) with 17 edges. K5 is the only (3,2)-robust one.
TEST(PaperClaims, K5IsNotTheOnly3RobustGraphOn5Agents) {
  std::string text = test::RunShell("nauty-geng -q 5 | nauty-directg -q").out;
  ASSERT_FALSE(text.empty()) << "needs nauty-geng and nauty-directg";
  std::vector<Digraph> all = ReadGraphs(text, GraphFormat::kDigraph6, "directg");
  ASSERT_EQ(all.size(), 9608u);
  std::vector<int> robust_edges;
  int robust_3_2 = 0;
  for (const Digraph& g : all) {
    if (Decide(g, 3, 1, RobustnessAlgorithm::kExhaustive) == Verdict::kRobust) {
      robust_edges.push_back(g.num_edges());
    }
    if (Decide(g, 3, 2, RobustnessAlgorithm::kExhaustive) == Verdict::kRobust) {
      ++robust_3_2;
      EXPECT_EQ(g.num_edges(), 20);
    }
  }
  std::sort(robust_edges.begin(), robust_edges.end());
  EXPECT_EQ(robust_edges, (std::vector<int>{17, 18, 18, 19, 20}));
  EXPECT_EQ(robust_3_2, 1);
  // By hand, K5 without edge (5,4): a set S with X^3_S empty needs every
  // agent of S to have <= 2 in-neighbours outside S; an agent other than 4
  // has 5 - |S| outside, so |S| >= 3 unless S = {4, x}, where x has 3
  // outside. Two disjoint sets of size >= 3 do not fit in 5 agents.
  Digraph k5_minus = Without(CompleteGraph(5), {4, 3});
  for (auto a : kBoth) EXPECT_EQ(Decide(k5_minus, 3, 1, a), Verdict::kRobust);
}

// The certificate that the Proposition's graph is not (f+1,f+1)-robust, for
// every wiring the text allows: S1 = G1 u G4, S2 = G2 u G3. G1 agents have
// no in-neighbour outside S1, G4 agents f (from G2) < f+1, G3 agents f (from
// G1) < f+1, and only the f agents of G2 (2f from G1) are in X: cost f.
RobustnessPair PropositionCertificate(int f) {
  RobustnessPair p;
  p.r = f + 1;
  for (int v = 0; v < 4 * f; ++v) p.s1.push_back(v);
  for (int v = 6 * f; v < 7 * f; ++v) p.s1.push_back(v);
  for (int v = 4 * f; v < 6 * f; ++v) p.s2.push_back(v);
  for (int v = 4 * f; v < 5 * f; ++v) p.x2.push_back(v);
  return p;
}

// Proof of Proposition `Prop: Asynch2frobust`: "the graph in Fig. [AsyncProp]
// is 2f-robust and (f+1,f+1)-robust", with "minimum degree 2f+1 or
// greater". Findings: 2f-robust holds; (f+1,f+1)-robust is false for every
// f and every wiring; the minimum in-degree is 3f-1, below 2f+1 for f = 1.
TEST(PaperClaims, PropositionGraph) {
  for (int f = 1; f <= 3; ++f) {
    Digraph g = PropositionGraph(f, LiteralPropositionWiring(f));
    int min_degree = g.in_degree(0);
    for (int i = 0; i < g.num_agents(); ++i) min_degree = std::min(min_degree, g.in_degree(i));
    EXPECT_EQ(min_degree, 3 * f - 1);
    EXPECT_EQ(Decide(g, 2 * f, 1, RobustnessAlgorithm::kBranchAndBound), Verdict::kRobust);
    EXPECT_EQ(Decide(g, f + 1, f + 1, RobustnessAlgorithm::kBranchAndBound), Verdict::kNotRobust);
    if (g.num_agents() <= kMaxExhaustive) {
      EXPECT_EQ(Decide(g, 2 * f, 1, RobustnessAlgorithm::kExhaustive), Verdict::kRobust);
    }
  }
  for (int f = 1; f <= 6; ++f) {
    EXPECT_EQ(CheckCertificate(PropositionGraph(f, LiteralPropositionWiring(f)), f + 1, f + 1,
                               PropositionCertificate(f)),
              "")
        << f;
  }
  // f = 2, every wiring up to the symmetry of G1 (complete): the first G2
  // agent takes G1 agents 0..3, the second overlaps it in k = 0..4 agents,
  // the G3 agents take any 2 of the 8 (3920 wirings).
  std::vector<std::vector<int>> pairs;
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) pairs.push_back({i, j});
  }
  for (int k = 0; k <= 4; ++k) {
    std::vector<int> second;
    for (int i = 0; i < k; ++i) second.push_back(i);
    for (int i = 0; i < 4 - k; ++i) second.push_back(4 + i);
    for (const auto& c : pairs) {
      for (const auto& d : pairs) {
        PropositionWiring w{{{0, 1, 2, 3}, second}, {c, d}};
        Digraph g = PropositionGraph(2, w);
        EXPECT_EQ(Decide(g, 4, 1, RobustnessAlgorithm::kBranchAndBound), Verdict::kRobust);
        EXPECT_EQ(CheckCertificate(g, 3, 3, PropositionCertificate(2)), "");
      }
    }
  }
  // f = 1, all 24 wirings: G2's agent picks 2 of the 4 agents of G1, G3's 1.
  for (int m = 0; m < 16; ++m) {
    if (__builtin_popcount(m) != 2) continue;
    std::vector<int> two;
    for (int v = 0; v < 4; ++v) {
      if ((m >> v) & 1) two.push_back(v);
    }
    for (int one = 0; one < 4; ++one) {
      PropositionWiring w{{two}, {{one}}};
      Digraph g = PropositionGraph(1, w);
      EXPECT_EQ(Decide(g, 2, 1, RobustnessAlgorithm::kExhaustive), Verdict::kRobust);
      EXPECT_EQ(CheckCertificate(g, 2, 2, PropositionCertificate(1)), "");
    }
  }
}

// Lemma (iii) "r-robust implies r-connected" read with strong connectivity
// is false for digraphs: the path 1 -> 2 -> 3 is 1-robust (robustness_test)
// but agent 1 is reached by nobody. The second half, "an r-connected graph
// is not necessarily r-robust", holds: the 6-cycle is 2-connected, and
// S1 = {1,2,3}, S2 = {4,5,6} give every agent at most one in-neighbour
// outside, so it is not 2-robust.
TEST(PaperClaims, LemmaIIIExamples) {
  Digraph path(3, {{0, 1}, {1, 2}});
  EXPECT_EQ(Decide(path, 1, 1, RobustnessAlgorithm::kExhaustive), Verdict::kRobust);
  Digraph cycle = CirculantGraph(6, 1);
  RobustnessPair halves{2, {0, 1, 2}, {3, 4, 5}, {}, {}};
  EXPECT_EQ(CheckCertificate(cycle, 2, 1, halves), "");
  for (auto a : kBoth) EXPECT_EQ(Decide(cycle, 2, 1, a), Verdict::kNotRobust);
}

}  // namespace
}  // namespace dpmsr
