// Graph constructions with known robustness, for tests and users. Agents are
// 0-based; the seeded ones draw from the project's random source
// (model/random.h), so a seed gives the same graph on every platform. The
// k-in digraph is the model's (model/graph_generator.h), the one scenario
// files generate.
#ifndef DPMSR_ROBUSTNESS_CONSTRUCTIONS_H_
#define DPMSR_ROBUSTNESS_CONSTRUCTIONS_H_

#include <cstdint>
#include <vector>

#include "model/digraph.h"
#include "model/graph_generator.h"

namespace dpmsr {

// K_n: every agent receives every other. (r,s)-robust for all
// r <= ceil(n/2), 1 <= s <= n (Lemma `lemma:robust graphs` (v)).
Digraph CompleteGraph(int n);

// The five-agent graph of Fig. 1 (`fig:robustgraph`; the figure is not in
// the LaTeX source, these in-neighbour lists stand for it):
// N1={2,4}, N2={1,4}, N3={2,4,5}, N4={1,2}, N5={1,2,4} (1-based).
Digraph Fig1Graph();

// The graph of Proposition `Prop: Asynch2frobust` (Fig. `fig: AsyncProp`):
// complete blocks G1 (4f agents, 0..4f-1), G2, G3, G4 (f agents each, in
// this order). Each G2 agent receives 2f agents of G1, each G3 agent f
// agents of G1 and all of G2, each G4 agent all of G1 and all of G2. The
// text leaves open which G1 agents feed G2 and G3; the wiring says so:
// g2_from_g1[k] (2f agents of G1 for the k-th G2 agent) and g3_from_g1[k]
// (f agents of G1). Throws std::invalid_argument for f < 1 or a malformed
// wiring.
struct PropositionWiring {
  std::vector<std::vector<int>> g2_from_g1;
  std::vector<std::vector<int>> g3_from_g1;
};
// The literal reading: every G2 agent receives G1 agents 0..2f-1, every G3
// agent G1 agents 0..f-1.
PropositionWiring LiteralPropositionWiring(int f);
Digraph PropositionGraph(int f, const PropositionWiring& wiring);

// Circulant: agent i receives agents i +- 1, ..., i +- k (mod n); requires
// 1 <= k and 2k <= n - 1.
Digraph CirculantGraph(int n, int k);

// LeBlanc's preferential-attachment growth: starts from K_{2r-1} (which is
// r-robust) and adds agents until n, each connected both ways to r distinct
// existing agents drawn with probability proportional to degree; the result
// is r-robust. Requires r >= 1, n >= 2r - 1.
Digraph PreferentialAttachmentGraph(int n, int r, uint64_t seed);

// Every ordered pair (j, i), j != i, is an edge with probability p.
Digraph ErdosRenyiDigraph(int n, double p, uint64_t seed);

}  // namespace dpmsr

#endif  // DPMSR_ROBUSTNESS_CONSTRUCTIONS_H_
