// The safety intervals of Theorems `NecSufSynch` and `Theorem: DelaySuf`,
// exact, from the normal agents' initial states.
#ifndef DPMSR_REFERENCE_SAFETY_INTERVAL_H_
#define DPMSR_REFERENCE_SAFETY_INTERVAL_H_

#include "model/rational.h"
#include "model/scenario.h"

namespace dpmsr {

struct Interval {
  Rational lo, hi;
  bool Contains(const Rational& x) const { return lo <= x && x <= hi; }
};

// eqn: SafetyInterval: [min x-hat^N[0] + min{0, (T - alpha T^2/2) v^N[0]},
//                        max x-hat^N[0] + max{0, (T - alpha T^2/2) v^N[0]}],
// minimum and maximum over the entries (normal agents only). Requires at
// least one normal agent.
Interval SafetyInterval(const Scenario& scenario);

// eqn: DelaySafetyInterval: the same with min/max over z^N[0], the normal
// agents' positions at times 0, -1, ..., -tau.
Interval DelaySafetyInterval(const Scenario& scenario);

}  // namespace dpmsr

#endif  // DPMSR_REFERENCE_SAFETY_INTERVAL_H_
