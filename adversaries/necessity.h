// The scenario of the proof of Theorem `NecSufSynch`, necessity, built from
// a certificate that the graph is not (f+1,f+1)-robust: disjoint nonempty
// S1, S2 with X^{f+1}_S1 != S1, X^{f+1}_S2 != S2 and
// |X^{f+1}_S1| + |X^{f+1}_S2| <= f. S1 starts at a, S2 at b > a, every other
// agent strictly between; every velocity is 0; the agents of X_S1 and X_S2
// are malicious (at most f, as the f-total model allows, so also f-local)
// and hold their positions. Each normal agent of S1 or S2 then has at most
// f neighbours outside its set, all on one side, trims them all, and stays
// exactly at a or b: no agreement.
//
// The proof of Theorem `Theorem: DelaySuf` gives the same condition as
// necessary under asynchrony (the synchronous network is the case tau = 0),
// so the same scenario serves it; asynchronous update times and delays can
// be added to it and the groups still never move (every sample of the
// frozen groups is a or b).
#ifndef DPMSR_ADVERSARIES_NECESSITY_H_
#define DPMSR_ADVERSARIES_NECESSITY_H_

#include <cstdint>

#include "model/digraph.h"
#include "model/scenario.h"
#include "robustness/robustness.h"

namespace dpmsr {

struct NecessityAttack {
  Scenario scenario;
  RobustnessPair certificate;  // r = f + 1, 0-based agents
  Rational a, b;
};

// Builds the scenario above on g with the given gains and steps; a = 0,
// b = 10, the other agents evenly inside (a, b) in agent order. Throws
// InputError("graph") when g is (f+1,f+1)-robust (no certificate exists)
// and InputError("f") when f < 0 or f + 1 exceeds the number of agents.
NecessityAttack BuildNecessityAttack(const Digraph& g, int f, const Rational& T,
                                     const Rational& alpha, int64_t steps,
                                     const RobustnessOptions& options = {});

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_NECESSITY_H_
