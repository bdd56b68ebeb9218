// The claims of Proposition `Prop: Asynch2frobust` on the graph of Fig.
// `fig: AsyncProp` (G1 complete on 4f agents; G2, G3, G4 on f, fed as the
// text describes): the graph is 2f-robust (with each step of the proof's
// construction), (f+1,f+1)-robust as the proof says, and of minimum degree
// 2f+1 or greater. Each is decided exactly for the literal wiring with
// small f and for every wiring the text allows with f = 1 (and f = 2 with
// the full budget), the pair S1 = G1 u G4, S2 = G2 u G3 certified beyond;
// every check runs a control through the same calls, moved by one towards
// the side the claim did not come out on.
#include <algorithm>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "claims/claim_checks.h"
#include "claims/robustness_decisions.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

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
    const OutNeighbourLists out(g);
    in[f] = total[f] = g.num_agents();
    for (int i = 0; i < g.num_agents(); ++i) {
      in[f] = std::min(in[f], g.in_degree(i));
      total[f] = std::min(total[f], g.in_degree(i) + out.out_degree(i));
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

}  // namespace

void AddPropositionChecks(CheckTable& t) {
  t["Prop: Asynch2frobust (2f-robust)"] = PropositionTwoFRobust;
  t["Prop: Asynch2frobust ((f+1,f+1)-robust)"] = PropositionFPlusOne;
  t["Prop: Asynch2frobust (minimum degree)"] = PropositionMinimumDegree;
}

}  // namespace dpmsr
