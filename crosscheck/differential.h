// Differential check of the fast engine against the exact engine: both run
// the same scenario; after every step, every trimming decision must agree
// and every state value must agree within the forward error bound
// (optimized/forward_error.h).
//
// A decision may legitimately differ only where the exact margin between
// competing values is within the bound: for a neighbour j whose status
// differs, either |r_j| <= err_j + E (r_j = x-hat_j[t_j] - x-hat_i[k], so its
// sign is uncertain) or |r_j - r_l| <= err_j + err_l for another received
// neighbour l (their order is uncertain), err the bound on each value read,
// and the fast engine's value of j or of its competitor is not exact (two
// exact values compare exactly: exact ties must agree). Otherwise, since
// j's status follows from those signs and pairwise orders alone, a
// disagreement without such a near tie is a bug. A near-tie disagreement
// ends the comparison of that scenario (the states then follow different
// trimmed graphs) and is reported as such.
#ifndef DPMSR_CROSSCHECK_DIFFERENTIAL_H_
#define DPMSR_CROSSCHECK_DIFFERENTIAL_H_

#include <cstdint>
#include <string>

#include "model/scenario.h"

namespace dpmsr {

struct DifferentialResult {
  enum class Outcome {
    kAgree,     // every step compared, all agreed
    kNearTie,   // a decision differed at a near tie (see above)
    kMismatch,  // a decision or a value disagreed beyond the bound: a bug
  };
  Outcome outcome = Outcome::kAgree;
  int64_t steps_compared = 0;  // steps after which both states were checked
  std::string message;         // what differed, for kNearTie and kMismatch
  // Over all checks: the largest |fast - exact| of a normal agent's
  // position, and the bound E at that time; the final bound.
  double max_position_error = 0;
  double final_position_bound = 0;
  double final_velocity_bound = 0;
};

// Runs both engines for scenario.steps steps (at most `max_steps` when >= 0).
// Throws what the engines throw for an invalid scenario.
DifferentialResult RunDifferential(const Scenario& scenario, int64_t max_steps = -1);

}  // namespace dpmsr

#endif  // DPMSR_CROSSCHECK_DIFFERENTIAL_H_
