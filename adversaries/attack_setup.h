// Setting up an attack from a bare graph: the scenario around it, the check
// of a malicious set against the f-total or f-local model, and the choice of
// the set an adversary rates worst.
#ifndef DPMSR_ADVERSARIES_ATTACK_SETUP_H_
#define DPMSR_ADVERSARIES_ATTACK_SETUP_H_

#include <cstdint>
#include <string>
#include <vector>

#include "model/digraph.h"
#include "model/scenario.h"

namespace dpmsr {

// The scenario of an attack on g: the paper's gains T = 0.3, alpha = 3.67
// (Section `sect: simulations`), x0 uniform on the dyadic grid of [0, 10]
// seeded by `seed` (the "uniform" value generator of the scenario format),
// v0 = 0, every agent updating at every step, no malicious agent yet.
Scenario AttackScenario(const Digraph& g, int f, MaliciousModel model, int64_t steps,
                        uint64_t seed);

// The staggered schedule of an asynchronous attack: tau, and every normal
// agent i updating every tau + 1 steps at offset i mod (tau + 1) (so
// neighbours sample at different times), holding its samples in between,
// with no transmission delay. Requires tau >= 1.
void StaggerUpdates(Scenario& scenario, int64_t tau);

// Makes exactly `agents` (0-based) malicious, each a copy of `strategy`
// with its agent number set.
void SetMalicious(Scenario& scenario, const std::vector<int>& agents,
                  const MaliciousAgent& strategy);

// Throws InputError(field) when the malicious agents exceed the scenario's
// model: more than f in all (f-total), or more than f among some normal
// agent's in-neighbours (f-local).
void CheckMaliciousModel(const Scenario& scenario, const std::string& field);

// At most this many candidate sets are rated (C(n, f) of them).
inline constexpr long kMaxRatedSets = 2000;

struct RatedSet {
  std::vector<int> agents;  // 0-based, ascending
  Rational rating;          // V at the end of the rating run
  long sets_rated = 0;
};

// Among every set of f agents (which satisfies both models), the one whose
// attack with `strategy` leaves the largest V = x-bar - x-under
// (`eqn: SecondOrderVariables`) after min(steps, rating_steps) steps; ties
// go to the first set in lexicographic order. Throws InputError(field) when
// there are more than kMaxRatedSets sets, and Interrupted (model/interrupt.h)
// between two sets once SIGINT or SIGTERM has been received.
RatedSet WorstMaliciousSet(const Scenario& scenario, const MaliciousAgent& strategy,
                           int64_t rating_steps, const std::string& field);

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_ATTACK_SETUP_H_
