// What the robustness claims (robustness_claims.cc, example_graph_claims.cc,
// proposition_claims.cc) share: the definition read literally, the exact
// profile, and the names of graphs, agent sets and pairs in evidence.
// Agents are 0-based in code and 1-based in every string and file.
#ifndef DPMSR_CLAIMS_ROBUSTNESS_DECISIONS_H_
#define DPMSR_CLAIMS_ROBUSTNESS_DECISIONS_H_

#include <string>
#include <vector>

#include "model/digraph.h"
#include "robustness/robustness.h"

namespace dpmsr {

// Definition `(def:robustgraph)` read literally: over every pair of
// nonempty disjoint S1, S2 (3^n assignments) with X^r_S1 != S1 and
// X^r_S2 != S2, the smallest |X^r_S1| + |X^r_S2|; the graph is
// (r,s)-robust iff s <= that minimum. Returns min(n, minimum): the largest s
// with (r,s)-robustness, or 0 when not r-robust. n <= 8.
int LiteralSMax(const Digraph& g, int r);

// ceil(n/2), the largest r a graph on n agents can have (Lemma (v)).
int CeilHalf(int n);

// s_max per r = 1..ceil(n/2), decided exactly.
std::vector<int> Profile(const Digraph& g);

// The largest r with s_max(r) >= 1 in a profile (0 when not 1-robust).
int MaxR(const std::vector<int>& s_max);

// Agents 0-based in, "{1,2,3}" out.
std::string AgentSet(const std::vector<int>& agents);

// The graph named so that a reader can rebuild it: "K3" for a complete
// graph, else its agents and its edges, 1-based.
std::string Describe(const Digraph& g);

// g without the edge `drop`.
Digraph Without(const Digraph& g, const Edge& drop);

// The pair p that shows a graph not (p.r, s)-robust, as the JSON of an
// evidence file: {"not robust": {"r", "s"}, "S1", "S2", "X1", "X2"}, 1-based.
std::string PairJson(const RobustnessPair& p, int s);

// Whether g is (r,s)-robust, decided by the branch and bound, and what
// shows it: when not, the pair found with the certificate checker's verdict.
struct CertifiedDecision {
  bool robust = false;
  std::string shown;
};

CertifiedDecision DecideAndCertify(const Digraph& g, int r, int s);

}  // namespace dpmsr

#endif  // DPMSR_CLAIMS_ROBUSTNESS_DECISIONS_H_
