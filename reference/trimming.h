// Step 2 of DP-MSR (Section `dp-msr`), the rule both engines follow.
//
// Given the relative positions r_j = x_j - x_i of the neighbours a normal
// agent received, in ascending order of agent number, and the number t of
// values to trim on each side (f, or f - m_i under omissive faults):
//   among the values >= 0 drop the t largest (all of them if fewer than t);
//   among the values <= 0 drop the t smallest (all of them if fewer than t).
// Between equal values the neighbour with the smaller number (earlier in the
// list) goes first. The two rules are applied independently to the same
// list, so a zero value may be selected by both; it is then dropped once and
// no further neighbour is dropped in its place.
#ifndef DPMSR_REFERENCE_TRIMMING_H_
#define DPMSR_REFERENCE_TRIMMING_H_

#include <algorithm>
#include <numeric>
#include <span>
#include <stdexcept>
#include <vector>

namespace dpmsr {

// Returns ignored[q] == true for the entries dropped by step 2. Requires
// trim_each_side >= 0. Value needs only <, == and comparison with Value(0).
template <typename Value>
std::vector<bool> IgnoredByDpMsr(std::span<const Value> relative, int trim_each_side) {
  if (trim_each_side < 0) throw std::invalid_argument("trim_each_side must be >= 0");
  const Value zero(0);
  std::vector<bool> ignored(relative.size(), false);
  std::vector<size_t> upper, lower;
  for (size_t q = 0; q < relative.size(); ++q) {
    if (!(relative[q] < zero)) upper.push_back(q);  // r >= 0
    if (!(zero < relative[q])) lower.push_back(q);  // r <= 0
  }
  // Largest first; equal values keep ascending agent order (stable sort).
  std::stable_sort(upper.begin(), upper.end(),
                   [&](size_t a, size_t b) { return relative[b] < relative[a]; });
  std::stable_sort(lower.begin(), lower.end(),
                   [&](size_t a, size_t b) { return relative[a] < relative[b]; });
  const size_t t = static_cast<size_t>(trim_each_side);
  for (size_t q = 0; q < std::min(t, upper.size()); ++q) ignored[upper[q]] = true;
  for (size_t q = 0; q < std::min(t, lower.size()); ++q) ignored[lower[q]] = true;
  return ignored;
}

}  // namespace dpmsr

#endif  // DPMSR_REFERENCE_TRIMMING_H_
