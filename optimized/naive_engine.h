// The naive floating-point engine: DP-MSR and the conventional law on IEEE
// double (NaiveEngine), on long double (LongDoubleEngine: the x87 80-bit
// format on x86-64, a 64-bit mantissa, so 2^11 times finer than double) or
// on a 192-bit binary float (WideEngine, model/rational.h's WideFloat),
// written plainly so that it is obviously right. It is the baseline the fast
// engine's speed is measured against (bench/optimized/fast_engine_bench.cc)
// and the third engine of the differential check (crosscheck/), an
// implementation of the same model that shares no code with the fast
// engine (optimized/fast_engine.h and its sources, optimized/trimming_kernel.h).
// In long double and WideFloat it is the certified runs' finer tiers
// (verification/certified.h), with the forward error bound of
// optimized/forward_error.h at the unit roundoff of that type.
//
// Contract: the whole scripted model of the exact engine
// (reference/exact_engine.h), step for step as it states it:
// dynamics `eqn: SecondOrderDynamicsDicrete`, control law `eq3` /
// `eqn: DelayControl1` with u_i = sum_kept a_ij (x-hat_j[t_j] - x-hat_i[k])
// - alpha v_i, step 2 of DP-MSR with the tie rule of reference/trimming.h,
// asynchronous updates holding the sampled values and weights, per-edge
// delays, omissive faults (trim f - m_i on each side), time-varying G0[k],
// the three weight policies, scripted malicious positions.
//
// How it computes, per normal agent at each step, in fresh vectors: at an
// update time it reads the received values x-hat_j[t_j] in ascending
// neighbour order, sorts copies of the indices with r_j >= 0 (largest
// first) and with r_j <= 0 (smallest first), r_j = x-hat_j[t_j] - x-hat_i[k],
// by two stable sorts and drops the first f - m_i of each (none under the
// conventional law); signs and orders come from comparing the values
// x-hat_j[t_j] and x-hat_i[k], which rounding the r_j could blur. At every
// step it sums the kept r_j in that order and divides the sum by
// 1 + (kept count) (kKept) or by 1 + d_i[k] (kDegree), or sums a_ij r_j
// (kExplicit); then x' = (x + T v) + h u and v' = v + T u with h = T^2/2
// converted once. Serial, no precomputed layout. At most d_i + 10
// roundings reach any term of x' or v' (d_i the in-degree), within the
// count of the forward error bound (optimized/forward_error.h);
// crosscheck/differential.h bounds this engine's error from it.
//
// Inputs convert as in the fast engine: x-hat = ToFloat(x) - ToFloat(delta)
// (and the same for malicious positions), so both double engines start from
// the same doubles. The constructor refuses (InputError naming the field) a
// value that does not convert to a finite Float; Step() throws
// std::overflow_error naming the agent and time when a new position or
// velocity is not finite, after which the engine may only be destroyed.
#ifndef DPMSR_OPTIMIZED_NAIVE_ENGINE_H_
#define DPMSR_OPTIMIZED_NAIVE_ENGINE_H_

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "model/engine.h"
#include "model/scenario.h"
#include "optimized/used_sample.h"

namespace dpmsr {

template <typename Float>
class BasicNaiveEngine {
 public:
  using Number = Float;

  // Validates the scenario (throws InputError), converts it to Float
  // (throws InputError for a value that is not a finite Float) and sets
  // the state at k = 0 from x0, v0, delta and the history z[0].
  explicit BasicNaiveEngine(Scenario scenario);

  // A copy shares the scenario (it is never changed), so copying an engine
  // to look ahead costs its state alone.
  const Scenario& scenario() const { return *scenario_; }
  int64_t k() const { return k_; }

  // Advances from k to k + 1. Throws std::overflow_error when a new state
  // value is not finite.
  void Step();
  // The same with x_m[k+1] of each malicious index m (physical, as the
  // exact engine's Step(malicious_next)) in place of the script: x-hat_m =
  // x_m - delta_m in Float, and later steps keep that value unless given
  // another. Requires one value per entry of scenario().malicious.
  void Step(const std::vector<Float>& malicious_next);
  // Sets x-hat_m of malicious index m for the next steps, in place of the
  // script (as the fast engine's SetMaliciousTarget).
  void SetMaliciousTarget(int m, Float x_hat) { targets_[m].assign(1, x_hat); }

  // Physical position x_i[k] = x-hat_i[k] + delta_i and velocity v_i[k].
  Float position(int i) const { return position_hat(i, k_) + delta_[i]; }
  Float velocity(int i) const { return velocity_[i]; }
  // x-hat_i[time] for time in [k - tau - 1, k] and time >= -tau (as the
  // fast engine); throws std::out_of_range outside that window.
  Float position_hat(int i, int64_t time) const;

  // Whether agent i sampled and trimmed at time k-1 (an update time).
  bool updated_last_step(int i) const { return updated_[i]; }
  // The neighbours agent i ignored at its last update, ascending.
  const std::vector<int>& ignored(int i) const { return ignored_[i]; }
  // The number of values agent i missed at its last update (omissions).
  int missed(int i) const { return missed_[i]; }
  // tau_ji[k], the delay of edge (j, i) at time k (0 for unlisted edges).
  int64_t delay(int j, int i, int64_t k) const;
  // What normal agent i used in the last step: the neighbours it did not
  // ignore at its last update, ascending, with the values read then. Empty
  // for malicious agents and before the first step.
  const std::vector<BasicUsedSample<Float>>& used(int i) const { return used_[i]; }

 private:
  // Steps 1-2 for normal agent i at an update time k on G0[k].
  void SampleAndTrim(int i, const Digraph& graph);

  std::shared_ptr<const Scenario> scenario_;
  int n_ = 0;
  int64_t k_ = 0;
  Float T_ = 0, alpha_ = 0;
  Float half_t2_ = 0;  // T^2/2 rounded once from the exact value
  // hat_.back() = x-hat[k], hat_[hat_.size() - 1 - l] = x-hat[k - l].
  std::deque<std::vector<Float>> hat_;
  std::vector<Float> velocity_, delta_;
  std::vector<std::vector<Float>> targets_;  // malicious x-hat targets, per entry of malicious
  std::vector<Float> edge_weight_;           // kExplicit: per graph edge
  std::vector<int> delay_index_;             // per graph edge: index into delays or -1
  // Per agent, fixed at its last update: the used samples, the divisor
  // 1 + (kept count or d_i[k]) of the uniform weights, the ignored
  // neighbours and the missed count.
  std::vector<std::vector<BasicUsedSample<Float>>> used_;
  std::vector<int> divisor_;
  std::vector<std::vector<int>> ignored_;
  std::vector<int> missed_;
  std::vector<bool> updated_;
};

using NaiveEngine = BasicNaiveEngine<double>;
using LongDoubleEngine = BasicNaiveEngine<long double>;
using WideEngine = BasicNaiveEngine<WideFloat>;
extern template class BasicNaiveEngine<double>;
extern template class BasicNaiveEngine<long double>;
extern template class BasicNaiveEngine<WideFloat>;
static_assert(DpMsrEngine<NaiveEngine>);
static_assert(DpMsrEngine<LongDoubleEngine>);
static_assert(DpMsrEngine<WideEngine>);

}  // namespace dpmsr

#endif  // DPMSR_OPTIMIZED_NAIVE_ENGINE_H_
