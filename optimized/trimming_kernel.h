// The double engine's trimming kernel: step 2 of DP-MSR, the rule of
// reference/trimming.h, on the sampled positions of one agent.
//
// The relative value x_j - x_i is >= 0 exactly when x_j >= x_i, and relative
// values order as the positions do, so the kernel compares the sampled
// positions with each other and with the agent's own position x_i: no
// subtraction, hence no rounding in any trimming decision. The rule drops the
// first `trim` entries of the upper side (values >= x_i) in the strict total
// order "larger value first, then smaller list position (= agent number)",
// and the first `trim` entries of the lower side (values <= x_i) in the order
// "smaller value first, then smaller list position"; an entry equal to x_i
// that both select is dropped once.
//
// Trims up to kMaxThresholdTrim = 8 are decided by two thresholds, in O(t d)
// with no data-dependent branch (on random data a selection algorithm's
// branches mispredict about half the time; the rank counting this replaced
// cost O(d^2)). Larger trims use selection (std::nth_element, linear time),
// not sorting.
//
// The group kernel (TrimGroup) runs the same rule on a group of agents with
// equal in-degree whose values are stored transposed, a lane per agent; it
// has a scalar variant here (TrimGroupScalar) and a vector variant per
// Highway target (optimized/trimming_kernel_simd.cc) with one signature, so
// one test harness checks both (tests/optimized/trimming_kernel_test.cc).
//
// Every function is forced inline: the engine calls the kernel from the body
// of its OpenMP step loop, where a call would keep the per-agent setup and
// the sums from being hoisted and forwarded.
#ifndef DPMSR_OPTIMIZED_TRIMMING_KERNEL_H_
#define DPMSR_OPTIMIZED_TRIMMING_KERNEL_H_

#include <algorithm>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include "model/debug_check.h"

namespace dpmsr::fast {

// Trims up to this many values per side are decided by thresholds (the
// insertion network below keeps t values per side, so its cost grows with t;
// at t = 8 it still beats selection on the in-degrees the engine meets).
inline constexpr int kMaxThresholdTrim = 8;

// Index scratch for trims above kMaxThresholdTrim: room for one index per
// value in each array.
struct TrimScratch {
  int* upper = nullptr;
  int* lower = nullptr;
};

// The thresholds of a trim of 0..kMaxThresholdTrim. The t-th value of a side
// (in its order) is its threshold: the side drops every entry beyond it
// (larger, resp. smaller) and as many entries equal to it as the t drops
// leave, in list order (the tie rule: smaller agent number first). With
// trim 0 the thresholds are infinite and, values being finite, nothing is at
// or beyond them.
struct TrimThresholds {
  double upper = std::numeric_limits<double>::infinity();
  double lower = -std::numeric_limits<double>::infinity();
  // The drops left for entries equal to `upper`, resp. `lower`.
  int upper_ties = 0;
  int lower_ties = 0;
};

// The thresholds of a trim of kTrim (1..kMaxThresholdTrim) for the agent at
// `own` over v[0, n). An insertion network keeps the kTrim largest of the
// values >= x_i (up[0] >= up[1] >= ...) and the kTrim smallest of those
// <= x_i, with multiplicity, by min/max only: each value enters at the top
// and sinks, the larger of each pair staying. x_i itself is the sentinel
// (each side is padded with x_i): a side with fewer than t entries then has
// threshold x_i, and every entry of the side is >= (resp. <=) x_i, so all of
// them go, as the rule says. The network is the one the vector kernel runs
// lane-wise; a threshold's sign of zero may differ between the two (min/max
// of +0 and -0), which no comparison sees.
template <int kTrim>
[[gnu::always_inline]] inline TrimThresholds TrimThresholdsOfFixed(const double* v, int n,
                                                                   double own) {
  static_assert(kTrim >= 1 && kTrim <= kMaxThresholdTrim);
  constexpr int kUpperKept = kTrim;
  double up[kUpperKept], lo[kTrim];
  for (double& u : up) u = own;
  for (double& l : lo) l = own;
  for (int q = 0; q < n; ++q) {
    double w = std::max(v[q], own);
    for (int s = 0; s < kUpperKept; ++s) {
      const double larger = std::max(up[s], w);
      w = std::min(up[s], w);
      up[s] = larger;
    }
    double z = std::min(v[q], own);
    for (int s = 0; s < kTrim; ++s) {
      const double smaller = std::min(lo[s], z);
      z = std::max(lo[s], z);
      lo[s] = smaller;
    }
  }
  // The entries beyond a threshold (strictly) are among the t - 1 kept
  // before it; the thresholds are >= x_i (resp. <= x_i), so an entry beyond
  // or at a threshold is on that side.
  TrimThresholds thresholds;
  thresholds.upper = up[kUpperKept - 1];
  thresholds.lower = lo[kTrim - 1];
  thresholds.upper_ties = kTrim;
  thresholds.lower_ties = kTrim;
  for (int s = 0; s < kTrim - 1; ++s) {
    thresholds.upper_ties -= up[s] > thresholds.upper;
    thresholds.lower_ties -= lo[s] < thresholds.lower;
  }
  return thresholds;
}

// The thresholds of trim 0..kMaxThresholdTrim: TrimThresholdsOfFixed with
// the trim as a compile-time constant, so that the network's stages unroll
// into registers.
[[gnu::always_inline]] inline TrimThresholds TrimThresholdsOf(const double* v, int n, double own,
                                                              int trim) {
  DPMSR_DCHECK(trim >= 0 && trim <= kMaxThresholdTrim);
  switch (trim) {
    case 1:
      return TrimThresholdsOfFixed<1>(v, n, own);
    case 2:
      return TrimThresholdsOfFixed<2>(v, n, own);
    case 3:
      return TrimThresholdsOfFixed<3>(v, n, own);
    case 4:
      return TrimThresholdsOfFixed<4>(v, n, own);
    case 5:
      return TrimThresholdsOfFixed<5>(v, n, own);
    case 6:
      return TrimThresholdsOfFixed<6>(v, n, own);
    case 7:
      return TrimThresholdsOfFixed<7>(v, n, own);
    case 8:
      return TrimThresholdsOfFixed<8>(v, n, own);
    default:
      return {};
  }
}

// One pass over v[0, n): drop[q] = 1 for every entry at or beyond a
// threshold, else 0, and on_mark(q, drop[q]) for each entry, in list order.
// Returns whether these marks are the rule's decision, i.e. no side marked
// more than `trim` entries. The two rules are independent, so an entry equal
// to x_i that both select is marked once and nobody in its place.
template <typename OnMark>
[[gnu::always_inline]] inline bool MarkAtOrBeyond(const double* v, int n, TrimThresholds thresholds,
                                                  int trim, uint8_t* drop, OnMark& on_mark) {
  const double upper = thresholds.upper, lower = thresholds.lower;
  // Bitwise | on 0/1 integers rather than ||, which becomes a branch.
  int up_marked = 0, lo_marked = 0;
  for (int q = 0; q < n; ++q) {
    const int up = v[q] >= upper, lo = v[q] <= lower;
    const uint8_t dropped = static_cast<uint8_t>(up | lo);
    drop[q] = dropped;
    on_mark(q, dropped);
    up_marked += up;
    lo_marked += lo;
  }
  // A side with t or more entries marks at least t, exactly t unless more
  // entries sit at its threshold than drops are left (equal positions); a
  // smaller side marks all of its fewer than t. So more than t marks mean
  // that only the first tied entries in list order go. Rare on continuous
  // data, so the caller's branch on the result is predictable there.
  return up_marked <= trim && lo_marked <= trim;
}

// The tie pass, after MarkAtOrBeyond returned false: drop[q] for every
// entry of v[0, n), where of the entries equal to a threshold only the first
// upper_ties (resp. lower_ties) in list order go.
[[gnu::always_inline]] inline void DropFirstTies(const double* v, int n, TrimThresholds thresholds,
                                                 uint8_t* drop) {
  const double upper = thresholds.upper, lower = thresholds.lower;
  int up_ties = thresholds.upper_ties, lo_ties = thresholds.lower_ties;
  for (int q = 0; q < n; ++q) {
    const int up_tie = v[q] == upper, lo_tie = v[q] == lower;
    const int up = (v[q] > upper) | (up_tie & (up_ties > 0));
    const int lo = (v[q] < lower) | (lo_tie & (lo_ties > 0));
    up_ties -= up_tie;
    lo_ties -= lo_tie;
    drop[q] = static_cast<uint8_t>(up | lo);
  }
}

// Trims above kMaxThresholdTrim: drop[q] for every entry of v[0, n).
// nth_element partitions the first `trim` entries of each side's order in
// front of that side's index list.
[[gnu::always_inline]] inline void DropBySelection(const double* v, int n, double own, int trim,
                                                   uint8_t* drop, TrimScratch scratch) {
  int* const upper = scratch.upper;
  int* const lower = scratch.lower;
  int n_upper = 0, n_lower = 0;
  for (int q = 0; q < n; ++q) {
    drop[q] = 0;
    if (v[q] >= own) upper[n_upper++] = q;
    if (v[q] <= own) lower[n_lower++] = q;
  }
  auto mark = [&](int* idx, int count, auto before) {
    if (count > trim) std::nth_element(idx, idx + trim, idx + count, before);
    for (int q = 0; q < std::min(trim, count); ++q) drop[idx[q]] = 1;
  };
  mark(upper, n_upper, [v](int a, int b) { return v[a] > v[b] || (v[a] == v[b] && a < b); });
  mark(lower, n_lower, [v](int a, int b) { return v[a] < v[b] || (v[a] == v[b] && a < b); });
}

// The kernel. Stores in drop[q] (1: dropped, 0: kept) the decision of step 2
// for the agent at `own` on the received values, trimming `trim` per side;
// drop and both scratch arrays hold at least values.size() entries. Every
// value is finite (the engine's invariant). Trims up to kMaxThresholdTrim
// make one marking pass that calls on_mark(q, mark) for each entry in list
// order, so that the caller can fold its own per-entry work (statuses, sums)
// into that pass. Returns true when those marks were the decision; false
// when they were not (ties beyond the drops left) or no marking pass ran
// (larger trims): the decision is then only in drop.
template <typename OnMark>
[[gnu::always_inline]] inline bool MarkIgnoredByDpMsr(std::span<const double> values, double own,
                                                      int trim, uint8_t* drop, TrimScratch scratch,
                                                      OnMark&& on_mark) {
  DPMSR_DCHECK(trim >= 0);
  for (const double value : values) DPMSR_DCHECK(std::isfinite(value));
  const double* const v = values.data();
  const int n = static_cast<int>(values.size());
  if (trim > kMaxThresholdTrim) {
    DropBySelection(v, n, own, trim, drop, scratch);
    return false;
  }
  const TrimThresholds thresholds = TrimThresholdsOf(v, n, own, trim);
  if (MarkAtOrBeyond(v, n, thresholds, trim, drop, on_mark)) return true;
  DropFirstTies(v, n, thresholds, drop);
  return false;
}

// x, or +0 if dropped (dropped is 0 or 1). Kept values are summed in list
// order through this mask instead of a branch on the drop flag (which is
// random on random data): dropped - 1 is all ones for a kept value and 0 for
// a dropped one, and adding +0 leaves a sum unchanged (sums start at +0 and
// so are never -0). The compiler turns `dropped ? 0.0 : x` into a branch.
// The vector kernel adds the same +0 (IfThenZeroElse), so its sums are
// bit-identical.
[[gnu::always_inline]] inline double Masked(double x, uint8_t dropped) {
  return std::bit_cast<double>(std::bit_cast<uint64_t>(x) & (uint64_t{dropped} - 1));
}

// A group of `lanes` agents with the same number of received values, a lane
// per agent, for the group kernels: the scalar TrimGroupScalar below and the
// vector variant of each Highway target (optimized/kernel_path.h), which
// have this one signature and the same contract:
//   for each lane l, drop[l * received + q] (1: dropped, 0: kept; lane-major,
//   so that for agents with contiguous CSR slots it is their statuses'
//   order) is step 2's decision for the agent at own[l] on its received
//   values value[q * lanes + l] (transposed: one vector per q),
//   q = 0..received-1 in list order, trimming `trim`
//   per side; kept[l] is the number of kept values and sum[l] their sum
//   formed as sum += Masked(value, drop) in list order from +0 (so that it
//   is bit-identical to the scalar engine's).
// With `active` given, only the lanes with active[l] != 0 are owed these
// results (the others' outputs are unspecified). Every value is finite.
// lane_value and the TrimScratch arrays hold at least `received` entries
// (one lane in list order, for the scalar tie pass and for selection).
struct TrimGroup {
  int lanes = 0;
  int received = 0;
  int trim = 0;
  const double* value = nullptr;
  const double* own = nullptr;
  uint8_t* drop = nullptr;
  int* kept = nullptr;
  double* sum = nullptr;
  double* lane_value = nullptr;
  TrimScratch scratch;
  const uint8_t* active = nullptr;
};
using TrimGroupKernel = void (*)(const TrimGroup& group);

// The scalar kernel on lane l of a group: its values copied out in list
// order, the decision, kept count and sum written back. The vector kernels
// call it for lanes with ties beyond the drops left and for trims above
// kMaxThresholdTrim.
inline void TrimLaneScalar(const TrimGroup& g, int l) {
  const int lanes = g.lanes, d = g.received;
  double* const v = g.lane_value;
  for (int q = 0; q < d; ++q) v[q] = g.value[q * lanes + l];
  // The marking pass's callback has nothing to do: the sum is formed from
  // drop[] afterwards, in the same order.
  uint8_t* const drop = g.drop + static_cast<size_t>(l) * d;
  MarkIgnoredByDpMsr(std::span<const double>(v, d), g.own[l], g.trim, drop, g.scratch,
                     [](int, uint8_t) {});
  int kept = 0;
  double sum = 0;
  for (int q = 0; q < d; ++q) {
    kept += 1 - drop[q];
    sum += Masked(v[q], drop[q]);
  }
  g.kept[l] = kept;
  g.sum[l] = sum;
}

// The scalar (naive) variant of the group kernel: the scalar kernel lane by
// lane, active lanes only.
inline void TrimGroupScalar(const TrimGroup& g) {
  for (int l = 0; l < g.lanes; ++l) {
    if (!g.active || g.active[l]) TrimLaneScalar(g, l);
  }
}

// The kernel with reference/trimming.h's signature, on relative values
// r_j = x_j - x_i (own = 0): ignored[q] == true for the entries dropped by
// step 2. Requires trim_each_side >= 0 (throws std::invalid_argument) and
// finite values.
template <std::same_as<double> Value>
std::vector<bool> IgnoredByDpMsr(std::span<const Value> relative, int trim_each_side) {
  if (trim_each_side < 0) throw std::invalid_argument("trim_each_side must be >= 0");
  std::vector<uint8_t> drop(relative.size());
  std::vector<int> upper(relative.size()), lower(relative.size());
  MarkIgnoredByDpMsr(relative, 0.0, trim_each_side, drop.data(), {upper.data(), lower.data()},
                     [](int, uint8_t) {});
  return std::vector<bool>(drop.begin(), drop.end());
}

}  // namespace dpmsr::fast

#endif  // DPMSR_OPTIMIZED_TRIMMING_KERNEL_H_
