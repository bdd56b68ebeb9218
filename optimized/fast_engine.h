// The optimised double engine: the same DP-MSR and conventional law as the
// exact reference engine (reference/exact_engine.h), with the same public
// entry points, on IEEE double. It follows the exact engine's semantics step
// for step: dynamics `eqn: SecondOrderDynamicsDicrete`, control law `eq3` /
// `eqn: DelayControl1`, trimming of step 2 (reference/trimming.h, including
// the tie rule; on doubles optimized/trimming_kernel.h), asynchronous
// updates with held samples, per-edge delays, omissive faults (trim
// f - m_i), time-varying G0[k], malicious positions.
//
// What differs is arithmetic and layout:
//   * Inputs are converted with ToDouble (model/rational.h). A value that
//     is not a dyadic rational with a 53-bit mantissa (0.3, 1/3, 1e300) is
//     then not exact; optimized/forward_error.h bounds the consequences.
//   * State is structure-of-arrays: one array per quantity, indexed by agent.
//   * Positions live in a ring of the last tau + 2 steps (tau + 1 for
//     delayed sampling, one more so that the samples used by the last step
//     stay readable through used()).
//   * In-neighbours are read straight from the scenario graph's CSR arrays;
//     per-edge state (trim status, constant delay) is one array over the
//     CSR slots.
//   * Steps run in parallel across agents (OpenMP) with per-thread scratch
//     allocated once: the step loop allocates nothing.
//   * The trimming runs on a kernel path (optimized/kernel_path.h): scalar,
//     agent by agent, or a vector's width of agents at a time (a lane per
//     agent) on a Highway target. The vector path takes each aligned group
//     of `lanes` consecutive normal agents of equal in-degree, in scenarios
//     without omissions, time-varying G0[k] or explicit weights; every other
//     agent, and every agent of other scenarios, goes through the scalar
//     path. Both compute bit-identical states and decisions.
//
// Non-finite values. Every value a step reads is finite, so no comparison
// ever sees a NaN: the constructor refuses (InputError naming the field) any
// input that does not convert to a finite double, and Step() refuses (throws
// std::overflow_error naming the agent and time) when a new position or
// velocity would be +-inf or NaN, e.g. because an untrimmed malicious value
// near the top of the double range overflows a sum. Huge finite values
// (1e300) are ordinary values: they are trimmed like any other. After Step()
// throws, the engine may only be destroyed.
#ifndef DPMSR_OPTIMIZED_FAST_ENGINE_H_
#define DPMSR_OPTIMIZED_FAST_ENGINE_H_

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "model/engine.h"
#include "model/scenario.h"
#include "optimized/huge_page_allocator.h"
#include "optimized/kernel_path.h"
#include "optimized/line_aligned_allocator.h"
#include "optimized/used_sample.h"

namespace dpmsr {

class FastEngine {
 public:
  using Number = double;

  // Validates the scenario (throws InputError), converts it to double
  // (throws InputError for a value that is not a finite double) and sets
  // the state at k = 0 from x0, v0, delta and the history z[0]. Taken by
  // value: callers with a large scenario can move it in rather than hold
  // two copies of the graph. `path` is the trimming kernel's path
  // (AvailableKernelPaths(), KernelPathNamed()); every path gives the same
  // results, bit for bit.
  explicit FastEngine(Scenario scenario, KernelPath path = BestKernelPath());

  const Scenario& scenario() const { return scenario_; }
  const KernelPath& kernel_path() const { return path_; }
  // How many agents the vector path takes (at every step); 0 on the scalar
  // path or when no group qualifies.
  int vector_agents() const { return vector_agents_; }
  int64_t k() const { return k_; }

  // Advances from k to k + 1. Throws std::overflow_error when a new state
  // value is not finite (see the file comment).
  void Step();

  // Replaces the script of malicious index m (into scenario().malicious):
  // from the next Step() on, the agent moves to x-hat_m = x_hat at every
  // step until the next call. For adversaries that choose each move from
  // the double state; the forward error bound of the run stays valid only
  // when x_hat is the exact value meant.
  void SetMaliciousTarget(int m, double x_hat) { targets_[m].assign(1, x_hat); }

  // Physical position x_i[k] = x-hat_i[k] + delta_i and velocity v_i[k].
  double position(int i) const { return position_hat(i, k_) + delta_[i]; }
  double velocity(int i) const { return velocity_[i]; }
  // x-hat_i[time] for time in [k - tau - 1, k] and time >= -tau (times
  // before 0 come from z[0]).
  double position_hat(int i, int64_t time) const;
  // x-hat_i[k] of every agent at the current k (one row of the ring): for
  // passes over all agents, which position_hat would make pay a ring index
  // (two integer divisions) per agent. Valid until the next Step().
  std::span<const double> positions_hat() const {
    return {ring_.data() + RingIndex(k_) * n_, static_cast<size_t>(n_)};
  }

  // Whether agent i sampled and trimmed at time k-1 (an update time).
  bool updated_last_step(int i) const { return updated_[i] != 0; }
  // The neighbours agent i ignored at its last update, ascending. The
  // reference stays valid until the next call of ignored() on this engine.
  const std::vector<int>& ignored(int i) const;
  // The number of values agent i missed at its last update (omissions).
  int missed(int i) const { return missed_[i]; }
  // What normal agent i used in the last step: the neighbours it did not
  // ignore, ascending, with sampling times, weights and the values read.
  // Empty for malicious agents and before the first step.
  std::vector<UsedSample> used(int i) const;

 private:
  // Per CSR slot of the scenario graph: what agent i did with that
  // neighbour at its last update.
  enum SlotStatus : uint8_t { kKept, kIgnored, kMissed, kAbsent };

  // The constructor's setup steps, in this order (each throws InputError
  // naming the first input that does not convert to a finite double).
  // Gains, the ring's shape and whether updates are synchronous.
  void SetGains();
  // delta, v0 and the ring rows of x0 and the history z[0].
  void SetInitialState();
  // malicious_index_, any_omissions_ and the converted targets.
  void SetMaliciousAgents();
  // edge_delay_ and delay_escapes_ (none without delays).
  void SetEdgeDelays();
  // edge_weight_ (kExplicit only) and present_ (time-varying G0[k] only).
  void SetEdgeWeightsAndSets();
  // inverse_ and the per-thread scratch, sized by the maximum in-degree.
  void AllocateScratch();
  // group_lanes_ and vector_group_ (the agents the vector path takes).
  void PlanGroups();

  int64_t RingIndex(int64_t time) const;
  // The ring row of x-hat[k_ - tau_ij[k_]] for CSR slot e.
  const double* RowAt(int e) const;
  // tau_ij[k] of CSR slot e.
  int64_t DelayAt(int e, int64_t k) const;
  // Steps 1-2 and the held sums for normal agent i at an update time k;
  // row_now = RingIndex(k).
  void SampleAndTrim(int i, int thread, int64_t row_now);
  // The stages of SampleAndTrim and what they pass on
  // (optimized/fast_engine_sample_and_trim.h).
  struct SampleArrays;
  struct Gathered;
  struct Marked;
  struct HeldSums;
  Gathered Gather(int i, int64_t row_now, const SampleArrays& a) const;
  Marked MarkAndSum(double own, int trim, int received, const SampleArrays& a) const;
  HeldSums Weights(const Gathered& gathered, const Marked& marked, const SampleArrays& a) const;
  // A step of agent i from k to k + 1 on the scalar path, and of the group
  // of path_.lanes agents from i on the vector path, writing x-hat[k+1] to
  // x_next and v[k+1] in place. Return 1 if a new value is not finite.
  int StepAgent(int i, int thread, int64_t row_now, double* x_next);
  int StepGroup(int i, int thread, int64_t row_now, double* x_next);
  // Prefetches the positions agent i would sample at time k_ (whether it
  // updates then is not looked at: another thread may be deciding it).
  void PrefetchSamples(int i, int64_t row_now) const;
  // Whether normal agent i updates at k_ (UpdateSchedule::IsUpdateTime),
  // advancing its next update time: call once per agent and step.
  bool UpdatesNow(int i);
  // Throws std::overflow_error for the first agent whose new state is not
  // finite.
  void ThrowOverflow() const;

  Scenario scenario_;
  KernelPath path_;
  int n_ = 0;
  int64_t k_ = 0;
  int64_t ring_size_ = 2;  // tau + 2
  bool synchronous_ = true;
  double T_ = 0, alpha_ = 0, half_t2_ = 0, inv_half_t2_ = 0;

  // Structure of arrays, indexed by agent.
  // ring_[RingIndex(t) * n + i] = x-hat_i[t], on huge pages (read at
  // random by every gather).
  std::vector<double, fast::HugePageAllocator<double>> ring_;
  std::vector<double> velocity_;
  std::vector<double> delta_;
  // The held part of u_i (fixed at each update, Section
  // `Subsec: AsynchFormulation`): u_i = held_sum_i - held_weight_i x_i - alpha v_i
  // with held_sum_i = sum_kept a_ij x-hat_j[t_j] and held_weight_i = sum_kept a_ij.
  // Not stored by synchronous steps on the vector path (every agent updates
  // at every step, so nothing is held).
  std::vector<double> held_sum_, held_weight_;
  std::vector<double> inverse_;  // inverse_[m] = 1.0 / m, m <= max degree + 1
  std::vector<int> missed_;
  std::vector<int64_t> last_update_;  // asynchronous only: agent's last update time
  // Asynchronous only: the schedules in 12 bytes per agent instead of
  // UpdateSchedule's 48, evaluated without a division. update_period_[i]:
  // the period (1 for every step), or 0 for listed times (then
  // IsUpdateTime); next_update_[i]: the agent's first update time >= k.
  std::vector<int64_t> next_update_;
  std::vector<int32_t> update_period_;
  std::vector<int> malicious_index_;  // index into scenario.malicious or -1
  std::vector<uint8_t> updated_;
  std::vector<uint8_t> omitting_;  // agent omits its transmission now
  bool any_omissions_ = false;     // some malicious agent omits at some time

  // Per CSR slot of scenario.graph (edges() order).
  std::vector<uint8_t> status_;
  // tau_ij: below kDelayEscape a constant delay; kDelayEscape: the delay is
  // scenario.delays[d] (a cycling list or a long delay) for the pair
  // (e, d) in delay_escapes_ (sorted); empty: no delays at all.
  static constexpr int kDelayEscape = 255;
  std::vector<uint8_t> edge_delay_;
  std::vector<std::pair<int, int>> delay_escapes_;
  // row_of_delay_[d]: the ring row of x-hat[k - d] at the current step k,
  // d = 0..min(tau, kDelayEscape - 1), set at the start of each Step().
  std::vector<const double*> row_of_delay_;
  std::vector<double> edge_weight_;  // kExplicit only
  // present_[p][e]: edge e of the graph is in edge_sets[p] (time-varying).
  std::vector<std::vector<uint8_t>> present_;
  const std::vector<uint8_t>* present_now_ = nullptr;  // G0[k]; null: G0[k] = G
  // Malicious targets x-hat_m[k+1], converted once: targets_[m][q].
  std::vector<std::vector<double>> targets_;

  // Agents per step of the loop: path_.lanes when some group takes the
  // vector path, else 1. vector_group_[b]: the agents b * group_lanes_ ..
  // (b + 1) * group_lanes_ - 1 take it.
  int group_lanes_ = 1;
  std::vector<uint8_t> vector_group_;
  int vector_agents_ = 0;

  // Per-thread scratch of size max in-degree (group_*: times the lanes),
  // allocated in the constructor.
  // Each buffer on lines of its own (optimized/line_aligned_allocator.h):
  // threads store into their scratch at every agent.
  struct Scratch {
    fast::LineAlignedVector<double> value;
    fast::LineAlignedVector<int> slot;
    fast::LineAlignedVector<int> upper, lower;
    fast::LineAlignedVector<uint8_t> drop;
    // A group's values and decisions transposed, [q * lanes + l].
    fast::LineAlignedVector<double> group_value;
    fast::LineAlignedVector<uint8_t> group_drop;
    fast::LineAlignedVector<double> group_own, group_sum, group_held_sum, group_held_weight;
    fast::LineAlignedVector<int> group_kept;
  };
  std::vector<Scratch> scratch_;
  mutable std::vector<int> ignored_scratch_;
};

static_assert(DpMsrEngine<FastEngine>);

}  // namespace dpmsr

#endif  // DPMSR_OPTIMIZED_FAST_ENGINE_H_
