// The claims of Definition `(def:robustgraph)`, Lemma `lemma:robust graphs`
// and Remark `remark: added links`, each checked over one family of small
// graphs (claims/small_graphs.h's: every digraph on 1-4 agents and every
// graph on 5, and 6 with the full budget), every profile decided exactly by
// the robustness library and the decision procedure checked against the
// definition read literally (every pair of nonempty disjoint sets,
// LiteralSMax). Every check runs a control through the same calls, in the
// same pass over the family: a nearby false statement where the claim
// holds, a nearby true one where it fails.
#include <algorithm>
#include <functional>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "claims/claim_checks.h"
#include "claims/robustness_decisions.h"
#include "claims/small_graphs.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"
#include "robustness/profile_lemmas.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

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
  t["remark: added links"] = AddedLinks;
}

}  // namespace dpmsr
