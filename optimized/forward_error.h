// A rigorous running bound on how far a floating-point engine's state (the
// fast engine's in double, or the naive engine's in double or long double)
// is from the exact engine's, as long as both take the same trimming
// decisions. The
// derivation is in docs/fast-engine.md ("Forward error bound");
// in short:
//
// With the trimming decisions fixed, one step of a normal agent is linear:
//   x' = x + T v + h u,  v' = v + T u,  u = sum_kept a_ij y_j - W x - alpha v,
// h = T^2/2, W = sum_kept a_ij <= 1, y_j the sampled neighbour positions.
// In the coordinates (x, z = x + c v) both x' and z' are convex
// combinations of x_i, z_i and the y_j whenever
//   a/(1-h) <= c,  c <= a/(alpha T - 1) (if alpha T > 1),
//   alpha T - h - a/c - c T >= 0,          a = T - alpha h > 0,
// which is feasible under `eqn:alpha_T` (the lemma's nonnegativity in
// other coordinates). A convex combination does not amplify errors, so with
// E_k = max |error of x| and |error of z| over normal agents and the times
// a step can read, the errors after one step are at most the errors read
// plus the rounding of that step:
//   E_{k+1} = max_i (max(E_k, errors of the malicious values i kept) + rho_i),
//   rho_i   = gamma_K (|x_i| + T|v_i| + h U_i + c (|v_i| + T U_i)),
//   U_i     = sum_kept a_ij |y_j| + W_i |x_i| + alpha |v_i|,
// gamma_K = K u / (1 - K u), u = 2^-p the unit roundoff of the engine's
// type (p = 53 for double, 64 for the x87 long double), K = max in-degree
// + 10 (every rounding of the engine's formulas, conversions of T, alpha,
// T^2/2 and weights counted twice since ToFloat may truncate). E_0 and the malicious
// values' errors are computed exactly from the scenario. Then
//   |x-hat_i[t] - exact| <= E_k,  |v_i[k] - exact| <= 2 E_k / c.
// The bound itself is evaluated in double and inflated by 2^-40 relative,
// far more than its own rounding (and than reading a long double's
// magnitude as a double).
#ifndef DPMSR_OPTIMIZED_FORWARD_ERROR_H_
#define DPMSR_OPTIMIZED_FORWARD_ERROR_H_

#include <vector>

#include "model/rational.h"
#include "optimized/fast_engine.h"
#include "optimized/naive_engine.h"

namespace dpmsr {

// Engine: FastEngine, NaiveEngine, LongDoubleEngine or WideEngine.
template <typename Engine>
class BasicForwardErrorBound {
 public:
  // The bound for `engine` at its current time, which must be k = 0.
  // Throws std::invalid_argument when no c exists (eqn:alpha_T violated).
  explicit BasicForwardErrorBound(const Engine& engine);

  // Steps `engine` from k to k + 1 and the bound with it. Valid only while
  // the engine takes the exact engine's trimming decisions.
  void Step(Engine& engine);

  // E_k: bounds |error of x-hat_i[t]| for every normal agent i and every
  // time t the next step can read (t in [k - tau, k]).
  double position_hat_error() const { return error_; }
  // Bounds |error of x-hat_j[t]| for a value of agent j read at time k:
  // E_k for a normal agent, the exact conversion error for a malicious one.
  double sample_error(int j) const;
  // Bounds |error of v_i[k]| for every normal agent i.
  double velocity_error() const { return 2 * error_ / c_; }
  // The coordinate weight c of z = x + c v.
  double c() const { return c_; }

 private:
  const Scenario& scenario_;
  double c_ = 0;
  double gamma_ = 0;                     // gamma_K
  double error_ = 0;                     // E_k
  std::vector<double> malicious_error_;  // per agent; 0 for normal agents
  std::vector<double> abs_x_, abs_v_;    // |x_i[k]|, |v_i[k]| before a step
};

using ForwardErrorBound = BasicForwardErrorBound<FastEngine>;
extern template class BasicForwardErrorBound<FastEngine>;
extern template class BasicForwardErrorBound<NaiveEngine>;
extern template class BasicForwardErrorBound<LongDoubleEngine>;
extern template class BasicForwardErrorBound<WideEngine>;

}  // namespace dpmsr

#endif  // DPMSR_OPTIMIZED_FORWARD_ERROR_H_
