// The claims about the paper's example graphs: Fig. 1 `fig:robustgraph`
// ((2,2)-robust, not 3-robust, every edge needed) and Section
// `sect: simulations`' "the complete graph is the only 3-robust graph with 5
// nodes", read for digraphs and for undirected graphs. Every decision is
// exact (robustness_decisions.h); every check runs a control through the
// same calls: a nearby false statement where the claim holds, a nearby true
// one where it fails.
#include <algorithm>
#include <functional>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "claims/claim_checks.h"
#include "claims/robustness_decisions.h"
#include "claims/small_graphs.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

// Fig. 1 is (2,2)-robust, not 3-robust, and every one of its edges is needed
// for (2,2)-robustness, each decided exactly; the control, off by one in s:
// (2,3)-robust.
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

}  // namespace

void AddExampleGraphChecks(CheckTable& t) {
  t["fig:robustgraph"] = Fig1;
  t["sect: simulations (only 3-robust)"] = OnlyThreeRobust;
}

}  // namespace dpmsr
