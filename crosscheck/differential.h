// Differential check of the two double engines against the exact engine:
// the exact engine (reference/exact_engine.h), the fast engine
// (optimized/fast_engine.h) and the naive engine (optimized/naive_engine.h)
// run the same scenario; after every step, every trimming decision of each
// double engine must agree with the exact engine's and every state value
// must agree within that engine's forward error bound.
//
// The bounds. The fast engine's is E_k of optimized/forward_error.h. The
// naive engine rounds differently (it sums the differences x_j - x_i where
// the fast engine sums x_j and subtracts W x_i), but within the same count
// of roundings per term, so its error obeys the same recurrence
//   E'_{k+1} = max_i (max(E'_k, errors of the malicious values i kept) + rho'_i)
// with rho'_i the rho_i of forward_error.h evaluated at the naive engine's
// state. Both states lie within E_k + E'_k of the exact one in x-hat (and
// 2 (E_k + E'_k) / c in v), so rho'_i <= rho_i + gamma_K C (E_k + E'_k) with
// C = 3 + 2T/c + (h + cT)(2 + 2 alpha/c) (the derivative of rho_i in the
// magnitudes it reads), and since max(E_k, ...) + rho_i <= E_{k+1} for every
// i, the naive bound runs as
//   E'_0 = E_0,  E'_{k+1} = E'_k + (E_{k+1} - E_k) + gamma_K C (E_k + E'_k).
// E'_0 = E_0 and the malicious errors are the fast engine's because both
// double engines convert the scenario identically: the check requires
// their initial states and their malicious positions to be equal doubles
// (a fast-versus-naive mismatch otherwise). The naive bound rests on the
// fast one, so the naive values are compared only at steps where the fast
// engine's decisions agreed too.
//
// A decision may legitimately differ only where the exact margin between
// competing values is within the bound: for a neighbour j whose status
// differs, either |r_j| <= err_j + E (r_j = x-hat_j[t_j] - x-hat_i[k], so its
// sign is uncertain) or |r_j - r_l| <= err_j + err_l for another received
// neighbour l (their order is uncertain), err the bound on each value read,
// and the double engine's value of j or of its competitor is not exact (two
// exact values compare exactly: exact ties must agree). Otherwise, since
// j's status follows from those signs and pairwise orders alone, a
// disagreement without such a near tie is a bug. A near-tie disagreement
// ends the comparison of that scenario (the states then follow different
// trimmed graphs) and is reported as such; a mismatch of either engine in
// the same step is reported in its place.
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
  // The comparison that ended the run (kNone while everything agrees).
  enum class Pair { kNone, kExactFast, kExactNaive, kFastNaive };
  Outcome outcome = Outcome::kAgree;
  Pair pair = Pair::kNone;
  int64_t steps_compared = 0;  // steps after which all three states were checked
  std::string message;         // "<pair>: what differed", for kNearTie and kMismatch
  // Over all checks: the largest |double - exact| of a normal agent's
  // position, and the final bounds, for the fast engine and the naive one.
  double max_position_error = 0;
  double final_position_bound = 0;
  double final_velocity_bound = 0;
  double naive_max_position_error = 0;
  double naive_final_position_bound = 0;
  double naive_final_velocity_bound = 0;
};

// "exact vs fast", "exact vs naive", "fast vs naive", or "none".
const char* PairName(DifferentialResult::Pair pair);

// Runs the three engines for scenario.steps steps (at most `max_steps` when
// >= 0). Throws what the engines throw for an invalid scenario.
DifferentialResult RunDifferential(const Scenario& scenario, int64_t max_steps = -1);

}  // namespace dpmsr

#endif  // DPMSR_CROSSCHECK_DIFFERENTIAL_H_
