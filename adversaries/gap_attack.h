// An attack on the gap between the two conditions of Theorem
// `Theorem: DelaySuf`: a graph that is (f+1,f+1)-robust (so synchronous
// DP-MSR reaches resilient consensus on it) where partial asynchrony with
// delays up to tau = 1 splits the normal agents for ever. It generalises the
// proof of Proposition `Prop: Asynch2frobust` to any graph with a set F of
// at most f agents whose removal leaves a graph that is not (f+1)-robust:
// the certificate of G - F gives disjoint nonempty S1, S2 in V \ F each of
// whose agents has at most f in-neighbours outside its set and outside F.
//
// The agents of F are malicious and two-faced through the delays: at a at
// even and b at odd times (at b at k = -1); the edges from F to S1 carry
// delays 0, 1, 0, 1, ... and those to S2 carry 1, 0, 1, 0, ..., so S1
// always sees them at a and S2 at b; no other edge is delayed and every
// normal agent updates at every step. S1 starts at (a, 0), S2 at (b, 0),
// the other normal agents evenly inside (a, b). By safety every normal
// agent stays in [a, b]; an agent of S1 then sees its own set and F at a
// and at most f others at or above a, trims those, and stays exactly at a
// (S2 at b likewise): no consensus, by induction over the steps, for every
// step count. The construction needs no more than tau = 1, and a schedule
// valid for tau = 1 is valid for every larger bound.
#ifndef DPMSR_ADVERSARIES_GAP_ATTACK_H_
#define DPMSR_ADVERSARIES_GAP_ATTACK_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "model/digraph.h"
#include "model/scenario.h"
#include "robustness/robustness.h"

namespace dpmsr {

struct GapAttack {
  Scenario scenario;
  std::vector<int> malicious;  // F, ascending, 0-based
  RobustnessPair certificate;  // of G - F (r = f + 1), in the agents of G
  Rational a, b;
};

// The attack above for the first F (by size 0..f, then lexicographically)
// for which G - F is not (f+1)-robust, with gains T, alpha, the given steps,
// a = 0 and b = 10; empty when G - F is (f+1)-robust for every such F (which
// holds for every (2f+1)-robust graph). Throws InputError("f") when f < 0
// or f + 1 exceeds the number of agents.
std::optional<GapAttack> BuildGapAttack(const Digraph& g, int f, const Rational& T,
                                        const Rational& alpha, int64_t steps);

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_GAP_ATTACK_H_
