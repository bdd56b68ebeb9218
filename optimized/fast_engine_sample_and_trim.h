// Steps 1-2 of DP-MSR on the fast engine's scalar path: for one normal
// agent at an update time, gather the received values (delays, omissions,
// G0[k]), mark the ignored ones by the trimming kernel
// (optimized/trimming_kernel.h) and form the held sums of the control law
// under the weight policy, recording each in-edge's status. Private to the
// step (optimized/fast_engine_step.cc includes it, and only it): every
// function here is forced inline into the step loop, which needs their
// definitions in its translation unit.
#ifndef DPMSR_OPTIMIZED_FAST_ENGINE_SAMPLE_AND_TRIM_H_
#define DPMSR_OPTIMIZED_FAST_ENGINE_SAMPLE_AND_TRIM_H_

#include <algorithm>
#include <cstdint>
#include <span>

#include "optimized/fast_engine.h"
#include "optimized/trimming_kernel.h"

namespace dpmsr {

// The arrays the stages of a sample-and-trim share, as local pointers (see
// SampleAndTrim).
struct FastEngine::SampleArrays {
  Scratch* scratch;
  double* value;    // the received values, in list order
  int* slot;        // their CSR slots
  uint8_t* drop;    // the trimming decision per received value
  uint8_t* status;  // status_
};

// What Gather passes on: how many values were received (value[] and
// slot[]), how many neighbours omitted, how many are present in G0[k].
struct FastEngine::Gathered {
  int received = 0;
  int missed = 0;
  int degree_now = 0;
};

// What MarkAndSum passes on. decided: `kept` (the number of kept values),
// `sum` (theirs, in list order) and the statuses of the received slots are
// the decision's; otherwise only drop[] is.
struct FastEngine::Marked {
  int kept = 0;
  double sum = 0;
  bool decided = false;
};

// The held part of u_i: sum_kept a_ij x-hat_j[t_j] and sum_kept a_ij.
struct FastEngine::HeldSums {
  double sum = 0;
  double weight = 0;
};

// Gather (step 1): for each in-neighbour j of agent i in list order, at the
// update time k = k_, its slot gets kAbsent if the edge is not in G0[k],
// else kMissed if j omits now, else x-hat_j[k - tau_ij[k]] is appended to
// value[] and the slot to slot[]. Received slots' statuses are left to
// MarkAndSum and Weights.
[[gnu::always_inline]] inline FastEngine::Gathered FastEngine::Gather(int i, int64_t row_now,
                                                                      const SampleArrays& a) const {
  double* const value = a.value;
  int* const slot = a.slot;
  uint8_t* const status = a.status;
  const double* const ring = ring_.data();
  const uint8_t* const present = present_now_ ? present_now_->data() : nullptr;
  const uint8_t* const omitting = any_omissions_ ? omitting_.data() : nullptr;
  const uint8_t* const edge_delay = edge_delay_.empty() ? nullptr : edge_delay_.data();
  const double* const* const rows = row_of_delay_.data();
  const int64_t n = n_;

  const Digraph& g = scenario_.graph;
  const auto neighbours = g.in_neighbours(i);
  const int* const nb = neighbours.data();
  const int d = static_cast<int>(neighbours.size());
  // CSR: agent i's in-neighbours are the contiguous slots [first, first + d)
  // of the graph's edge arrays, so per-edge state is one flat array.
  const int first = static_cast<int>(nb - g.in_neighbours(0).data());
  int received = 0, missed = 0, degree_now = 0;
  if (!present && !omitting && !edge_delay) {
    // The common case (the whole of synchronous DP-MSR on a fixed graph):
    // every neighbour is received, at time k. A loop with nothing but the
    // gather lets the loads of all neighbours be in flight together.
    const double* const x_now = ring + row_now * n;
    for (int q = 0; q < d; ++q) {
      value[q] = x_now[nb[q]];
      slot[q] = first + q;
    }
    received = degree_now = d;
  }
  for (int q = received; q < d; ++q) {
    const int e = first + q;
    const int j = nb[q];
    if (present && !present[e]) {
      status[e] = kAbsent;
      continue;
    }
    ++degree_now;
    if (omitting && omitting[j]) {
      status[e] = kMissed;
      ++missed;
      continue;
    }
    // Ring rows from the step's table row_of_delay_ rather than a modulo
    // per edge (integer division would cost more than the whole gather);
    // escaped delays through DelayAt.
    const int byte = edge_delay ? edge_delay[e] : 0;
    const double* const row = byte != kDelayEscape ? rows[byte] : RowAt(e);
    value[received] = row[j];
    slot[received] = e;
    ++received;
  }
  return {received, missed, degree_now};
}

// Mark and sum (step 2): the trimming kernel's decision on the received
// values for the agent at `own`, `trim` drops per side, into drop[]. On the
// kernel's threshold path (trims up to fast::kMaxThresholdTrim) the same
// pass stores each received
// slot's status and forms the kept count and the masked sum of the kept
// values; Marked::decided says whether those are the decision's.
[[gnu::always_inline]] inline FastEngine::Marked FastEngine::MarkAndSum(
    double own, int trim, int received, const SampleArrays& a) const {
  // kKept = 0 and kIgnored = 1, so a drop flag is the status.
  static_assert(kKept == 0 && kIgnored == 1);
  const double* const v = a.value;
  const int* const slot = a.slot;
  uint8_t* const status = a.status;
  int kept = 0;
  double sum = 0;
  const bool decided = fast::MarkIgnoredByDpMsr(
      std::span<const double>(v, received), own, trim, a.drop,
      {a.scratch->upper.data(), a.scratch->lower.data()}, [&](int q, uint8_t dropped) {
        status[slot[q]] = dropped;
        kept += 1 - dropped;
        sum += fast::Masked(v[q], dropped);
      });
  return {kept, sum, decided};
}

// Weights: the held sums from the decision under the scenario's weight
// policy: explicit a_ij, or the uniform 1/(1 + m) with m the number of kept
// (kKept) or present (kDegree) neighbours. Stores the received slots'
// statuses from drop[] where MarkAndSum's are not the decision's, and with
// explicit weights (whose sums MarkAndSum does not form).
[[gnu::always_inline]] inline FastEngine::HeldSums FastEngine::Weights(
    const Gathered& gathered, const Marked& marked, const SampleArrays& a) const {
  const double* const v = a.value;
  const int* const slot = a.slot;
  const uint8_t* const drop = a.drop;
  uint8_t* const status = a.status;
  const int received = gathered.received;
  if (scenario_.weights == WeightPolicy::kExplicit) {
    double sum = 0, weight_sum = 0;
    const double* const weight = edge_weight_.data();
    for (int q = 0; q < received; ++q) {
      status[slot[q]] = drop[q];
      if (drop[q]) continue;
      sum += weight[slot[q]] * v[q];
      weight_sum += weight[slot[q]];
    }
    return {sum, weight_sum};
  }
  int kept = marked.kept;
  double sum = marked.sum;
  if (!marked.decided) {
    kept = 0;
    sum = 0;
    for (int q = 0; q < received; ++q) {
      status[slot[q]] = drop[q];
      kept += 1 - drop[q];
      sum += fast::Masked(v[q], drop[q]);
    }
  }
  // 1/(1 + m) from a table made once: a division per agent is slower than
  // the rest of the arithmetic, and the table holds the same correctly
  // rounded quotients.
  const double w =
      inverse_[1 + (scenario_.weights == WeightPolicy::kKept ? kept : gathered.degree_now)];
  return {sum * w, kept * w};
}

// Steps 1-2 of (asynchronous) DP-MSR for normal agent i at an update time
// k, as ExactEngine::SampleAndTrim, plus the held sums of the control law,
// in three stages: Gather (step 1), MarkAndSum (step 2, by the trimming
// kernel, optimized/trimming_kernel.h) and Weights.
//
// Every array is read through a local pointer (SampleArrays): the per-edge
// status and the drop flags are bytes, and a store through a byte pointer
// may alias anything, so member vectors would be reloaded after every such
// store.
//
// Forced inline into Step()'s loop, as are its stages and the kernel (the
// compiler keeps it out of line): the call's per-agent setup (a dozen member
// and scenario loads) can then be hoisted and the held sums forwarded to the
// state update; measured about 8% less time per agent-step at n = 10^5 and
// 10^6.
[[gnu::always_inline]] inline void FastEngine::SampleAndTrim(int i, int thread, int64_t row_now) {
  Scratch& sc = scratch_[thread];
  const SampleArrays a = {&sc, sc.value.data(), sc.slot.data(), sc.drop.data(), status_.data()};
  const double own = ring_[row_now * n_ + i];
  const Gathered gathered = Gather(i, row_now, a);
  missed_[i] = gathered.missed;
  // The sampling times need no per-edge store: used() recomputes them from
  // the update time and the delays.
  if (!synchronous_) last_update_[i] = k_;
  const Scenario& s = scenario_;
  const int trim = s.algorithm == Algorithm::kDpMsr ? std::max(0, s.f - gathered.missed) : 0;
  const Marked marked = MarkAndSum(own, trim, gathered.received, a);
  const HeldSums held = Weights(gathered, marked, a);
  held_sum_[i] = held.sum;
  held_weight_[i] = held.weight;
}

}  // namespace dpmsr

#endif  // DPMSR_OPTIMIZED_FAST_ENGINE_SAMPLE_AND_TRIM_H_
