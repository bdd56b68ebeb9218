// Whole families of small graphs, up to isomorphism, enumerated here so that
// the registry's exhaustive checks need no external program (their counts
// are the known ones: 1, 3, 16, 218 digraphs and 1, 2, 4, 11, 34, 156 graphs
// on 1..6 agents, OEIS A000273 and A000088; the claims test checks them).
#ifndef DPMSR_CLAIMS_SMALL_GRAPHS_H_
#define DPMSR_CLAIMS_SMALL_GRAPHS_H_

#include <cstdint>
#include <vector>

#include "model/digraph.h"

namespace dpmsr {

// Agents at most this many: the canonical form tries all n! relabellings.
inline constexpr int kMaxSmallGraphAgents = 6;

// The smallest adjacency bit mask (bit i * n + j for edge (i, j)) over every
// relabelling of g: equal for isomorphic digraphs, and only for them.
// Requires n <= kMaxSmallGraphAgents (std::invalid_argument otherwise).
uint64_t CanonicalForm(const Digraph& g);

// Every digraph on n agents up to isomorphism (n <= 4: 2^12 labelled ones
// are tried), ordered by canonical form.
std::vector<Digraph> AllDigraphs(int n);

// Every undirected graph (each edge both ways) on n <= 6 agents up to
// isomorphism, ordered by canonical form.
std::vector<Digraph> AllGraphs(int n);

}  // namespace dpmsr

#endif  // DPMSR_CLAIMS_SMALL_GRAPHS_H_
