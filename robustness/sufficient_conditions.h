// Sufficient conditions for (r,s)-robustness that need no search over pairs
// and take polynomial time. Each is sound and none is complete: a graph they
// do not prove robust may still be robust, and then the exact searches of
// robustness.h decide. docs/robustness.md ("Proofs without search") gives
// the proofs and the literature; the nauty agreement test checks every
// proof against the exhaustive search on every graph of up to 8 agents.
//
//  * Minimum in-degree (LeBlanc, Zhang, Koutsoukos & Sundaram, "Resilient
//    asymptotic consensus in robust networks", IEEE JSAC 31(4), 2013): if
//    every agent has at least floor(n/2) + r - 1 in-neighbours, G is
//    (r,s)-robust for every s <= n.
//  * Percolating seed: a set W of 2r - 1 agents such that the r-threshold
//    closure of every r of them is all of V (the closure of a set A adds to
//    A, while there is one, an agent with at least r in-neighbours in A).
//    Then G is r-robust, and so (r', s')-robust whenever r' + s' - 1 <= r
//    (Lemma `lemma:robust graphs`). It contains LeBlanc et al.'s growth
//    theorem (a graph grown from K_{2r-1} by adding agents with r
//    in-neighbours among the earlier ones is r-robust: W = the K_{2r-1}),
//    and for r = 1 it is exact (W = a root of a spanning tree).
#ifndef DPMSR_ROBUSTNESS_SUFFICIENT_CONDITIONS_H_
#define DPMSR_ROBUSTNESS_SUFFICIENT_CONDITIONS_H_

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/digraph.h"
#include "robustness/deadline.h"

namespace dpmsr {

// A proof of robustness by one of the conditions above.
struct RobustnessProof {
  enum class Kind { kMinInDegree, kPercolatingSeed };
  Kind kind = Kind::kMinInDegree;
  // kMinInDegree: G is (r,s)-robust for every s. kPercolatingSeed: G is
  // r-robust.
  int r = 0;
  std::vector<int> seed;  // kPercolatingSeed: W, 0-based and ascending
};

// "minimum in-degree" / "percolating seed".
std::string ProofKindName(RobustnessProof::Kind kind);

// The largest s with (r, s)-robustness that `proof` shows for this r, for a
// graph of n agents: n or 0 for kMinInDegree, proof.r - r + 1 (or 0) for
// kPercolatingSeed.
int ProvenS(const RobustnessProof& proof, int r, int n);

// The r-threshold closure of `seed` (agents 0-based, any order): a 0/1
// membership vector of g's agents.
std::vector<char> ThresholdClosure(const Digraph& g, const std::vector<int>& seed, int r);

// The independent checker: empty string iff `proof` is valid for g (the
// in-degrees, or the closure of every r-subset of the seed, recomputed from
// scratch), else what is wrong. A seed proof needs r <= kMaxSeedR.
std::string CheckRobustnessProof(const Digraph& g, const RobustnessProof& proof);

// The largest r the minimum in-degree condition proves (at most
// ceil(n/2)), if any.
std::optional<RobustnessProof> MinInDegreeProof(const Digraph& g);

// Seeds are sought for r <= kMaxSeedR: checking one enumerates its
// C(2r-1, r) subsets (92378 at r = 10).
inline constexpr int kMaxSeedR = 10;

// A percolating seed for r among a fixed, deterministic list of candidates
// (for r = 1 the agent a depth-first search finishes last, which makes r = 1
// exact: a seed is found iff G is 1-robust; for r >= 2 the first 2r - 1
// agents, as a grown graph numbers its seed, and greedy dense
// neighbourhoods of the agents of highest degree), or none; at most
// `work` elementary steps (about 1 ns each), and never past `deadline`.
// Requires 1 <= r.
std::optional<RobustnessProof> FindPercolatingSeed(const Digraph& g, int r, int64_t work,
                                                   const Deadline& deadline = {});

// Proofs for a whole profile: the minimum in-degree proof, and then a seed
// for the largest r above it that has one, trying r downward from
// min(ceil(n/2), minimum in-degree, kMaxSeedR) with `work` per r. Those of
// the two that exist, in that order.
std::vector<RobustnessProof> ProveRobustness(const Digraph& g, int64_t work,
                                             const Deadline& deadline = {});

}  // namespace dpmsr

#endif  // DPMSR_ROBUSTNESS_SUFFICIENT_CONDITIONS_H_
