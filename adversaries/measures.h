// The quantities of the proofs, on the normal agents of a run: the
// second-order extremes of `eqn: SecondOrderVariables` (windowed over tau + 1
// steps as in `eqn: DelayVarDefine`), their difference V of the proof of
// Corollary `cor:Synch`, the spread and the largest speed.
#ifndef DPMSR_ADVERSARIES_MEASURES_H_
#define DPMSR_ADVERSARIES_MEASURES_H_

#include <algorithm>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "model/debug_check.h"
#include "model/engine.h"
#include "model/rational.h"
#include "model/scenario.h"
#include "reference/exact_engine.h"
#include "reference/safety_interval.h"

namespace dpmsr {

// x-hat_i[k] of the normal agents (ascending agent order), in the engine's
// numbers (any DpMsrEngine, model/engine.h).
template <typename Engine>
std::vector<EngineNumber<Engine>> NormalPositions(const Engine& engine) {
  const Scenario& s = engine.scenario();
  std::vector<EngineNumber<Engine>> out;
  for (int i = 0; i < s.num_agents(); ++i) {
    if (!s.IsMalicious(i)) out.push_back(engine.position_hat(i, engine.k()));
  }
  return out;
}

// max and min of one vector (requires it nonempty).
template <typename Number>
Number MaxOf(const std::vector<Number>& values) {
  DPMSR_DCHECK(!values.empty());
  return *std::max_element(values.begin(), values.end());
}
template <typename Number>
Number MinOf(const std::vector<Number>& values) {
  DPMSR_DCHECK(!values.empty());
  return *std::min_element(values.begin(), values.end());
}

// Keeps the last `window` vectors of normal positions and reports
//   x-bar[k] = max over them, x-under[k] = min over them, V = x-bar - x-under.
// window = 2 gives `eqn: SecondOrderVariables` (x-hat^N[k], x-hat^N[k-1]),
// window = tau + 2 gives `eqn: DelayVarDefine` (x-hat^N[k - tau - 1 .. k]).
// Before the window is full it uses what it has (at k = 0: x-hat^N[0]).
// Number is Rational (ExtremesWindow) or double.
template <typename Number>
class ExtremesWindowOf {
 public:
  explicit ExtremesWindowOf(int window) : window_(window) {}
  void Push(std::vector<Number> normal_positions) {
    history_.push_back(std::move(normal_positions));
    if (static_cast<int>(history_.size()) > window_) history_.pop_front();
    upper_ = MaxOf(history_.front());
    lower_ = MinOf(history_.front());
    for (const auto& row : history_) {
      upper_ = std::max(upper_, MaxOf(row));
      lower_ = std::min(lower_, MinOf(row));
    }
  }
  const Number& upper() const { return upper_; }  // x-bar
  const Number& lower() const { return lower_; }  // x-under
  Number V() const { return upper_ - lower_; }

 private:
  int window_;
  std::deque<std::vector<Number>> history_;
  Number upper_{}, lower_{};
};
using ExtremesWindow = ExtremesWindowOf<Rational>;

// Watches a run, one step at a time, for what Theorems `NecSufSynch` and
// `Theorem: DelaySuf` promise the normal agents on a graph that meets their
// condition, and for the derived speed bound:
//   safety     every normal x-hat_i[k] in `safe` (S of `eqn: SafetyInterval`
//              or S_tau of `eqn: DelaySafetyInterval`);
//   monotone   x-bar and x-under over the last `window` times never move
//              outward from k = 1 on (at k = 1 the velocity term of S may
//              carry an agent beyond the initial range, which S allows);
//   speed      max_i |v_i[k]| <= SpeedBoundFactor * V(k);
//   agreement  c V(k) <= V(1) / 64, c = max(1, SpeedBoundFactor): positions
//              and speeds agree to V(1) / 64, and stay so (V never grows).
// Times before 0 count as z[0] (x-hat[0] repeated: the window ignores a
// scenario's history).
class ConsensusWatch {
 public:
  // `engine` at k = 0; window 2 (synchronous) or tau + 2 (`eqn: DelayVarDefine`).
  ConsensusWatch(const ExactEngine& engine, Interval safe, int window);
  // After each step: the first check that fails at this step, worded for a
  // report ("agent 3 leaves the safety interval at k = 7"), or empty.
  std::string Observe(const ExactEngine& engine);
  bool agreed() const { return agreed_; }

 private:
  Interval safe_;
  Rational speed_factor_, c_;
  ExtremesWindow extremes_;
  Rational upper_, lower_, eps_;
  bool agreed_ = false;
};

// A lower bound of beta of the proofs of Theorem `NecSufSynch` and
// Corollary `cor:Synch`: the smallest nonzero entry of [Phi_1k Phi_2k]
// (Lemma `lemmapositionupdates`) over every trimmed graph the run could
// use, not only those it used. With weights a_ij (kept: 1/(1 + q) for q
// kept neighbours, q <= in-degree; degree: 1/(1 + d_i)) the normal rows hold
// T^2/2 a_ij off the diagonal, 2 - alpha T - T^2/2 sum_j a_ij[k] and
// alpha T - 1 - T^2/2 sum_j a_ij[k-1] on it; the minimum is taken over
// every value these can take. Requires the kept or the degree policy
// (std::invalid_argument otherwise).
Rational BetaLowerBound(const Scenario& scenario);

// max_i |v_i[k]| over the normal agents.
Rational MaxNormalSpeed(const ExactEngine& engine);

// The factor c of the speed bound max_i |v_i[k]| <= c V(k) for k >= 1, V of
// ExtremesWindow over the times k - tau - 1 .. k (window tau + 2; for tau = 0
// the V of `eqn: SecondOrderVariables`): what turns agreement of the
// positions into agreement of the velocities. Derivation: with u_i[k-1] =
// s_i - alpha v_i[k-1], s_i = sum_j a_ij (x-hat_j[t_j] - x-hat_i[k-1]) over
// the kept samples, eliminating v_i[k-1] from the two rows of
// `eqn: SecondOrderDynamicsDicrete` gives
//   v_i[k] = (1 - alpha T) / (T (1 - alpha T / 2)) (x-hat_i[k] - x-hat_i[k-1])
//            + T / (2 - alpha T) s_i.
// Kept samples lie in the normal range of their times (the trimming removes
// whatever lies beyond it) and sum_j a_ij <= 1, so |s_i| <= V(k), as is the
// position difference; hence c = (2 |1 - alpha T| + T^2) / (T (2 - alpha T)).
// Requires alpha T < 2, which `eqn:alpha_T` implies (std::invalid_argument
// otherwise).
Rational SpeedBoundFactor(const Scenario& scenario);

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_MEASURES_H_
