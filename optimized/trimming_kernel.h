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
// Trims of 0, 1 and 2 (every f <= 2, the case that matters in practice) are
// decided by two thresholds, in O(d) with no data-dependent branch (on random
// data a selection algorithm's branches mispredict about half the time; the
// rank counting this replaced cost O(d^2)). Larger trims use selection
// (std::nth_element, linear time), not sorting.
//
// Every function is forced inline: the engine calls the kernel from the body
// of its OpenMP step loop, where a call would keep the per-agent setup and
// the sums from being hoisted and forwarded.
#ifndef DPMSR_OPTIMIZED_TRIMMING_KERNEL_H_
#define DPMSR_OPTIMIZED_TRIMMING_KERNEL_H_

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include "model/debug_check.h"

namespace dpmsr::fast {

// Trims up to this many values per side are decided by thresholds.
inline constexpr int kMaxThresholdTrim = 2;

// Index scratch for trims above kMaxThresholdTrim: room for one index per
// value in each array.
struct TrimScratch {
  int* upper = nullptr;
  int* lower = nullptr;
};

// The thresholds of a trim of 0, 1 or 2. The t-th value of a side (in its
// order) is its threshold: the side drops every entry beyond it (larger,
// resp. smaller) and as many entries equal to it as the t drops leave, in
// list order (the tie rule: smaller agent number first). With trim 0 the
// thresholds are infinite and, values being finite, nothing is at or beyond
// them.
struct TrimThresholds {
  double upper = std::numeric_limits<double>::infinity();
  double lower = -std::numeric_limits<double>::infinity();
  // The drops left for entries equal to `upper`, resp. `lower`.
  int upper_ties = 0;
  int lower_ties = 0;
};

// The thresholds of trim 0..kMaxThresholdTrim for the agent at `own` over
// v[0, n).
[[gnu::always_inline]] inline TrimThresholds TrimThresholdsOf(const double* v, int n, double own,
                                                              int trim) {
  DPMSR_DCHECK(trim >= 0 && trim <= kMaxThresholdTrim);
  TrimThresholds thresholds;
  if (trim == 0) return thresholds;
  // The two largest of the values >= x_i and the two smallest of those
  // <= x_i, with multiplicity, by min/max. x_i itself is the sentinel (each
  // side is padded with x_i twice): a side with fewer than t entries then
  // has threshold x_i, and every entry of the side is >= (resp. <=) x_i, so
  // all of them go, as the rule says.
  double up1 = own, up2 = own, lo1 = own, lo2 = own;
  for (int q = 0; q < n; ++q) {
    const double w = std::max(v[q], own);
    up2 = std::max(up2, std::min(up1, w));
    up1 = std::max(up1, w);
    const double z = std::min(v[q], own);
    lo2 = std::min(lo2, std::max(lo1, z));
    lo1 = std::min(lo1, z);
  }
  // With t = 2 one entry is beyond the threshold iff the two largest
  // differ. The thresholds are >= x_i (resp. <= x_i), so an entry beyond or
  // at a threshold is on that side.
#if defined(DPMSR_MUTANT_FAST_THRESHOLD_OFF_BY_ONE)
  thresholds.upper = up2;
#else
  thresholds.upper = trim == 1 ? up1 : up2;
#endif
  thresholds.lower = trim == 1 ? lo1 : lo2;
  thresholds.upper_ties = trim - (trim == 2 && up1 > up2);
  thresholds.lower_ties = trim - (trim == 2 && lo1 < lo2);
  return thresholds;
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
