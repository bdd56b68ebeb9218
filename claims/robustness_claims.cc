// The robustness claims: Definition `(def:robustgraph)`, Lemma
// `lemma:robust graphs`, the Fig. 1 statements, the Proposition's graph,
// added links and "the only 3-robust graph with 5 nodes". The families are
// claims/small_graphs.h's; the decision procedure is the robustness
// library's, checked against the definition read literally (every pair of
// nonempty disjoint sets, LiteralSMax below). Every check runs a control
// through the same calls: a nearby false statement where the claim holds, a
// nearby true one where it fails.
#include <algorithm>
#include <functional>
#include <map>
#include <optional>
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

// Agents 0-based in, "{1,2,3}" out.
std::string AgentSet(const std::vector<int>& agents) {
  std::vector<int> one_based;
  for (int a : agents) one_based.push_back(a + 1);
  return fmt::format("{{{}}}", fmt::join(one_based, ","));
}

// The graph named so that a reader can rebuild it: "K3" for a complete
// graph, else its agents and its edges, 1-based.
std::string Describe(const Digraph& g) {
  const int n = g.num_agents();
  if (n > 1 && g.num_edges() == n * (n - 1)) return fmt::format("K{}", n);
  std::vector<std::string> edges;
  for (const Edge& e : g.edges()) edges.push_back(fmt::format("{}->{}", e.from + 1, e.to + 1));
  return fmt::format("the digraph on {} agent{} with {}", n, n == 1 ? "" : "s",
                     edges.empty()       ? "no edge"
                     : edges.size() == 1 ? "edge " + edges[0]
                                         : fmt::format("edges {}", fmt::join(edges, ", ")));
}

// The family of the exhaustive robustness checks: every digraph on 1..4
// agents and every graph on 5 (and 6 with the full budget) agents.
struct Family {
  std::string name;
  std::vector<Digraph> graphs;
};

Family BuildRobustnessFamily(bool full) {
  Family f;
  for (int n = 1; n <= 4; ++n) {
    for (Digraph& g : AllDigraphs(n)) f.graphs.push_back(std::move(g));
  }
  const int undirected = full ? 6 : 5;
  for (int n = 5; n <= undirected; ++n) {
    for (Digraph& g : AllGraphs(n)) f.graphs.push_back(std::move(g));
  }
  f.name = fmt::format("every digraph on 1-4 agents and every graph on 5{} agents ({} graphs)",
                       full ? "-6" : "", f.graphs.size());
  return f;
}

// The family of the context's budget, enumerated once per process (the
// canonical forms of the graphs on 6 agents take most of a check's time).
const Family& RobustnessFamily(const ClaimContext& context) {
  if (context.full()) {
    static const Family* const full = new Family(BuildRobustnessFamily(true));
    return *full;
  }
  static const Family* const quick = new Family(BuildRobustnessFamily(false));
  return *quick;
}

// s_max per r = 1..ceil(n/2), decided exactly.
std::vector<int> Profile(const Digraph& g) {
  RobustnessOptions o;
  o.algorithm = RobustnessAlgorithm::kBranchAndBound;
  return ComputeProfile(g, o).s_upper;
}

// A graph of a family and its profile, decided on first use and then shared
// by the claim's predicate and its control's.
class FamilyGraph {
 public:
  explicit FamilyGraph(const Digraph& g) : g_(g) {}
  const Digraph& graph() const { return g_; }
  const std::vector<int>& profile() const {
    if (!profile_) profile_ = Profile(g_);
    return *profile_;
  }

 private:
  const Digraph& g_;
  mutable std::optional<std::vector<int>> profile_;
};

// A statement over a family: `check` returns the empty string where it
// holds on the graph, else what breaks it there ("(1,3)-robust but
// s_max(2) = 0"). `hypothesis` is the claim's, which a graph breaking it
// meets as `check` says (empty for a control).
struct FamilyStatement {
  std::string statement;
  std::string hypothesis;
  std::function<std::string(const FamilyGraph&)> check;
};

// Runs the claim's predicate on every graph of the family and, in the same
// pass on the same profile, the control's (a nearby false statement) until
// a graph refutes it. The claim is reproduced when it holds on every graph;
// its first failure is written as a counterexample file and refutes it,
// and the control, a false statement, then has nothing to show.
ClaimResult OverFamily(ClaimContext& context, const std::string& label,
                       const FamilyStatement& claim, const FamilyStatement& control) {
  const Family& family = RobustnessFamily(context);
  std::optional<std::string> refuting;  // the control's first failure
  for (const Digraph& g : family.graphs) {
    const FamilyGraph graph(g);
    const std::string problem = claim.check(graph);
    if (!problem.empty()) {
      ClaimResult r = Result(
          ClaimStatus::kRefuted,
          fmt::format("{} fails on a graph of {}: {}.", claim.statement, family.name, problem));
      r.hypotheses.push_back(
          {claim.hypothesis, fmt::format("{}: {}, decided exactly", Describe(g), problem)});
      r.files.push_back(context.Write("evidence/" + Slug(label) + ".edgelist", ToEdgeList(g)));
      r.no_control = fmt::format(
          "The check refuted the claim, so it has decided the other way already; its control, "
          "\"{}\", is a nearby false statement, meaningful where the claim holds.",
          control.statement);
      return r;
    }
    if (!refuting) {
      const std::string broken = control.check(graph);
      if (!broken.empty()) refuting = fmt::format("{}: {}", Describe(g), broken);
    }
  }
  ClaimResult r =
      Result(ClaimStatus::kReproduced,
             fmt::format("{} holds on {}, each decided exactly.", claim.statement, family.name));
  r.values["graphs"] = std::to_string(family.graphs.size());
  r.control =
      Control{control.statement, true, refuting.has_value(),
              refuting ? fmt::format("Refuted on the same family, in the same pass: {}.", *refuting)
                       : fmt::format("Holds on all of {}.", family.name)};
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

// The first set of k agents (in bit mask order) whose removal leaves the
// graph not strongly connected (with `tree`: without a directed spanning
// tree), agents 0-based; nullopt when no such set exists. Requires k < n.
std::optional<std::vector<int>> BreakingRemoval(const Digraph& g, int k, bool tree) {
  const int n = g.num_agents();
  for (uint32_t m = 0; m < (1u << n); ++m) {
    if (__builtin_popcount(m) != k) continue;
    std::vector<bool> removed(n);
    std::vector<int> set;
    for (int i = 0; i < n; ++i) {
      removed[i] = (m >> i) & 1;
      if (removed[i]) set.push_back(i);
    }
    bool survives = true;
    if (tree) {
      survives = HasSpanningTree(g, removed);
    } else {
      for (int root = 0; root < n && survives; ++root) {
        survives = removed[root] || Reached(g, removed, root) == n - k;
      }
    }
    if (!survives) return set;
  }
  return std::nullopt;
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

// Whether g is (r,s)-robust, decided by the branch and bound, and what
// shows it: when not, the pair found with the certificate checker's verdict.
struct CertifiedDecision {
  bool robust = false;
  std::string shown;
};

CertifiedDecision DecideAndCertify(const Digraph& g, int r, int s) {
  RobustnessOptions o;
  o.algorithm = RobustnessAlgorithm::kBranchAndBound;
  const RobustnessDecision d = DecideRobustness(g, r, s, o);
  if (d.verdict == Verdict::kRobust) return {true, fmt::format("({},{})-robust", r, s)};
  const RobustnessPair& p = *d.certificate;
  const std::string problem = CheckCertificate(g, r, s, p);
  return {false, fmt::format(
                     "not ({},{})-robust: S1 = {}, S2 = {}, X1 = {}, X2 = {}, cost {} < {} ({})", r,
                     s, AgentSet(p.s1), AgentSet(p.s2), AgentSet(p.x1), AgentSet(p.x2), p.cost(), s,
                     problem.empty() ? "the certificate checker accepts it" : problem)};
}

ClaimResult Definition(ClaimContext& context) {
  return OverFamily(
      context, "(def:robustgraph)",
      {"The decision procedure's profile equals the definition read literally (every pair of "
       "nonempty disjoint sets) for r = 1..ceil(n/2)",
       "a digraph (the definition covers every one)",
       [](const FamilyGraph& graph) -> std::string {
         const std::vector<int>& p = graph.profile();
         for (int r = 1; r <= static_cast<int>(p.size()); ++r) {
           const int literal = LiteralSMax(graph.graph(), r);
           if (literal != p[r - 1])
             return fmt::format(
                 "r = {}: the definition gives s_max = {}, the decision procedure {}", r, literal,
                 p[r - 1]);
         }
         return "";
       }},
      {"The decision procedure's s_max(r) equals the definition read literally at r + 1 (off by "
       "one in r), for r = 1..ceil(n/2)",
       "", [](const FamilyGraph& graph) -> std::string {
         const std::vector<int>& p = graph.profile();
         for (int r = 1; r <= static_cast<int>(p.size()); ++r) {
           const int literal = LiteralSMax(graph.graph(), r + 1);
           if (literal != p[r - 1])
             return fmt::format(
                 "the procedure gives s_max({}) = {}, the definition at r = {} gives {}", r,
                 p[r - 1], r + 1, literal);
         }
         return "";
       }});
}

// Lemma (iii) "at least r-connected": the paper defines only strong
// connectivity and directed spanning trees, so each reading is checked on
// every r-robust graph of the family (r its largest, n >= 2).
ClaimResult LemmaIII(ClaimContext& context) {
  const Family& family = RobustnessFamily(context);
  std::optional<Digraph> smallest;  // the smallest not strongly r-connected
  int robust = 0, undirected = 0;
  int strong_failures = 0, tree_failures = 0, undirected_failures = 0;
  std::optional<std::string> control_graph;
  for (const Digraph& g : family.graphs) {
    const int r = MaxR(Profile(g));
    if (r == 0 || g.num_agents() == 1) continue;
    ++robust;
    bool symmetric = true;
    for (const Edge& e : g.edges()) symmetric = symmetric && g.HasEdge(e.to, e.from);
    undirected += symmetric;
    // Strongly r-connected: n > r, and removing any r - 1 agents leaves the
    // graph strongly connected.
    const bool strong = g.num_agents() > r && !BreakingRemoval(g, r - 1, false);
    if (!strong) {
      ++strong_failures;
      if (symmetric) ++undirected_failures;
      if (!smallest || g.num_agents() < smallest->num_agents() ||
          (g.num_agents() == smallest->num_agents() && g.num_edges() < smallest->num_edges()))
        smallest = g;
    }
    if (BreakingRemoval(g, r - 1, true)) ++tree_failures;
    if (!control_graph) {
      if (const auto removed = BreakingRemoval(g, r, true))
        control_graph =
            fmt::format("{} is {}-robust, and removing {} leaves no directed spanning tree",
                        Describe(g), r, AgentSet(*removed));
    }
  }
  const auto outcome = [&](int failures, int of) {
    return failures == 0 ? fmt::format("holds on all {} of them", of)
                         : fmt::format("fails on {} of {}", failures, of);
  };
  ClaimResult r;
  r.readings = {
      {"Removing any r - 1 agents leaves a directed spanning tree (the paper's own notions, "
       "Section graphnot; each remaining agent loses at most r - 1 in-neighbours)",
       tree_failures == 0,
       fmt::format("Over the {} r-robust graphs (n >= 2) of {}: {}.", robust, family.name,
                   outcome(tree_failures, robust))},
      {"For undirected graphs (each edge both ways), vertex connectivity >= r",
       undirected_failures == 0,
       fmt::format("Over the {} undirected r-robust graphs of the same family: {}.", undirected,
                   outcome(undirected_failures, undirected))},
      {"Strongly r-connected digraphs: n > r and removing any r - 1 agents leaves the graph "
       "strongly "
       "connected",
       strong_failures == 0,
       fmt::format("Over the {} r-robust graphs: {}{}.", robust, outcome(strong_failures, robust),
                   smallest
                       ? fmt::format("; the smallest counterexample is {}, in the file (a directed "
                                     "path is 1-robust, yet its first agent is reached by nobody)",
                                     Describe(*smallest))
                       : "")}};
  int holding = 0;
  for (const Reading& reading : r.readings) holding += reading.holds;
  r.status = holding == static_cast<int>(r.readings.size()) ? ClaimStatus::kReproduced
             : holding == 0                                 ? ClaimStatus::kRefuted
                                                            : ClaimStatus::kReadingDependent;
  r.evidence = fmt::format(
      "The paper defines \"strongly connected\" and \"directed spanning tree\" for digraphs "
      "but never \"r-connected\"; each reading checked on every r-robust graph of {}: "
      "{} of {} readings hold.",
      family.name, holding, r.readings.size());
  r.control = Control{
      "Removing any r agents (one more than the lemma allows) from an r-robust graph leaves a "
      "directed spanning tree",
      true, control_graph.has_value(),
      control_graph ? fmt::format("Refuted on the same family: {}.", *control_graph)
                    : fmt::format("Holds on every r-robust graph of {}.", family.name)};
  if (smallest) {
    const std::vector<int> p = Profile(*smallest);
    const int max_r = MaxR(p);
    // r <= ceil(n/2) < n on n >= 2 agents (Lemma (v)), so a removal of r - 1
    // agents is what breaks the strong reading.
    const std::vector<int> removed = BreakingRemoval(*smallest, max_r - 1, false).value();
    r.hypotheses = {
        {"G is (r,s)-robust with r >= 1",
         fmt::format("{} is ({},{})-robust, its profile decided exactly", Describe(*smallest),
                     max_r, p[max_r - 1])},
        {"n > 1 (Section graphnot)", fmt::format("{} agents", smallest->num_agents())},
        {"r-connected read as strongly r-connected",
         removed.empty()
             ? fmt::format("not strongly {}-connected: the graph itself is not strongly connected",
                           max_r)
             : fmt::format("not strongly {}-connected: removing {} leaves it not strongly "
                           "connected",
                           max_r, AgentSet(removed))}};
    r.files.push_back(
        context.Write("evidence/" + Slug("lemma:robust graphs (iii) r-connected") + ".edgelist",
                      ToEdgeList(*smallest)));
  }
  r.values["r-robust graphs"] = std::to_string(robust);
  r.values["not strongly r-connected"] = std::to_string(strong_failures);
  r.values["no spanning tree after removing r - 1"] = std::to_string(tree_failures);
  r.values["undirected, vertex connectivity < r"] = std::to_string(undirected_failures);
  return r;
}

ClaimResult LemmaIIIConverse(ClaimContext& context) {
  const Digraph cycle = CirculantGraph(6, 1);
  const auto halves = [&](int r) {
    const std::vector<int> s1 = {0, 1, 2}, s2 = {3, 4, 5};
    return RobustnessPair{r, s1, s2, ReachableSet(cycle, s1, r), ReachableSet(cycle, s2, r)};
  };
  const bool connected = !BreakingRemoval(cycle, 1, false);
  const std::string certificate = CheckCertificate(cycle, 2, 1, halves(2));
  const bool robust = IsRobust(cycle, 2, 1);
  // The control, off by one in r: connected (removing no agent leaves it
  // connected), yet not 1-robust by the same pair.
  const bool connected1 = !BreakingRemoval(cycle, 0, false);
  const std::string certificate1 = CheckCertificate(cycle, 1, 1, halves(1));
  const bool robust1 = IsRobust(cycle, 1, 1);
  ClaimResult r;
  r.control = Control{
      "The undirected 6-cycle is 1-connected but not 1-robust, by the same pair S1 = {1,2,3}, "
      "S2 = {4,5,6}",
      true, !connected1 || !certificate1.empty() || robust1,
      fmt::format("Connected: {}; the certificate checker {} the pair for r = 1; the decision "
                  "procedure finds the 6-cycle {}1-robust.",
                  connected1 ? "yes" : "no",
                  certificate1.empty() ? "accepts" : "rejects (" + certificate1 + ")",
                  robust1 ? "" : "not ")};
  r.files.push_back(context.Write("evidence/6-cycle.edgelist", ToEdgeList(cycle)));
  if (!connected || !certificate.empty() || robust) {
    r.status = ClaimStatus::kNotCheckable;
    r.evidence = fmt::format(
        "The example meant to show it, the 6-cycle, is {}2-connected and {}2-robust (certificate: "
        "{}); no other example is tried.",
        connected ? "" : "not ", robust ? "" : "not ",
        certificate.empty() ? "accepted" : certificate);
    return r;
  }
  r.status = ClaimStatus::kReproduced;
  r.evidence =
      "The undirected 6-cycle is 2-connected (removing any one agent leaves it connected, checked "
      "by enumeration) but not 2-robust: S1 = {1,2,3}, S2 = {4,5,6} give every agent at most one "
      "in-neighbour outside (the certificate checker accepts the pair; the decision procedure "
      "agrees).";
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
  if (holds) {
    // Off by one in s: the same decision on the same graph, certified.
    const CertifiedDecision d = DecideAndCertify(g, 2, 3);
    r.control = Control{"The graph of Fig. 1 is (2,3)-robust", true, !d.robust,
                        fmt::format("Fig. 1: {}.", d.shown)};
  } else {
    r.hypotheses = {{"the graph of Fig. 1", "the in-neighbour lists above"}};
    r.no_control = "The check refuted the claim on the one graph it is about.";
  }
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

// "The complete graph ... is the only 3-robust graph with 5 nodes", under
// both readings of "graph": a digraph (Section graphnot) and an undirected
// graph (each edge both ways).
ClaimResult OnlyThreeRobust(ClaimContext& context) {
  const std::vector<Digraph> all = ThreeRobustDigraphsOnFive();
  std::vector<int> edges;
  std::vector<const Digraph*> robust_3_2;
  for (const Digraph& g : all) {
    edges.push_back(g.num_edges());
    if (IsRobust(g, 3, 2)) robust_3_2.push_back(&g);
  }
  std::sort(edges.begin(), edges.end());
  int undirected = 0;
  const std::vector<Digraph> graphs = AllGraphs(5);
  for (const Digraph& g : graphs) undirected += IsRobust(g, 3, 1);
  ClaimResult r;
  r.values["3-robust digraphs on 5 agents"] = std::to_string(all.size());
  r.values["their edges"] = fmt::format("{}", fmt::join(edges, ", "));
  r.values["(3,2)-robust"] = std::to_string(robust_3_2.size());
  r.values["3-robust undirected graphs on 5 agents"] = std::to_string(undirected);
  r.readings = {
      {"\"graph\" an undirected graph (each edge both ways)", undirected == 1,
       fmt::format("{} of the {} graphs on 5 agents (up to isomorphism) are 3-robust, decided "
                   "exactly.",
                   undirected, graphs.size())},
      {"\"graph\" a digraph, as Section graphnot and Definition (def:robustgraph) have it",
       all.size() == 1,
       fmt::format("{} digraphs on 5 agents (up to isomorphism) are 3-robust, with {} edges: "
                   "every labelled digraph with at most one agent of in-degree < 3 decided "
                   "exactly (two such agents, as singletons, break 3-robustness), then reduced "
                   "by canonical form.",
                   all.size(), r.values["their edges"])}};
  // Nearby and true: by the definition (3,2)-robust implies 3-robust, so the
  // 3-robust digraphs hold every (3,2)-robust one.
  const bool only_k5 = robust_3_2.size() == 1 && robust_3_2[0]->num_edges() == 20;
  r.control = Control{
      "K5 is the only (3,2)-robust digraph on 5 agents", false, !only_k5,
      fmt::format("Among the {} 3-robust digraphs on 5 agents, {} (3,2)-robust{}.", all.size(),
                  robust_3_2.size(),
                  robust_3_2.size() == 1 ? fmt::format(": {}", Describe(*robust_3_2[0])) : "")};
  if (all.size() == 1 || undirected == 1) {
    r.status = all.size() == 1 ? ClaimStatus::kReproduced : ClaimStatus::kReadingDependent;
    r.evidence = fmt::format(
        "K5 is the only 3-robust graph on 5 agents when \"graph\" means {}.",
        all.size() == 1 ? "a digraph (and so an undirected graph)" : "an undirected graph");
    return r;
  }
  const Digraph counterexample = Without(CompleteGraph(5), {4, 3});  // no edge (5,4)
  const Digraph undirected_counterexample = Without(counterexample, {3, 4});
  const bool robust = IsRobust(counterexample, 3, 1);
  const int literal = LiteralSMax(counterexample, 3);
  const bool undirected_robust = IsRobust(undirected_counterexample, 3, 1);
  r.status = ClaimStatus::kRefuted;
  r.evidence = fmt::format(
      "False under both readings of \"graph\": up to isomorphism {} digraphs and {} undirected "
      "graphs on 5 agents are 3-robust. Counterexample: K5 without the edge (5,4); the "
      "undirected K5 minus an edge is 3-robust too. What holds: K5 is the only (3,2)-robust "
      "one (the control).",
      all.size(), undirected);
  r.hypotheses = {
      {"a graph with 5 nodes", "K5 without the edge (5,4): 5 agents, 19 of the 20 edges"},
      {"3-robust, i.e. (3,1)-robust with r, s < n as the definition requires",
       fmt::format("{}3-robust by the branch and bound; the definition read literally gives "
                   "s_max(3) = {}",
                   robust ? "" : "NOT ", literal)},
      {"not the complete graph", "agent 4 does not receive agent 5"},
      {"under the undirected reading, each edge both ways",
       fmt::format("K5 without the edges (5,4) and (4,5): {}3-robust, decided exactly",
                   undirected_robust ? "" : "NOT ")}};
  r.files.push_back(context.Write("evidence/k5-without-5-4.edgelist", ToEdgeList(counterexample)));
  r.files.push_back(context.Write("evidence/k5-without-4-5-undirected.edgelist",
                                  ToEdgeList(undirected_counterexample)));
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

Digraph LiteralProposition(int f) { return PropositionGraph(f, LiteralPropositionWiring(f)); }

// Whether g is the graph the text describes for f, counted agent by agent:
// G1 (4f agents), G2, G3, G4 (f each) complete; each G2 agent receives 2f
// agents of G1, each G3 agent f of G1 and f of G2, each G4 agent every
// agent of G1 and f of G2, and nothing else. Empty when it is, else the
// first agent that is not as described.
std::string DescriptionProblem(const Digraph& g, int f) {
  const auto block = [f](int v) { return v < 4 * f ? 0 : v < 5 * f ? 1 : v < 6 * f ? 2 : 3; };
  const int expected[4][4] = {
      {4 * f - 1, 0, 0, 0}, {2 * f, f - 1, 0, 0}, {f, f, f - 1, 0}, {4 * f, f, 0, f - 1}};
  if (g.num_agents() != 7 * f) return fmt::format("{} agents, not 7f = {}", g.num_agents(), 7 * f);
  for (int i = 0; i < g.num_agents(); ++i) {
    int from[4] = {0, 0, 0, 0};
    for (int j : g.in_neighbours(i)) ++from[block(j)];
    for (int b = 0; b < 4; ++b) {
      if (from[b] != expected[block(i)][b])
        return fmt::format("agent {} (G{}) receives {} agents of G{}, the text {}", i + 1,
                           block(i) + 1, from[b], b + 1, expected[block(i)][b]);
    }
  }
  return "";
}

// The hypothesis every Proposition claim rests on: the graph is the one the
// text describes, checked for the literal wiring with f = 1..`largest_f` and
// for every wiring of f = 1.
HypothesisMet DescribedGraph(int largest_f) {
  std::vector<std::string> problems;
  for (int f = 1; f <= largest_f; ++f) {
    const std::string problem = DescriptionProblem(LiteralProposition(f), f);
    if (!problem.empty()) problems.push_back(fmt::format("f = {}: {}", f, problem));
  }
  for (const Digraph& g : PropositionWirings(1)) {
    const std::string problem = DescriptionProblem(g, 1);
    if (!problem.empty()) problems.push_back("a wiring of f = 1: " + problem);
  }
  return {
      "the graph of Fig. fig: AsyncProp as the text describes it (G1 complete on 4f agents, "
      "G2, G3, G4 complete on f; each G2 agent receives 2f agents of G1, each G3 agent f of "
      "G1 and f of G2, each G4 agent all of G1 and f of G2)",
      problems.empty()
          ? fmt::format("checked agent by agent for the literal wiring with f = 1..{} and the "
                        "24 wirings of f = 1",
                        largest_f)
          : fmt::format("NOT met: {}", fmt::join(problems, "; "))};
}

// The subgraph induced on agents 0..m-1.
Digraph Prefix(const Digraph& g, int m) {
  std::vector<Edge> edges;
  for (const Edge& e : g.edges()) {
    if (e.from < m && e.to < m) edges.push_back(e);
  }
  return Digraph(m, std::move(edges));
}

// The graph is 2f-robust, and so is each graph the proof builds on the way:
// G1, then G1 u G2, then G1 u G2 u G3.
ClaimResult PropositionTwoFRobust(ClaimContext& context) {
  int checked = 0;
  std::optional<Digraph> failing;
  std::string failure;
  for (int f = 1; f <= 3 && !failing; ++f) {
    const Digraph g = LiteralProposition(f);
    if (!IsRobust(g, 2 * f, 1)) {
      failing = g;
      failure = fmt::format("f = {}: the literal wiring is not 2f-robust", f);
    }
    ++checked;
  }
  std::vector<int> wiring_fs = {1};
  if (context.full()) wiring_fs.push_back(2);
  for (int f : wiring_fs) {
    for (const Digraph& g : PropositionWirings(f)) {
      if (failing) break;
      if (!IsRobust(g, 2 * f, 1)) {
        failing = g;
        failure = fmt::format("f = {}: a wiring is not 2f-robust", f);
      }
      ++checked;
    }
  }
  std::vector<std::string> failed_steps;
  for (int f = 1; f <= 3; ++f) {
    const Digraph g = LiteralProposition(f);
    for (int blocks = 1; blocks <= 3; ++blocks) {
      if (!IsRobust(Prefix(g, (3 + blocks) * f), 2 * f, 1))
        failed_steps.push_back(fmt::format("f = {}: G1..G{} not 2f-robust", f, blocks));
    }
  }
  // The control moves r by one, towards the side the claim did not come
  // out on: (2f+1)-robust where it holds, (2f-1)-robust where it fails.
  const int control_r = failing ? -1 : 1;
  std::vector<std::string> shown;
  bool control_refuted = false;
  for (int f = 1; f <= 3; ++f) {
    const CertifiedDecision d = DecideAndCertify(LiteralProposition(f), 2 * f + control_r, 1);
    control_refuted = control_refuted || !d.robust;
    shown.push_back(fmt::format("f = {}: {}", f, d.shown));
  }
  ClaimResult r;
  r.control = Control{fmt::format("The graph of Fig. fig: AsyncProp (literal wiring, f = 1, 2, "
                                  "3) is (2f{})-robust",
                                  failing ? "-1" : "+1"),
                      !failing, control_refuted,
                      fmt::format("Decided exactly: {}.", fmt::join(shown, "; "))};
  if (failing) {
    r.status = ClaimStatus::kRefuted;
    r.evidence = failure;
    r.hypotheses = {DescribedGraph(3)};
    r.files.push_back(
        context.Write("evidence/proposition-not-2f-robust.edgelist", ToEdgeList(*failing)));
    return r;
  }
  const std::string citation =
      "The proof cites Lemma (iv), a directed spanning tree, for \"the graph obtained by adding "
      "G2 is still 2f-robust, since there are 2f edges from G1\"; what it uses is that an agent "
      "added with 2f in-neighbours keeps a graph 2f-robust, which is none of the Lemma's items.";
  r.evidence = fmt::format(
      "2f-robust, decided exactly, for the literal wiring with f = 1, 2, 3 and for every wiring "
      "the text allows with f = 1 (24){} ({} graphs). {} {}",
      context.full() ? " and f = 2 (3920, up to the symmetry of G1)" : "", checked,
      failed_steps.empty()
          ? "The proof's steps hold as well: G1, G1 u G2 and G1 u G2 u G3 are 2f-robust for "
            "f = 1, 2, 3 (decided exactly)."
          : fmt::format("A step of the proof fails: {}.", fmt::join(failed_steps, "; ")),
      citation);
  if (failed_steps.empty()) {
    r.status = ClaimStatus::kReproduced;
  } else {
    r.status = ClaimStatus::kProofStepFails;
    r.hypotheses = {DescribedGraph(3)};
    r.failed_step = fmt::format(
        "The construction G1, G1 u G2, G1 u G2 u G3, each claimed 2f-robust (\"the graph "
        "obtained by adding G2 is still 2f-robust\", \"similarly, adding G3 and G4\"): {}",
        fmt::join(failed_steps, "; "));
  }
  r.files.push_back(
      context.Write("evidence/proposition-graph-f1.edgelist", ToEdgeList(LiteralProposition(1))));
  return r;
}

// The proof's "(f+1,f+1)-robust at the same time": decided for f = 1, 2, 3,
// and the certificate S1 = G1 u G4, S2 = G2 u G3 checked beyond.
ClaimResult PropositionFPlusOne(ClaimContext& context) {
  std::vector<int> fails, symmetrized_fails;
  for (int f = 1; f <= 3; ++f) {
    const Digraph g = LiteralProposition(f);
    if (!IsRobust(g, f + 1, f + 1)) fails.push_back(f);
    if (!IsRobust(g.Symmetrized(), f + 1, f + 1)) symmetrized_fails.push_back(f);
  }
  int wirings = 0, robust_wirings = 0;
  for (const Digraph& g : PropositionWirings(1)) {
    ++wirings;
    robust_wirings += IsRobust(g, 2, 2);
  }
  std::vector<std::string> problems;
  for (int f = 1; f <= 6; ++f) {
    const std::string problem =
        CheckCertificate(LiteralProposition(f), f + 1, f + 1, PropositionCertificate(f));
    if (!problem.empty()) problems.push_back(fmt::format("f = {}: {}", f, problem));
  }
  for (const Digraph& g : PropositionWirings(1)) {
    const std::string problem = CheckCertificate(g, 2, 2, PropositionCertificate(1));
    if (!problem.empty()) problems.push_back("a wiring of f = 1: " + problem);
  }
  // The control moves s by one, towards the side the claim did not come
  // out on: (f+1,f) where it fails, (f+1,f+2) where it holds.
  const int control_s = fails.empty() ? 2 : 0;
  std::vector<int> control_fails;
  for (int f = 1; f <= 3; ++f) {
    if (!IsRobust(LiteralProposition(f), f + 1, f + control_s)) control_fails.push_back(f);
  }
  ClaimResult r;
  r.control = Control{
      fmt::format("The graph of Fig. fig: AsyncProp (literal wiring, f = 1, 2, 3) is "
                  "(f+1,f{})-robust",
                  control_s == 0 ? "" : "+2"),
      fails.empty(), !control_fails.empty(),
      control_fails.empty()
          ? "Robust for f = 1, 2, 3, decided exactly."
          : fmt::format("Not robust for f = {}, decided exactly.", fmt::join(control_fails, ", "))};
  const auto outcome = [](const std::vector<int>& failing) {
    return failing.empty() ? std::string("(f+1,f+1)-robust for f = 1, 2, 3, decided exactly")
                           : fmt::format("not (f+1,f+1)-robust for f = {}, decided exactly",
                                         fmt::join(failing, ", "));
  };
  const std::string certificate =
      problems.empty()
          ? "the certificate S1 = G1 u G4, S2 = G2 u G3 is accepted for f = 1..6 "
            "(literal wiring) and for all 24 wirings of f = 1"
          : fmt::format("the certificate S1 = G1 u G4, S2 = G2 u G3 does not apply: {}",
                        fmt::join(problems, "; "));
  r.readings = {
      {"The digraph the text describes (\"incoming links\"), with the wiring the text leaves "
       "open (which G1 agents feed G2 and G3) taken literally: G1 agents 1..2f and 1..f",
       fails.empty(), fmt::format("{}; {}.", outcome(fails), certificate)},
      {"The same digraph with any wiring the text allows", robust_wirings == wirings,
       fmt::format("f = 1: {} of the {} wirings are (2,2)-robust, decided exactly; {}.",
                   robust_wirings, wirings, certificate)}};
  r.values["(f+1,f+1)-robust wirings of f = 1"] = fmt::format("{} of {}", robust_wirings, wirings);
  r.values["every link both ways"] = outcome(symmetrized_fails);
  if (fails.empty()) {
    r.status = ClaimStatus::kReproduced;
    r.evidence = outcome(fails) + ".";
    return r;
  }
  r.status = ClaimStatus::kRefuted;
  r.evidence = fmt::format(
      "Literal wiring: {}. S1 = G1 u G4, S2 = G2 u G3: agents of G1 have no in-neighbour outside "
      "S1, of G4 f < f+1 from G2, of G3 f < f+1 from G1; only the f agents of G2 are in X, cost "
      "f < f+1, for any f and any wiring. The Proposition needs only 2f-robustness, which holds. "
      "The directions matter: with the reverse of every link added (a graph the text does not "
      "describe), the literal wiring is {}.",
      outcome(fails), outcome(symmetrized_fails));
  r.hypotheses = {DescribedGraph(6),
                  {"(f+1,f+1)-robust read by Definition (def:robustgraph), r, s < n = 7f",
                   "S1, S2 nonempty and disjoint, X^{f+1}_S1 = {} != S1, X^{f+1}_S2 = G2 != S2, "
                   "|X1| + |X2| = f < f+1 (the pair for f = 1 in the file)"}};
  r.files.push_back(
      context.Write("evidence/proposition-graph-f1.edgelist", ToEdgeList(LiteralProposition(1))));
  r.files.push_back(context.Write("evidence/proposition-not-22-robust.json",
                                  PairJson(PropositionCertificate(1), 2)));
  return r;
}

// "The minimum degree of the agents is 2f+1 or greater", with degree read
// as the paper defines it (d_i = |N_i|, the in-degree) and otherwise.
ClaimResult PropositionMinimumDegree(ClaimContext& context) {
  constexpr int kLargestF = 4;
  std::vector<int> in(kLargestF + 1), total(kLargestF + 1);  // minima, by f
  for (int f = 1; f <= kLargestF; ++f) {
    const Digraph g = LiteralProposition(f);
    std::vector<int> out(g.num_agents(), 0);
    for (const Edge& e : g.edges()) ++out[e.from];
    in[f] = total[f] = g.num_agents();
    for (int i = 0; i < g.num_agents(); ++i) {
      in[f] = std::min(in[f], g.in_degree(i));
      total[f] = std::min(total[f], g.in_degree(i) + out[i]);
    }
  }
  int wiring_in = 7;  // f = 1: the in-degrees do not depend on the wiring
  for (const Digraph& g : PropositionWirings(1)) {
    for (int i = 0; i < g.num_agents(); ++i) wiring_in = std::min(wiring_in, g.in_degree(i));
  }
  // Whether degree(f) + offset >= bound(f) for f = first..kLargestF, and the
  // values checked.
  const auto meets = [](const std::vector<int>& degree, int first, int offset,
                        const std::function<int(int)>& bound, std::string* shown) {
    bool all = true;
    std::vector<std::string> items;
    for (int f = first; f <= kLargestF; ++f) {
      all = all && degree[f] + offset >= bound(f);
      items.push_back(fmt::format("f = {}: {} vs {}", f, degree[f] + offset, bound(f)));
    }
    *shown = fmt::format("{}", fmt::join(items, ", "));
    return all;
  };
  const auto two_f_plus_one = [](int f) { return 2 * f + 1; };
  std::string shown[4];
  const bool holds[4] = {
      meets(in, 1, 0, two_f_plus_one, &shown[0]), meets(in, 2, 0, two_f_plus_one, &shown[1]),
      meets(total, 1, 0, two_f_plus_one, &shown[2]), meets(in, 1, 1, two_f_plus_one, &shown[3])};
  ClaimResult r;
  r.readings = {
      {"Degree d_i = |N_i|, the in-degree (Section graphnot), for every f >= 1", holds[0],
       "Minimum in-degree against 2f+1: " + shown[0] + "."},
      {"The same for f >= 2 only (the Proposition does not restrict f, and f = 1 is the paper's "
       "example)",
       holds[1], "Minimum in-degree against 2f+1: " + shown[1] + "."},
      {"Degree as in- plus out-links (against d_i = |N_i|)", holds[2],
       "Minimum total degree against 2f+1: " + shown[2] + "."},
      {"|N_i| + 1, the agent's own value counted (against d_i = |N_i|)", holds[3],
       "Minimum in-degree + 1 against 2f+1: " + shown[3] + "."}};
  for (int f = 1; f <= kLargestF; ++f)
    r.values[fmt::format("minimum in-degree, f = {}", f)] = std::to_string(in[f]);
  r.values["minimum in-degree, every wiring of f = 1"] = std::to_string(wiring_in);
  bool three_f_minus_one = wiring_in == 2;
  for (int f = 1; f <= kLargestF; ++f) three_f_minus_one = three_f_minus_one && in[f] == 3 * f - 1;
  r.values["printed"] = "2f+1 or greater";
  r.values["computed"] = three_f_minus_one ? "3f - 1" : "see the readings";
  r.evidence = fmt::format(
      "Minimum in-degree of the graph as described, against 2f+1: {} ({} over every wiring of "
      "f = 1){}. The Proposition prints \"minimum degree 2f+1\", the text \"2f+1 or greater\"; "
      "with the paper's d_i = |N_i| that fails for f = 1, where G2 and G3 agents have exactly 2f "
      "neighbours, the case the text says the construction avoids.",
      shown[0], wiring_in,
      three_f_minus_one ? ": 3f - 1, agents of G2 receiving 2f (G1) + f - 1 (G2), those of G3 "
                          "f + f + f - 1"
                        : "");
  // The control moves the bound by one, towards the side the claim did not
  // come out on: 2f where it fails, 2f + 2 where it holds.
  const int control_bound = holds[0] ? 2 : 0;
  std::string control_shown;
  const bool control_holds = meets(
      in, 1, 0, [&](int f) { return 2 * f + control_bound; }, &control_shown);
  r.control = Control{fmt::format("The minimum in-degree of the graph is 2f{} or greater, "
                                  "f = 1..{}",
                                  control_bound == 0 ? "" : "+2", kLargestF),
                      holds[0], !control_holds,
                      "Minimum in-degree against the bound: " + control_shown + "."};
  r.margins.push_back({"the minimum in-degree of the graph as described", "2f+1 or greater",
                       shown[0], false,
                       three_f_minus_one ? "minimum in-degree 3f - 1, exactly" : ""});
  r.files.push_back(
      context.Write("evidence/proposition-graph-f1.edgelist", ToEdgeList(LiteralProposition(1))));
  if (holds[0]) {
    r.status = ClaimStatus::kReproduced;
    return r;
  }
  // A printed formula for a quantity the paper's own definitions compute.
  r.status = ClaimStatus::kDiffers;
  r.hypotheses = {DescribedGraph(kLargestF),
                  {"degree d_i = |N_i|, the number of in-neighbours (Section graphnot)",
                   fmt::format("the minimum is {} for f = 1 (agents of G2 and G3), {} for f = 2",
                               in[1], in[2])}};
  return r;
}

ClaimResult AddedLinks(ClaimContext& context) {
  // Where one edge changes the profile: the entries it lowers, empty if none.
  const auto lowered = [](const std::vector<int>& before, const Digraph& after) -> std::string {
    const std::vector<int> q = Profile(after);
    for (size_t r = 0; r < before.size(); ++r) {
      if (q[r] < before[r])
        return fmt::format("s_max({}) falls from {} to {}", r + 1, before[r], q[r]);
    }
    return "";
  };
  return OverFamily(
      context, "remark: added links",
      {"Adding any one edge never lowers an entry of the robustness profile",
       "a graph and an edge it lacks",
       [&](const FamilyGraph& graph) -> std::string {
         const Digraph& g = graph.graph();
         for (int i = 0; i < g.num_agents(); ++i) {
           for (int j = 0; j < g.num_agents(); ++j) {
             if (i == j || g.HasEdge(i, j)) continue;
             std::vector<Edge> edges = g.edges();
             edges.push_back({i, j});
             const std::string problem = lowered(graph.profile(), Digraph(g.num_agents(), edges));
             if (!problem.empty()) return fmt::format("adding ({},{}): {}", i + 1, j + 1, problem);
           }
         }
         return "";
       }},
      {"Removing any one edge never lowers an entry of the robustness profile", "",
       [&](const FamilyGraph& graph) -> std::string {
         for (const Edge& e : graph.graph().edges()) {
           const std::string problem = lowered(graph.profile(), Without(graph.graph(), e));
           if (!problem.empty())
             return fmt::format("removing ({},{}): {}", e.from + 1, e.to + 1, problem);
         }
         return "";
       }});
}

}  // namespace

void AddRobustnessChecks(CheckTable& t) {
  t["(def:robustgraph)"] = Definition;
  t["lemma:robust graphs (i)"] = [](ClaimContext& c) {
    return OverFamily(c, "lemma:robust graphs (i)",
                      {"s_max non-increasing in r (Lemma (i))", "G is (r,s)-robust",
                       [](const FamilyGraph& g) { return CheckLemmaIMonotone(g.profile()); }},
                      {"(r,s)-robust implies (r+1,s)-robust, for r + 1 <= ceil(n/2)", "",
                       [](const FamilyGraph& g) -> std::string {
                         const std::vector<int>& p = g.profile();
                         for (size_t r = 1; r < p.size(); ++r) {
                           if (p[r - 1] >= 1 && p[r] < p[r - 1])
                             return fmt::format("({},{})-robust but s_max({}) = {}", r, p[r - 1],
                                                r + 1, p[r]);
                         }
                         return "";
                       }});
  };
  t["lemma:robust graphs (ii)"] = [](ClaimContext& c) {
    return OverFamily(c, "lemma:robust graphs (ii)",
                      {"(r,s)-robust implies (r-1,s+1)-robust", "G is (r,s)-robust",
                       [](const FamilyGraph& g) {
                         return CheckLemmaIITradeRForS(g.profile(), g.graph().num_agents());
                       }},
                      {"(r,s)-robust implies (r+1,s-1)-robust, s >= 2 (the trade run backwards)",
                       "", [](const FamilyGraph& g) -> std::string {
                         const std::vector<int>& p = g.profile();
                         for (size_t r = 1; r < p.size(); ++r) {
                           if (p[r - 1] >= 2 && p[r] < p[r - 1] - 1)
                             return fmt::format("({},{})-robust but s_max({}) = {}", r, p[r - 1],
                                                r + 1, p[r]);
                         }
                         return "";
                       }});
  };
  t["lemma:robust graphs (iii) r-connected"] = LemmaIII;
  t["lemma:robust graphs (iii) not conversely"] = LemmaIIIConverse;
  t["lemma:robust graphs (iv)"] = [](ClaimContext& c) {
    // Whether 1-robustness matches the connectivity `connected` says.
    const auto matches = [](const FamilyGraph& g, bool connected, const char* what) -> std::string {
      const bool robust = g.profile()[0] >= 1;
      if (robust && !connected) return fmt::format("1-robust, yet not {}", what);
      if (!robust && connected) return fmt::format("{}, yet not 1-robust", what);
      return "";
    };
    return OverFamily(
        c, "lemma:robust graphs (iv)",
        {"1-robust iff a directed spanning tree (so every r-robust graph, r >= 1, has one)",
         "G is (r,s)-robust with r >= 1",
         [&](const FamilyGraph& g) {
           const int n = g.graph().num_agents();
           return matches(g, HasSpanningTree(g.graph(), std::vector<bool>(n, false)),
                          "a directed spanning tree");
         }},
        {"1-robust iff strongly connected", "", [&](const FamilyGraph& g) {
           return matches(g, !BreakingRemoval(g.graph(), 0, false), "strongly connected");
         }});
  };
  t["lemma:robust graphs (v) bound"] = [](ClaimContext& c) {
    ClaimResult r = OverFamily(
        c, "lemma:robust graphs (v) bound",
        {"The definition read literally gives no r-robust graph with r > ceil(n/2)",
         "G is r-robust",
         [](const FamilyGraph& g) -> std::string {
           const int n = g.graph().num_agents();
           for (int r = CeilHalf(n) + 1; r <= n; ++r) {
             if (LiteralSMax(g.graph(), r) >= 1) return fmt::format("{}-robust", r);
           }
           return "";
         }},
        {"The definition read literally gives no r-robust graph with r > ceil(n/2) - 1 (n > 1, "
         "as Section graphnot has it)",
         "", [](const FamilyGraph& g) -> std::string {
           const int n = g.graph().num_agents();
           if (n > 1 && LiteralSMax(g.graph(), CeilHalf(n)) >= 1)
             return fmt::format("{}-robust, and {} > ceil({}/2) - 1", CeilHalf(n), CeilHalf(n), n);
           return "";
         }});
    // The margin: the largest r of any graph of the family, per n, against
    // ceil(n/2); K_n attains it (Lemma (v), second part).
    std::map<int, int> largest;
    for (const Digraph& g : RobustnessFamily(c).graphs)
      largest[g.num_agents()] = std::max(largest[g.num_agents()], MaxR(Profile(g)));
    std::vector<std::string> seen;
    bool attained = true;
    for (const auto& [n, top] : largest) {
      seen.push_back(fmt::format("n = {}: {} (ceil(n/2) = {})", n, top, CeilHalf(n)));
      attained = attained && top == CeilHalf(n);
    }
    r.margins.push_back({"the largest r of a graph of the family, per n", "r <= ceil(n/2)",
                         fmt::format("{}", fmt::join(seen, ", ")), false,
                         attained ? "the bound, attained for every n" : ""});
    return r;
  };
  t["lemma:robust graphs (v) complete"] = [](ClaimContext& c) {
    const int largest = c.full() ? 12 : 9;
    std::vector<int> control_refuting;  // n with K_n not (ceil(n/2)+1)-robust
    for (int n = 2; n <= largest; ++n) {
      if (!IsRobust(CompleteGraph(n), CeilHalf(n) + 1, 1)) control_refuting.push_back(n);
    }
    for (int n = 1; n <= largest; ++n) {
      const std::vector<int> p = Profile(CompleteGraph(n));
      for (int r = 1; r <= CeilHalf(n); ++r) {
        if (p[r - 1] != n) {
          ClaimResult result =
              Result(ClaimStatus::kRefuted, fmt::format("K{}: s_max({}) = {} < n", n, r, p[r - 1]));
          result.hypotheses = {{"the complete graph on n agents", fmt::format("K{}", n)},
                               {"0 < r' <= ceil(n/2) and 1 <= s <= n",
                                fmt::format("r' = {}, s = {}", r, p[r - 1] + 1)}};
          result.no_control =
              "The check refuted the claim on a complete graph; no nearby true statement "
              "about K_n is left to run.";
          return result;
        }
      }
    }
    ClaimResult r =
        Result(ClaimStatus::kReproduced,
               fmt::format("K_n is (r,n)-robust for every r <= ceil(n/2), n = 1..{} (profiles "
                           "decided exactly).",
                           largest));
    r.control = Control{fmt::format("K_n is (ceil(n/2)+1)-robust, n = 2..{}", largest), true,
                        !control_refuting.empty(),
                        control_refuting.empty()
                            ? "Every K_n is, decided exactly."
                            : fmt::format("Not for n = {} (K{} first), decided exactly.",
                                          fmt::join(control_refuting, ", "), control_refuting[0])};
    return r;
  };
  t["lemma:robust graphs (moreover)"] = [](ClaimContext& c) {
    return OverFamily(
        c, "lemma:robust graphs (moreover)",
        {"(r+s-1)-robust implies (r,s)-robust", "G is (r+s-1)-robust",
         [](const FamilyGraph& g) { return CheckRPlusSMinusOneImpliesRS(g.profile()); }},
        {"(r+s-2)-robust implies (r,s)-robust, s >= 2", "",
         [](const FamilyGraph& g) -> std::string {
           const std::vector<int>& p = g.profile();
           const int n = g.graph().num_agents(), rmax = static_cast<int>(p.size());
           for (int r = 1; r <= rmax; ++r) {
             for (int s = 2; r + s - 2 <= rmax; ++s) {
               // s_max = n: (r,s)-robust for every s.
               if (p[r + s - 3] >= 1 && p[r - 1] < std::min(s, n))
                 return fmt::format("{}-robust but not ({},{})-robust", r + s - 2, r, s);
             }
           }
           return "";
         }});
  };
  t["fig:robustgraph"] = Fig1;
  t["sect: simulations (only 3-robust)"] = OnlyThreeRobust;
  t["Prop: Asynch2frobust (2f-robust)"] = PropositionTwoFRobust;
  t["Prop: Asynch2frobust ((f+1,f+1)-robust)"] = PropositionFPlusOne;
  t["Prop: Asynch2frobust (minimum degree)"] = PropositionMinimumDegree;
  t["remark: added links"] = AddedLinks;
}

}  // namespace dpmsr
