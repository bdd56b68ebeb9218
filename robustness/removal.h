// Robustness after removing agents: whether G - F, the subgraph of G induced
// on V \ F, stays r-robust for every set F of at most f agents. With
// r = f + 1 this is the condition that separates the graphs of the gap of
// Theorem `Theorem: DelaySuf` (docs/verification.md, "The gap's
// characterisation"): it follows from (2f+1)-robustness (an agent with
// 2f + 1 in-neighbours outside its set keeps f + 1 of them after F is
// removed) and implies (f+1,f+1)-robustness (the agents X1 u X2 of a
// refutation of (f+1,f+1)-robustness, at most f of them, form such an F).
#ifndef DPMSR_ROBUSTNESS_REMOVAL_H_
#define DPMSR_ROBUSTNESS_REMOVAL_H_

#include <optional>
#include <vector>

#include "model/digraph.h"
#include "robustness/robustness.h"

namespace dpmsr {

// A set F whose removal leaves a graph that is not r-robust, with the
// certificate of G - F (s1, s2, x1, x2 in the agents of G, ascending).
struct RemovalRefutation {
  std::vector<int> removed;  // F, ascending, 0-based
  RobustnessPair certificate;
};

// G - F on the agents of V \ F in ascending order; kept[i] is the agent of
// G that is agent i of G - F.
Digraph WithoutAgents(const Digraph& g, const std::vector<int>& removed, std::vector<int>& kept);

// The first F (by size 0..f, then lexicographically) with |V \ F| >= 2 for
// which G - F is not r-robust, decided exactly (branch and bound); empty
// when G - F is r-robust for every F of at most f agents. Throws
// InputError("f") unless 0 <= f < n and InputError("r") unless r >= 1.
std::optional<RemovalRefutation> FindNonRobustRemoval(const Digraph& g, int f, int r);

}  // namespace dpmsr

#endif  // DPMSR_ROBUSTNESS_REMOVAL_H_
