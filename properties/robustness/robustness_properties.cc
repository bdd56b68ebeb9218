// Lemma `lemma:robust graphs` and the agreement of the exact algorithms
// as RapidCheck properties over seeded random digraphs (n <= 10) and random
// undirected graphs. Connectivity and spanning trees are computed here by
// plain search, independently of the robustness code.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <vector>

#include "robustness/constructions.h"
#include "robustness/profile_lemmas.h"
#include "robustness/robustness.h"
#include "test_support/algorithm_variants.h"
#include "test_support/robustness_checks.h"

namespace dpmsr {
namespace {

struct Sample {
  Digraph g;
  RobustnessProfile exhaustive;
};

// A random digraph on 1..max_n agents with a random density, symmetric when
// `undirected`, and its exhaustive profile.
rc::Gen<Sample> GenSample(int max_n, bool undirected) {
  return rc::gen::map(rc::gen::tuple(rc::gen::inRange(1, max_n + 1), rc::gen::inRange(0, 101),
                                     rc::gen::arbitrary<uint64_t>()),
                      [undirected](const std::tuple<int, int, uint64_t>& t) {
                        auto [n, percent, seed] = t;
                        Digraph g = ErdosRenyiDigraph(n, percent / 100.0, seed);
                        if (undirected) g = g.Symmetrized();
                        RobustnessOptions ex;
                        ex.algorithm = RobustnessAlgorithm::kExhaustive;
                        return Sample{g, ComputeProfile(g, ex)};
                      });
}

// Agents reachable from `root` along edges, skipping `removed`.
std::vector<char> Reach(const Digraph& g, int root, const std::vector<char>& removed) {
  const int n = g.num_agents();
  std::vector<std::vector<int>> out(n);
  for (const Edge& e : g.edges()) out[e.from].push_back(e.to);
  std::vector<char> seen(n, 0);
  std::vector<int> stack = {root};
  seen[root] = 1;
  while (!stack.empty()) {
    int v = stack.back();
    stack.pop_back();
    for (int w : out[v]) {
      if (!removed[w] && !seen[w]) seen[w] = 1, stack.push_back(w);
    }
  }
  return seen;
}

// Some remaining agent reaches every remaining agent.
bool HasSpanningTree(const Digraph& g, const std::vector<char>& removed) {
  const int n = g.num_agents();
  for (int root = 0; root < n; ++root) {
    if (removed[root]) continue;
    std::vector<char> seen = Reach(g, root, removed);
    bool all = true;
    for (int v = 0; v < n; ++v) all &= removed[v] || seen[v];
    if (all) return true;
  }
  return std::count(removed.begin(), removed.end(), 0) == 0;
}

// Calls f(removed) for every set of exactly k removed agents.
template <typename F>
void ForEachRemoval(int n, int k, F&& f) {
  std::vector<char> removed(n, 0);
  std::fill(removed.end() - std::min(k, n), removed.end(), 1);
  do {
    f(removed);
  } while (std::next_permutation(removed.begin(), removed.end()));
}

// Vertex connectivity of an undirected graph: the least k such that some
// removal of k agents disconnects it (n - 1 for complete graphs).
int VertexConnectivity(const Digraph& g) {
  const int n = g.num_agents();
  for (int k = 0; k < n - 1; ++k) {
    bool cut = false;
    ForEachRemoval(n, k, [&](const std::vector<char>& removed) {
      if (cut) return;
      int root = static_cast<int>(std::find(removed.begin(), removed.end(), 0) - removed.begin());
      std::vector<char> seen = Reach(g, root, removed);
      for (int v = 0; v < n; ++v) cut |= !removed[v] && !seen[v];
    });
    if (cut) return k;
  }
  return n - 1;
}

// Every variant of tests/test_support/algorithm_variants.h against the
// exhaustive profile.
RC_GTEST_PROP(RobustnessProperties, EveryAlgorithmAgreesWithExhaustive, ()) {
  Sample s = *GenSample(13, false);
  for (const test::AlgorithmVariant& o : test::AlgorithmVariants()) {
    RC_LOG() << o.name << "\n";
    RobustnessProfile b = ComputeProfile(s.g, o.options);
    RC_ASSERT(b.complete());
    RC_ASSERT(b.s_upper == s.exhaustive.s_upper);
    RC_ASSERT(test::CheckProfileWitnesses(s.g, b) == "");
  }
}

// Deciding (r,s) directly agrees with the profile computed separately.
RC_GTEST_PROP(RobustnessProperties, DecisionMatchesProfile, ()) {
  Sample s = *GenSample(10, false);
  const int n = s.g.num_agents();
  int r = *rc::gen::inRange(1, (n + 1) / 2 + 1);
  int sv = *rc::gen::inRange(1, n + 1);
  RobustnessDecision d = DecideRobustness(s.g, r, sv);
  RC_ASSERT((d.verdict == Verdict::kRobust) == (sv <= s.exhaustive.s_upper[r - 1]));
  if (d.certificate) RC_ASSERT(CheckCertificate(s.g, r, sv, *d.certificate) == "");
}

// Lemma (i): (r,s) implies (r',s') for r' <= r, s' <= s.
RC_GTEST_PROP(RobustnessProperties, LemmaIMonotone, ()) {
  Sample s = *GenSample(10, false);
  RC_ASSERT(CheckLemmaIMonotone(s.exhaustive.s_upper) == "");
}

// Lemma (ii): (r,s) implies (r-1,s+1) (s+1 capped at n).
RC_GTEST_PROP(RobustnessProperties, LemmaIITradeRForS, ()) {
  Sample s = *GenSample(10, false);
  RC_ASSERT(CheckLemmaIITradeRForS(s.exhaustive.s_upper, s.g.num_agents()) == "");
}

// Lemma (iii) for undirected graphs: r-robust implies r-connected.
RC_GTEST_PROP(RobustnessProperties, LemmaIIIUndirectedConnectivity, ()) {
  Sample s = *GenSample(9, true);
  const int n = s.g.num_agents();
  RC_PRE(n >= 2);
  RC_ASSERT(VertexConnectivity(s.g) >= s.exhaustive.max_r_upper);
}

// Lemma (iii) for digraphs, read as: removing any r-1 agents of an r-robust
// digraph leaves a directed spanning tree (strong connectivity does not
// follow; see docs/robustness.md). With r = 1 this is Lemma (iv).
RC_GTEST_PROP(RobustnessProperties, LemmaIIIandIVSpanningTrees, ()) {
  Sample s = *GenSample(9, false);
  const int n = s.g.num_agents();
  const int r = s.exhaustive.max_r_upper;
  RC_PRE(r >= 1);
  for (int k = 0; k < std::min(r, n); ++k) {
    ForEachRemoval(
        n, k, [&](const std::vector<char>& removed) { RC_ASSERT(HasSpanningTree(s.g, removed)); });
  }
}

// Lemma (iv) converse direction used by the paper: 1-robust iff a directed
// spanning tree.
RC_GTEST_PROP(RobustnessProperties, OneRobustIffSpanningTree, ()) {
  Sample s = *GenSample(10, false);
  std::vector<char> none(s.g.num_agents(), 0);
  RC_ASSERT((s.exhaustive.s_upper[0] >= 1) == HasSpanningTree(s.g, none));
}

// Lemma (v): no graph on n >= 2 agents is (ceil(n/2)+1)-robust.
RC_GTEST_PROP(RobustnessProperties, LemmaVBound, ()) {
  Sample s = *GenSample(10, false);
  const int n = s.g.num_agents();
  RC_PRE(n >= 2);
  RobustnessOptions ex;
  ex.algorithm = RobustnessAlgorithm::kExhaustive;
  RC_ASSERT(DecideRobustness(s.g, (n + 1) / 2 + 1, 1, ex).verdict == Verdict::kNotRobust);
}

// "A graph is (r,s)-robust if it is (r+s-1)-robust."
RC_GTEST_PROP(RobustnessProperties, RPlusSMinusOneRobustImpliesRS, ()) {
  Sample s = *GenSample(10, false);
  RC_ASSERT(CheckRPlusSMinusOneImpliesRS(s.exhaustive.s_upper) == "");
}

// LeBlanc's growth keeps r-robustness.
RC_GTEST_PROP(RobustnessProperties, PreferentialAttachmentIsRRobust, ()) {
  int r = *rc::gen::inRange(1, 5);
  int n = *rc::gen::inRange(2 * r - 1, 2 * r + 12);
  uint64_t seed = *rc::gen::arbitrary<uint64_t>();
  Digraph g = PreferentialAttachmentGraph(n, r, seed);
  RC_ASSERT(DecideRobustness(g, r, 1).verdict == Verdict::kRobust);
}

}  // namespace
}  // namespace dpmsr
