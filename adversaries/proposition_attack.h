// The scenario of the proof of Proposition `Prop: Asynch2frobust`, on the
// graph of Fig. `fig: AsyncProp` (robustness/constructions.h, the literal
// wiring): the f agents of G2 are malicious and take a at even and b at odd
// times; tau_ij[2m] = 0, tau_ij[2m+1] = 1 on the edges from G2 to G3 and
// tau_ij[2m] = 1, tau_ij[2m+1] = 0 on those from G2 to G4, no other delay,
// so that G3 always sees them at a and G4 at b. G3 starts at (a, 0), G4 at
// (b, 0), G1 at (c, 0) with a < c < b, for k = 0 and the tau = 1 step
// before it (the malicious agents were at b at k = -1). Every normal agent
// updates at every step.
#ifndef DPMSR_ADVERSARIES_PROPOSITION_ATTACK_H_
#define DPMSR_ADVERSARIES_PROPOSITION_ATTACK_H_

#include <cstdint>

#include "model/scenario.h"

namespace dpmsr {

// Agents 0..4f-1 are G1, then G2, G3 and G4 with f agents each. Gains
// T = 0.3, alpha = 3.67 (those of Section `sect: simulations`); a = 0,
// c = 5, b = 10. Requires f >= 1 (std::invalid_argument otherwise).
Scenario PropositionAttackScenario(int f, int64_t steps);

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_PROPOSITION_ATTACK_H_
