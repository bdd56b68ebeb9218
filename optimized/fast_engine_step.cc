// The fast engine's step from k to k + 1 (the class and its contract:
// optimized/fast_engine.h): the loop over the agents, in parallel above a
// threshold, each group of agents on the vector path (StepGroup) or each
// agent on the scalar path (StepAgent: its sample-and-trim at an update
// time, optimized/fast_engine_sample_and_trim.h), the malicious agents'
// scripted moves, the update schedules, the ring rows of the delays, the
// prefetch of the next agents' samples, and the refusal of a non-finite
// state (std::overflow_error).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <omp.h>

#include "optimized/fast_engine.h"
#include "optimized/fast_engine_sample_and_trim.h"
#include "optimized/trimming_kernel.h"

namespace dpmsr {
namespace {

// Below this many agents a step runs on one thread: the fork/join of a
// parallel region costs more than the work.
constexpr int kParallelThreshold = 4096;

// How many agents ahead Step() prefetches neighbour positions: enough to
// cover a memory latency (~100 ns) with a step's per-agent work (~25-50 ns).
// Further ahead puts more prefetches in flight than the miss buffers hold,
// and the prefetch instructions stall: at n = 10^6 on the vector path, 8
// agents ahead ran about 10% slower than 4, 16 about 20%.
constexpr int kPrefetchAgents = 4;

// The state update of a normal agent, shared by both paths so that they
// round alike: u_i = sum_kept a_ij (x-hat_j[t_j] - x-hat_i[k]) - alpha v_i
// in the held form, then `eqn: SecondOrderDynamicsDicrete`.
struct NextState {
  double x, v;
};
[[gnu::always_inline]] inline NextState UpdateNormal(double x, double v, double held_sum,
                                                     double held_weight, double T, double alpha,
                                                     double half_t2) {
  const double u = held_sum - held_weight * x - alpha * v;
  return {x + T * v + half_t2 * u, v + T * u};
}

}  // namespace

int64_t FastEngine::DelayAt(int e, int64_t k) const {
  if (edge_delay_.empty()) return 0;
  const int d = edge_delay_[e];
  if (d != kDelayEscape) return d;
  const auto it = std::lower_bound(delay_escapes_.begin(), delay_escapes_.end(), std::pair{e, 0});
  return scenario_.delays[it->second].At(k);
}

const double* FastEngine::RowAt(int e) const {
  return ring_.data() + RingIndex(k_ - DelayAt(e, k_)) * n_;
}

int64_t FastEngine::RingIndex(int64_t time) const {
  return ((time % ring_size_) + ring_size_) % ring_size_;
}

// Update times are 0 (unless at_zero is false) and offset + m * period for
// m >= 0 (0 <= offset < period, Validate): after an update at k the next is
// the offset if k = 0 < offset, else k + period.
[[gnu::always_inline]] inline bool FastEngine::UpdatesNow(int i) {
  if (synchronous_) return true;
  const int32_t period = update_period_[i];
  if (period == 0) return scenario_.updates[i].IsUpdateTime(k_);
  if (next_update_[i] != k_) return false;
  next_update_[i] =
      k_ == 0 && scenario_.updates[i].offset > 0 ? scenario_.updates[i].offset : k_ + period;
  return true;
}

[[gnu::always_inline]] inline void FastEngine::PrefetchSamples(int i, int64_t row_now) const {
  // Neighbours are random, so at large n every gather misses the cache; the
  // trimming work between two agents' gathers is long enough that the
  // processor would not issue the next agent's loads early by itself, and
  // the misses would be paid one agent at a time. A delayed sample's row is
  // the one it will be read from (a constant delay is one byte per edge; an
  // escaped one is prefetched from x-hat[k], as a hint only).
  const Digraph& g = scenario_.graph;
  const auto neighbours = g.in_neighbours(i);
  const int* const nb = neighbours.data();
  const double* const ring = ring_.data();
  const int64_t n = n_;
  if (edge_delay_.empty()) {
    const double* const x_now = ring + row_now * n;
    for (size_t q = 0; q < neighbours.size(); ++q) __builtin_prefetch(x_now + nb[q]);
    return;
  }
  const uint8_t* const delay = edge_delay_.data() + (nb - g.in_neighbours(0).data());
  const double* const* const rows = row_of_delay_.data();
  for (size_t q = 0; q < neighbours.size(); ++q) {
    __builtin_prefetch(rows[delay[q] == kDelayEscape ? 0 : delay[q]] + nb[q]);
  }
}

[[gnu::always_inline]] inline int FastEngine::StepAgent(int i, int thread, int64_t row_now,
                                                        double* x_next) {
  const double x = ring_[row_now * n_ + i];
  const double v = velocity_[i];
  double xn, vn;
  const int m = malicious_index_[i];
  if (m >= 0) {
    // As ExactEngine: the strategy's next position, u from the dynamics.
    const auto& targets = targets_[m];
    xn = targets[static_cast<size_t>(k_) % targets.size()];
    const double u = inv_half_t2_ * (xn - x - T_ * v);
    vn = v + T_ * u;
    updated_[i] = 0;
  } else {
    updated_[i] = UpdatesNow(i);
    if (updated_[i]) SampleAndTrim(i, thread, row_now);
    const NextState next = UpdateNormal(x, v, held_sum_[i], held_weight_[i], T_, alpha_, half_t2_);
    xn = next.x;
    vn = next.v;
  }
  x_next[i] = xn;
  // In place: a step reads only the agent's own velocity.
  velocity_[i] = vn;
  // Bitwise on 0/1 integers: || would branch.
  return static_cast<int>(!std::isfinite(xn)) | static_cast<int>(!std::isfinite(vn));
}

// Steps 1-2 and the update for the group of lanes normal agents from i0, all
// of in-degree d, on the vector path: the values gathered transposed (lane
// l = agent i0 + l), the group kernel, then per lane the statuses, held sums
// and state update by the scalar path's expressions (Weights' uniform
// weights, UpdateNormal). With equal degrees and nothing omitted, every
// neighbour is received and the trim is the same for every lane; the
// group's CSR slots are contiguous, agent i0 + l's being
// first + l * d .. first + l * d + d - 1. Lanes that do not update now
// (asynchronous) are trimmed along with the others, their results unused.
int FastEngine::StepGroup(int i0, int thread, int64_t row_now, double* x_next) {
  const Scenario& s = scenario_;
  const Digraph& g = s.graph;
  const int lanes = group_lanes_;
  const int d = g.in_degree(i0);
  const int* const nb = g.in_neighbours(i0).data();
  const int first = static_cast<int>(nb - g.in_neighbours(0).data());
  const double* const x_now = ring_.data() + row_now * n_;
  Scratch& sc = scratch_[thread];
  double* const value = sc.group_value.data();
  uint8_t* const drop = sc.group_drop.data();
  uint8_t* const status = status_.data();
  uint8_t* const updated = updated_.data();
  double* const held_sum = sc.group_held_sum.data();
  double* const held_weight = sc.group_held_weight.data();
  bool any_update = false;
  for (int l = 0; l < lanes; ++l) {
    const int i = i0 + l;
    if (i + kPrefetchAgents < n_) PrefetchSamples(i + kPrefetchAgents, row_now);
    updated[i] = UpdatesNow(i);
    any_update = any_update || updated[i];
  }
  if (any_update) {
    if (edge_delay_.empty() && synchronous_) {
      for (int l = 0; l < lanes; ++l) {
        for (int q = 0; q < d; ++q) value[q * lanes + l] = x_now[nb[l * d + q]];
      }
    } else {
      // A lane that does not update now reads nothing (its own position
      // stands in: any finite value would do). A constant delay's row comes
      // from the step's table row_of_delay_ (a byte load and a lookup per
      // edge); an escaped one from DelayAt.
      const uint8_t* const delay = edge_delay_.empty() ? nullptr : edge_delay_.data() + first;
      const double* const* const rows = row_of_delay_.data();
      for (int l = 0; l < lanes; ++l) {
        if (!updated[i0 + l]) {
          for (int q = 0; q < d; ++q) value[q * lanes + l] = x_now[i0 + l];
          continue;
        }
        for (int q = 0; q < d; ++q) {
          const int slot = l * d + q;
          const int byte = delay ? delay[slot] : 0;
          const double* const row = byte != kDelayEscape ? rows[byte] : RowAt(first + slot);
          value[q * lanes + l] = row[nb[slot]];
        }
      }
    }
    for (int l = 0; l < lanes; ++l) sc.group_own[l] = x_now[i0 + l];
    fast::TrimGroup group;
    group.lanes = lanes;
    group.received = d;
    group.trim = s.algorithm == Algorithm::kDpMsr ? s.f : 0;
    group.value = value;
    group.own = sc.group_own.data();
    // kKept = 0 and kIgnored = 1, so a drop flag is the status, and the
    // kernel's lane-major decisions are the group's statuses in CSR order:
    // a synchronous step (every lane updates) has them written in place.
    static_assert(kKept == 0 && kIgnored == 1);
    group.drop = synchronous_ ? status + first : drop;
    group.kept = sc.group_kept.data();
    group.sum = sc.group_sum.data();
    group.lane_value = sc.value.data();
    group.scratch = {sc.upper.data(), sc.lower.data()};
    // Lanes that do not update hold their own position d times, a tie the
    // kernel would otherwise redo in scalar.
    group.active = updated + i0;
    path_.trim_group(group);
    const bool kept_weights = s.weights == WeightPolicy::kKept;
    for (int l = 0; l < lanes; ++l) {
      const int i = i0 + l;
      if (!updated[i]) continue;
      if (!synchronous_) std::memcpy(status + first + l * d, drop + l * d, d);
      // missed_[i] stays 0: the vector path runs only without omissions.
      const int kept = sc.group_kept[l];
      const double w = inverse_[1 + (kept_weights ? kept : d)];
      held_sum[l] = sc.group_sum[l] * w;
      held_weight[l] = kept * w;
      // Synchronous steps use the held sums only now: 16 bytes per agent
      // less to store.
      if (!synchronous_) {
        last_update_[i] = k_;
        held_sum_[i] = held_sum[l];
        held_weight_[i] = held_weight[l];
      }
    }
  }
  int bad = 0;
  for (int l = 0; l < lanes; ++l) {
    const int i = i0 + l;
    const bool now = updated[i];
    const NextState next =
        UpdateNormal(x_now[i], velocity_[i], now ? held_sum[l] : held_sum_[i],
                     now ? held_weight[l] : held_weight_[i], T_, alpha_, half_t2_);
    x_next[i] = next.x;
    velocity_[i] = next.v;
    bad |= static_cast<int>(!std::isfinite(next.x)) | static_cast<int>(!std::isfinite(next.v));
  }
  return bad;
}

void FastEngine::Step() {
  const Scenario& s = scenario_;
  for (size_t m = 0; m < s.malicious.size(); ++m)
    omitting_[s.malicious[m].agent] = s.malicious[m].OmitsAt(k_);
  present_now_ = nullptr;
  if (!present_.empty()) {
    const Digraph* now = &GraphAt(s, k_);
    for (size_t p = 0; p < present_.size(); ++p) {
      if (&s.edge_sets[p].graph == now) present_now_ = &present_[p];
    }
  }
  const int64_t row_now = RingIndex(k_);
  for (size_t d = 0; d < row_of_delay_.size(); ++d) {
    row_of_delay_[d] = ring_.data() + RingIndex(k_ - static_cast<int64_t>(d)) * n_;
  }
  // x-hat[k+1] overwrites the slot of x-hat[k-tau-1], which no step reads.
  double* x_next = ring_.data() + RingIndex(k_ + 1) * n_;
  const int lanes = group_lanes_;
  const int groups = (n_ + lanes - 1) / lanes;
  const int vector_groups = static_cast<int>(vector_group_.size());
  int bad = 0;
  // A group of `lanes` agents per iteration (one agent on the scalar path).
  // num_threads: never more threads than scratch buffers, even if the caller
  // raised the OpenMP thread count after construction. One flag per thread
  // rather than a throw inside the loop: exceptions may not leave an OpenMP
  // region.
#pragma omp parallel for schedule(static) reduction(|                                    \
                                                    : bad) if (n_ >= kParallelThreshold) \
    num_threads(static_cast <int>(scratch_.size()))
  for (int b = 0; b < groups; ++b) {
    const int thread = omp_get_thread_num();
    const int i0 = b * lanes;
    if (b < vector_groups && vector_group_[b]) {
      bad |= StepGroup(i0, thread, row_now, x_next);
      continue;
    }
    for (int i = i0; i < std::min(i0 + lanes, n_); ++i) {
      if (i + kPrefetchAgents < n_) PrefetchSamples(i + kPrefetchAgents, row_now);
      bad |= StepAgent(i, thread, row_now, x_next);
    }
  }
  if (bad) ThrowOverflow();
  ++k_;
}

void FastEngine::ThrowOverflow() const {
  const double* x_next = ring_.data() + RingIndex(k_ + 1) * n_;
  for (int i = 0; i < n_; ++i) {
    if (!std::isfinite(x_next[i]) || !std::isfinite(velocity_[i])) {
      throw std::overflow_error(
          fmt::format("fast engine: the state of {} agent {} at k = {} is not a finite double (x = "
                      "{}, v = {}); "
                      "values this large need the exact engine (--engine exact)",
                      malicious_index_[i] >= 0 ? "malicious" : "normal", i + 1, k_ + 1, x_next[i],
                      velocity_[i]));
    }
  }
}

}  // namespace dpmsr
