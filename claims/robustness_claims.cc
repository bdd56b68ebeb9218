// The robustness claims: Definition `(def:robustgraph)`, Lemma
// `lemma:robust graphs`, the Fig. 1 statements, the Proposition's graph,
// added links and "the only 3-robust graph with 5 nodes". The families are
// claims/small_graphs.h's; the decision procedure is the robustness
// library's, checked against the definition read literally (every pair of
// nonempty disjoint sets, LiteralSMax below).
#include <algorithm>
#include <functional>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "claims/claim_checks.h"
#include "claims/small_graphs.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"
#include "robustness/profile_lemmas.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

// Definition `(def:robustgraph)` read literally: over every pair of
// nonempty disjoint S1, S2 (3^n assignments) with X^r_S1 != S1 and
// X^r_S2 != S2, the smallest |X^r_S1| + |X^r_S2|; the graph is
// (r,s)-robust iff s <= that minimum. Returns min(n, minimum): the largest s
// with (r,s)-robustness, or 0 when not r-robust. n <= 8.
int LiteralSMax(const Digraph& g, int r) {
  const int n = g.num_agents();
  int best = n;
  std::vector<int> side(n, 0);  // 0 outside, 1 in S1, 2 in S2
  std::function<void(int)> visit = [&](int i) {
    if (i < n) {
      for (int s = 0; s < 3; ++s) {
        side[i] = s;
        visit(i + 1);
      }
      return;
    }
    int size[3] = {0, 0, 0}, reach[3] = {0, 0, 0};
    for (int a = 0; a < n; ++a) {
      ++size[side[a]];
      if (side[a] == 0) continue;
      int outside = 0;
      for (int j : g.in_neighbours(a)) outside += side[j] != side[a];
      if (outside >= r) ++reach[side[a]];
    }
    if (size[1] == 0 || size[2] == 0) return;
    if (reach[1] == size[1] || reach[2] == size[2]) return;
    best = std::min(best, reach[1] + reach[2]);
  };
  visit(0);
  return best;
}

int CeilHalf(int n) { return (n + 1) / 2; }

// The family of the exhaustive robustness checks: every digraph on 1..4
// agents and every graph on 5 (and 6 with the full budget) agents.
struct Family {
  std::string name;
  std::vector<Digraph> graphs;
};

Family RobustnessFamily(const ClaimContext& context) {
  Family f;
  for (int n = 1; n <= 4; ++n) {
    for (Digraph& g : AllDigraphs(n)) f.graphs.push_back(std::move(g));
  }
  const int undirected = context.full() ? 6 : 5;
  for (int n = 5; n <= undirected; ++n) {
    for (Digraph& g : AllGraphs(n)) f.graphs.push_back(std::move(g));
  }
  f.name = fmt::format("every digraph on 1-4 agents and every graph on 5{} agents ({} graphs)",
                       context.full() ? "-6" : "", f.graphs.size());
  return f;
}

// s_max per r = 1..ceil(n/2), decided exactly.
std::vector<int> Profile(const Digraph& g) {
  RobustnessOptions o;
  o.algorithm = RobustnessAlgorithm::kBranchAndBound;
  return ComputeProfile(g, o).s_upper;
}

// Runs `check` (empty string: holds) on every graph of the family and
// reports the first failure as a counterexample file.
ClaimResult OverFamily(ClaimContext& context, const std::string& label, const std::string& what,
                       const std::function<std::string(const Digraph&)>& check) {
  const Family family = RobustnessFamily(context);
  for (const Digraph& g : family.graphs) {
    const std::string problem = check(g);
    if (!problem.empty()) {
      ClaimResult r = Result(ClaimStatus::kRefuted, fmt::format("{} fails on a graph of {}: {}.",
                                                                what, family.name, problem));
      r.files.push_back(context.Write("evidence/" + Slug(label) + ".edgelist", ToEdgeList(g)));
      return r;
    }
  }
  ClaimResult r = Result(ClaimStatus::kReproduced,
                         fmt::format("{} holds on {}, each decided exactly.", what, family.name));
  r.values["graphs"] = std::to_string(family.graphs.size());
  return r;
}

// How many agents not removed `root` reaches over out-edges (itself included).
int Reached(const Digraph& g, const std::vector<bool>& removed, int root) {
  const int n = g.num_agents();
  std::vector<bool> seen(n, false);
  std::vector<int> todo = {root};
  seen[root] = true;
  int count = 1;
  while (!todo.empty()) {
    const int a = todo.back();
    todo.pop_back();
    for (int b = 0; b < n; ++b) {
      if (!removed[b] && !seen[b] && g.HasEdge(a, b)) {
        seen[b] = true;
        ++count;
        todo.push_back(b);
      }
    }
  }
  return count;
}

// Some agent not removed reaches every agent not removed (true when none is
// left).
bool HasSpanningTree(const Digraph& g, const std::vector<bool>& removed) {
  const int alive = static_cast<int>(std::count(removed.begin(), removed.end(), false));
  for (int root = 0; root < g.num_agents(); ++root) {
    if (!removed[root] && Reached(g, removed, root) == alive) return true;
  }
  return alive == 0;
}

// Whether the graph stays strongly connected (or, with `tree`, keeps a
// directed spanning tree) after removing any k agents, with at least one
// agent left.
bool SurvivesRemoving(const Digraph& g, int k, bool tree) {
  const int n = g.num_agents();
  if (k >= n) return false;
  for (uint32_t m = 0; m < (1u << n); ++m) {
    if (__builtin_popcount(m) != k) continue;
    std::vector<bool> removed(n);
    for (int i = 0; i < n; ++i) removed[i] = (m >> i) & 1;
    if (tree) {
      if (!HasSpanningTree(g, removed)) return false;
      continue;
    }
    for (int root = 0; root < n; ++root) {
      if (!removed[root] && Reached(g, removed, root) != n - k) return false;
    }
  }
  return true;
}

int MaxR(const std::vector<int>& s_max) {
  int r = 0;
  while (r < static_cast<int>(s_max.size()) && s_max[r] >= 1) ++r;
  return r;
}

Digraph Without(const Digraph& g, const Edge& drop) {
  std::vector<Edge> edges;
  for (const Edge& e : g.edges()) {
    if (!(e == drop)) edges.push_back(e);
  }
  return Digraph(g.num_agents(), edges);
}

std::string PairJson(const RobustnessPair& p, int s) {
  const auto one_based = [](const std::vector<int>& v) {
    std::vector<int> w;
    for (int a : v) w.push_back(a + 1);
    return w;
  };
  nlohmann::json j = {{"not robust", {{"r", p.r}, {"s", s}}},
                      {"S1", one_based(p.s1)},
                      {"S2", one_based(p.s2)},
                      {"X1", one_based(p.x1)},
                      {"X2", one_based(p.x2)}};
  return j.dump(1) + "\n";
}

ClaimResult Definition(ClaimContext& context) {
  return OverFamily(context, "(def:robustgraph)",
                    "The decision procedure's profile equals the definition read literally "
                    "(every pair of nonempty disjoint sets) for r = 1..ceil(n/2)",
                    [](const Digraph& g) -> std::string {
                      const std::vector<int> p = Profile(g);
                      for (int r = 1; r <= static_cast<int>(p.size()); ++r) {
                        const int literal = LiteralSMax(g, r);
                        if (literal != p[r - 1])
                          return fmt::format(
                              "r = {}: the definition gives s_max = {}, the "
                              "decision procedure {}",
                              r, literal, p[r - 1]);
                      }
                      return "";
                    });
}

ClaimResult LemmaIII(ClaimContext& context) {
  // Strong r-connectivity: n > r and removing any r - 1 agents leaves the
  // graph strongly connected.
  const Family family = RobustnessFamily(context);
  std::optional<Digraph> smallest;
  int failures = 0, tree_failures = 0, undirected_failures = 0;
  for (const Digraph& g : family.graphs) {
    const int r = MaxR(Profile(g));
    if (r == 0 || g.num_agents() == 1) continue;  // one agent: not r-connected by convention
    bool symmetric = true;
    for (const Edge& e : g.edges()) symmetric = symmetric && g.HasEdge(e.to, e.from);
    const bool strong = g.num_agents() > r && SurvivesRemoving(g, r - 1, false);
    if (!strong) {
      ++failures;
      if (symmetric) ++undirected_failures;
      if (!smallest || g.num_agents() < smallest->num_agents() ||
          (g.num_agents() == smallest->num_agents() && g.num_edges() < smallest->num_edges()))
        smallest = g;
    }
    if (!SurvivesRemoving(g, r - 1, true)) ++tree_failures;
  }
  const std::string weaker = fmt::format(
      "Weaker readings on the same family: removing any r - 1 agents leaves a "
      "directed spanning tree ({} failures); for undirected graphs, r-robust implies vertex "
      "connectivity >= r ({} failures).",
      tree_failures, undirected_failures);
  if (failures == 0)
    return Result(
        ClaimStatus::kReproduced,
        fmt::format("Every r-robust graph of {} is strongly r-connected. {}", family.name, weaker));
  ClaimResult r = Result(
      ClaimStatus::kRefuted,
      fmt::format("Read with strong connectivity, false for digraphs: on {}, {} r-robust graphs "
                  "(r = their largest, n >= 2) are not strongly r-connected; the smallest, on {} "
                  "agents with {} edge(s), is in the file (a directed path is 1-robust, yet its "
                  "first agent is reached by nobody). {}",
                  family.name, failures, smallest->num_agents(), smallest->num_edges(), weaker));
  r.files.push_back(
      context.Write("evidence/" + Slug("lemma:robust graphs (iii) r-connected") + ".edgelist",
                    ToEdgeList(*smallest)));
  r.values["not strongly r-connected"] = std::to_string(failures);
  return r;
}

ClaimResult LemmaIIIConverse(ClaimContext& context) {
  const Digraph cycle = CirculantGraph(6, 1);
  const RobustnessPair halves{2, {0, 1, 2}, {3, 4, 5}, {}, {}};
  const bool connected = SurvivesRemoving(cycle, 1, false);
  const std::string certificate = CheckCertificate(cycle, 2, 1, halves);
  const bool robust = IsRobust(cycle, 2, 1);
  if (!connected || !certificate.empty() || robust)
    return Result(ClaimStatus::kNotCheckable,
                  fmt::format("The example meant to show it, the 6-cycle, is {}2-connected and {}"
                              "2-robust (certificate: {}); no other example is tried.",
                              connected ? "" : "not ", robust ? "" : "not ",
                              certificate.empty() ? "accepted" : certificate));
  ClaimResult r = Result(ClaimStatus::kReproduced,
                         "The undirected 6-cycle is 2-connected (removing any one agent leaves it "
                         "connected, checked by enumeration) but not 2-robust: S1 = {1,2,3}, "
                         "S2 = {4,5,6} give every agent one in-neighbour outside (the certificate "
                         "checker accepts the pair; the decision procedure agrees).");
  r.files.push_back(context.Write("evidence/6-cycle.edgelist", ToEdgeList(cycle)));
  return r;
}

ClaimResult Fig1(ClaimContext& context) {
  const Digraph g = Fig1Graph();
  const bool robust22 = IsRobust(g, 2, 2), robust3 = IsRobust(g, 3, 1);
  int destroyed = 0;
  for (const Edge& e : g.edges()) destroyed += !IsRobust(Without(g, e), 2, 2);
  ClaimResult r;
  r.values["(2,2)-robust"] = robust22 ? "yes" : "no";
  r.values["3-robust"] = robust3 ? "yes" : "no";
  r.values["edges whose removal destroys (2,2)"] =
      fmt::format("{} of {}", destroyed, g.num_edges());
  const bool holds = robust22 && !robust3 && destroyed == g.num_edges();
  r.status = holds ? ClaimStatus::kReproduced : ClaimStatus::kRefuted;
  r.evidence = fmt::format(
      "Fig. 1 (in-neighbours N1 = {{2,4}}, N2 = {{1,4}}, N3 = {{2,4,5}}, N4 = {{1,2}}, "
      "N5 = {{1,2,4}}, as the paper's example needs it): (2,2)-robust {}, 3-robust {}; removing "
      "each of its {} edges destroys (2,2)-robustness in {} cases (decided exactly).",
      r.values["(2,2)-robust"], r.values["3-robust"], g.num_edges(), destroyed);
  r.files.push_back(context.Write("evidence/fig1.edgelist", ToEdgeList(g)));
  return r;
}

}  // namespace

// A 3-robust graph has at most one agent of in-degree < 3 (two such agents,
// as singletons, would break the definition), so only the labelled digraphs
// whose in-sets meet that are decided: 5^5 + 5 * 11 * 5^4 = 37500.

std::vector<Digraph> ThreeRobustDigraphsOnFive() {
  std::vector<std::vector<int>> in_sets[2];  // [0]: size >= 3, [1]: any
  for (int mask = 0; mask < 16; ++mask) {
    std::vector<int> set;
    for (int b = 0; b < 4; ++b) {
      if ((mask >> b) & 1) set.push_back(b);
    }
    if (set.size() >= 3) in_sets[0].push_back(set);
    in_sets[1].push_back(set);
  }
  std::set<uint64_t> forms;
  std::vector<Digraph> found;
  std::vector<int> choice(5, 0);
  for (int low = -1; low < 5; ++low) {  // the agent allowed in-degree < 3 (-1: none)
    std::function<void(int, std::vector<Edge>&)> visit = [&](int i, std::vector<Edge>& edges) {
      if (i == 5) {
        const Digraph g(5, edges);
        if (IsRobust(g, 3, 1) && forms.insert(CanonicalForm(g)).second) found.push_back(g);
        return;
      }
      for (const std::vector<int>& set : in_sets[i == low ? 1 : 0]) {
        if (i == low && set.size() >= 3) continue;  // counted with low = -1
        const size_t before = edges.size();
        for (int b : set) edges.push_back({b < i ? b : b + 1, i});
        visit(i + 1, edges);
        edges.resize(before);
      }
    };
    std::vector<Edge> edges;
    visit(0, edges);
  }
  return found;
}

namespace {

ClaimResult OnlyThreeRobust(ClaimContext& context) {
  const std::vector<Digraph> all = ThreeRobustDigraphsOnFive();
  std::vector<int> edges;
  int robust_3_2 = 0;
  for (const Digraph& g : all) {
    edges.push_back(g.num_edges());
    robust_3_2 += IsRobust(g, 3, 2);
  }
  std::sort(edges.begin(), edges.end());
  const Digraph counterexample = Without(CompleteGraph(5), {4, 3});  // no edge (5,4)
  ClaimResult r;
  r.values["3-robust digraphs on 5 agents"] = std::to_string(all.size());
  r.values["their edges"] = fmt::format("{}", fmt::join(edges, ", "));
  r.values["(3,2)-robust"] = std::to_string(robust_3_2);
  if (all.size() == 1) {
    r.status = ClaimStatus::kReproduced;
    r.evidence = "The complete graph is the only 3-robust digraph on 5 agents.";
    return r;
  }
  r.status = ClaimStatus::kRefuted;
  r.evidence = fmt::format(
      "Up to isomorphism {} digraphs on 5 agents are 3-robust, with {} edges (every labelled "
      "digraph with at most one agent of in-degree < 3 decided exactly, then reduced by "
      "canonical form; nauty-geng 5 | nauty-directg gives the same five, docs/robustness.md). "
      "Counterexample: K5 without the edge (5,4), {} 3-robust; the undirected K5 minus an edge "
      "is 3-robust too. What holds: K5 is the only (3,2)-robust one ({} found).",
      all.size(), r.values["their edges"], IsRobust(counterexample, 3, 1) ? "decided" : "NOT",
      robust_3_2);
  r.files.push_back(context.Write("evidence/k5-without-5-4.edgelist", ToEdgeList(counterexample)));
  return r;
}

// Proposition graph certificate: S1 = G1 u G4, S2 = G2 u G3 (docs/robustness.md).
RobustnessPair PropositionCertificate(int f) {
  RobustnessPair p;
  p.r = f + 1;
  for (int v = 0; v < 4 * f; ++v) p.s1.push_back(v);
  for (int v = 6 * f; v < 7 * f; ++v) p.s1.push_back(v);
  for (int v = 4 * f; v < 6 * f; ++v) p.s2.push_back(v);
  for (int v = 4 * f; v < 5 * f; ++v) p.x2.push_back(v);
  return p;
}

// Every wiring of f = 1 (24), and with the full budget every wiring of
// f = 2 up to the symmetry of G1 (3920).
std::vector<Digraph> PropositionWirings(int f) {
  std::vector<Digraph> graphs;
  if (f == 1) {
    for (int m = 0; m < 16; ++m) {
      if (__builtin_popcount(m) != 2) continue;
      std::vector<int> two;
      for (int v = 0; v < 4; ++v) {
        if ((m >> v) & 1) two.push_back(v);
      }
      for (int one = 0; one < 4; ++one) graphs.push_back(PropositionGraph(1, {{two}, {{one}}}));
    }
    return graphs;
  }
  std::vector<std::vector<int>> pairs;
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) pairs.push_back({i, j});
  }
  for (int k = 0; k <= 4; ++k) {
    std::vector<int> second;
    for (int i = 0; i < k; ++i) second.push_back(i);
    for (int i = 0; i < 4 - k; ++i) second.push_back(4 + i);
    for (const auto& c : pairs) {
      for (const auto& d : pairs)
        graphs.push_back(PropositionGraph(2, {{{0, 1, 2, 3}, second}, {c, d}}));
    }
  }
  return graphs;
}

ClaimResult PropositionTwoFRobust(ClaimContext& context) {
  int checked = 0;
  for (int f = 1; f <= 3; ++f) {
    if (!IsRobust(PropositionGraph(f, LiteralPropositionWiring(f)), 2 * f, 1))
      return Result(ClaimStatus::kRefuted,
                    fmt::format("f = {}: the literal wiring is not 2f-robust", f));
    ++checked;
  }
  std::vector<int> wiring_fs = {1};
  if (context.full()) wiring_fs.push_back(2);
  for (int f : wiring_fs) {
    for (const Digraph& g : PropositionWirings(f)) {
      if (!IsRobust(g, 2 * f, 1)) {
        ClaimResult r =
            Result(ClaimStatus::kRefuted, fmt::format("f = {}: a wiring is not 2f-robust", f));
        r.files.push_back(
            context.Write("evidence/proposition-not-2f-robust.edgelist", ToEdgeList(g)));
        return r;
      }
      ++checked;
    }
  }
  ClaimResult r = Result(
      ClaimStatus::kReproduced,
      fmt::format("2f-robust, decided exactly, for the literal wiring with f = 1, 2, 3 and for "
                  "every wiring the text allows with f = 1 (24){} ({} graphs).",
                  context.full() ? " and f = 2 (3920, up to the symmetry of G1)" : "", checked));
  r.files.push_back(context.Write("evidence/proposition-graph-f1.edgelist",
                                  ToEdgeList(PropositionGraph(1, LiteralPropositionWiring(1)))));
  return r;
}

ClaimResult PropositionFPlusOne(ClaimContext& context) {
  // The decisions settle the claim; the certificate explains them.
  for (int f = 1; f <= 3; ++f) {
    if (IsRobust(PropositionGraph(f, LiteralPropositionWiring(f)), f + 1, f + 1))
      return Result(ClaimStatus::kReproduced,
                    fmt::format("(f+1,f+1)-robust for f = {}, decided exactly.", f));
  }
  std::vector<std::string> problems;
  for (int f = 1; f <= 6; ++f) {
    const Digraph g = PropositionGraph(f, LiteralPropositionWiring(f));
    const std::string problem = CheckCertificate(g, f + 1, f + 1, PropositionCertificate(f));
    if (!problem.empty()) problems.push_back(fmt::format("f = {}: {}", f, problem));
  }
  for (const Digraph& g : PropositionWirings(1)) {
    const std::string problem = CheckCertificate(g, 2, 2, PropositionCertificate(1));
    if (!problem.empty()) problems.push_back("a wiring of f = 1: " + problem);
  }
  if (!problems.empty())
    return Result(ClaimStatus::kRefuted,
                  fmt::format("Not (f+1,f+1)-robust for f = 1, 2, 3 (decided exactly), but the "
                              "certificate of docs/robustness.md does not apply: {}",
                              fmt::join(problems, "; ")));
  ClaimResult r = Result(
      ClaimStatus::kRefuted,
      "Not (f+1,f+1)-robust for any f and any wiring: S1 = G1 u G4, S2 = G2 u G3 (agents of G1 "
      "have no in-neighbour outside S1, of G4 f < f+1 from G2, of G3 f < f+1 from G1; only the f "
      "agents of G2 are in X), cost f < f+1. The certificate checker accepts it for f = 1..6 with "
      "the literal wiring and for all 24 wirings of f = 1; the decision procedure agrees for "
      "f = 1, 2, 3. The proposition needs only 2f-robustness, which holds.");
  const Digraph g = PropositionGraph(1, LiteralPropositionWiring(1));
  r.files.push_back(context.Write("evidence/proposition-graph-f1.edgelist", ToEdgeList(g)));
  r.files.push_back(context.Write("evidence/proposition-not-22-robust.json",
                                  PairJson(PropositionCertificate(1), 2)));
  return r;
}

ClaimResult PropositionMinimumDegree(ClaimContext& context) {
  std::vector<std::string> degrees;
  bool below = false;
  for (int f = 1; f <= 4; ++f) {
    const Digraph g = PropositionGraph(f, LiteralPropositionWiring(f));
    int d = g.in_degree(0);
    for (int i = 0; i < g.num_agents(); ++i) d = std::min(d, g.in_degree(i));
    degrees.push_back(fmt::format("f = {}: {} (2f+1 = {})", f, d, 2 * f + 1));
    below = below || d < 2 * f + 1;
  }
  ClaimResult r = Result(below ? ClaimStatus::kRefuted : ClaimStatus::kReproduced,
                         fmt::format("Minimum in-degree of the graph as described: {}. Agents of "
                                     "G2 receive 2f (G1) + f - 1 (G2), those of G3 f + f + f - 1: "
                                     "3f - 1, below 2f + 1 for f = 1; no wiring changes it.",
                                     fmt::join(degrees, "; ")));
  r.files.push_back(context.Write("evidence/proposition-graph-f1.edgelist",
                                  ToEdgeList(PropositionGraph(1, LiteralPropositionWiring(1)))));
  return r;
}

ClaimResult AddedLinks(ClaimContext& context) {
  return OverFamily(context, "remark: added links",
                    "Adding any one edge never lowers an entry of the robustness profile",
                    [](const Digraph& g) -> std::string {
                      const std::vector<int> p = Profile(g);
                      for (int i = 0; i < g.num_agents(); ++i) {
                        for (int j = 0; j < g.num_agents(); ++j) {
                          if (i == j || g.HasEdge(i, j)) continue;
                          std::vector<Edge> edges = g.edges();
                          edges.push_back({i, j});
                          const std::vector<int> q = Profile(Digraph(g.num_agents(), edges));
                          for (size_t r = 0; r < p.size(); ++r) {
                            if (q[r] < p[r])
                              return fmt::format("adding ({},{}) lowers s_max({}) from {} to {}",
                                                 i + 1, j + 1, r + 1, p[r], q[r]);
                          }
                        }
                      }
                      return "";
                    });
}

}  // namespace

void AddRobustnessChecks(CheckTable& t) {
  t["(def:robustgraph)"] = Definition;
  t["lemma:robust graphs (i)"] = [](ClaimContext& c) {
    return OverFamily(c, "lemma:robust graphs (i)", "s_max non-increasing in r (Lemma (i))",
                      [](const Digraph& g) { return CheckLemmaIMonotone(Profile(g)); });
  };
  t["lemma:robust graphs (ii)"] = [](ClaimContext& c) {
    return OverFamily(
        c, "lemma:robust graphs (ii)", "(r,s)-robust implies (r-1,s+1)-robust",
        [](const Digraph& g) { return CheckLemmaIITradeRForS(Profile(g), g.num_agents()); });
  };
  t["lemma:robust graphs (iii) r-connected"] = LemmaIII;
  t["lemma:robust graphs (iii) not conversely"] = LemmaIIIConverse;
  t["lemma:robust graphs (iv)"] = [](ClaimContext& c) {
    return OverFamily(
        c, "lemma:robust graphs (iv)",
        "1-robust iff a directed spanning tree (so every r-robust graph, r >= 1, has one)",
        [](const Digraph& g) -> std::string {
          const bool robust = Profile(g)[0] >= 1;
          const bool tree = HasSpanningTree(g, std::vector<bool>(g.num_agents(), false));
          if (robust && !tree) return "1-robust without a spanning tree";
          if (!robust && tree) return "a spanning tree but not 1-robust";
          return "";
        });
  };
  t["lemma:robust graphs (v) bound"] = [](ClaimContext& c) {
    return OverFamily(c, "lemma:robust graphs (v) bound",
                      "The definition read literally gives no r-robust graph with r > ceil(n/2)",
                      [](const Digraph& g) -> std::string {
                        for (int r = CeilHalf(g.num_agents()) + 1; r <= g.num_agents(); ++r) {
                          if (LiteralSMax(g, r) >= 1) return fmt::format("{}-robust", r);
                        }
                        return "";
                      });
  };
  t["lemma:robust graphs (v) complete"] = [](ClaimContext& c) {
    const int largest = c.full() ? 12 : 9;
    for (int n = 1; n <= largest; ++n) {
      const std::vector<int> p = Profile(CompleteGraph(n));
      for (int r = 1; r <= CeilHalf(n); ++r) {
        if (p[r - 1] != n)
          return Result(ClaimStatus::kRefuted,
                        fmt::format("K{}: s_max({}) = {} < n", n, r, p[r - 1]));
      }
    }
    return Result(ClaimStatus::kReproduced,
                  fmt::format("K_n is (r,n)-robust for every r <= ceil(n/2), n = 1..{} (profiles "
                              "decided exactly).",
                              largest));
  };
  t["lemma:robust graphs (moreover)"] = [](ClaimContext& c) {
    return OverFamily(c, "lemma:robust graphs (moreover)", "(r+s-1)-robust implies (r,s)-robust",
                      [](const Digraph& g) { return CheckRPlusSMinusOneImpliesRS(Profile(g)); });
  };
  t["fig:robustgraph"] = Fig1;
  t["sect: simulations (only 3-robust)"] = OnlyThreeRobust;
  t["Prop: Asynch2frobust (2f-robust)"] = PropositionTwoFRobust;
  t["Prop: Asynch2frobust ((f+1,f+1)-robust)"] = PropositionFPlusOne;
  t["Prop: Asynch2frobust (minimum degree)"] = PropositionMinimumDegree;
  t["remark: added links"] = AddedLinks;
}

}  // namespace dpmsr
