#include "reference/safety_interval.h"

#include <algorithm>
#include <stdexcept>

namespace dpmsr {
namespace {

// Shared body: positions is the list of normal x-hat values to span.
Interval Widen(const Scenario& s, const std::vector<Rational>& positions) {
  if (positions.empty())
    throw std::invalid_argument("no normal agent: the safety interval is undefined");
  const Rational gain = s.T - s.alpha * s.T * s.T / 2;  // T - alpha T^2 / 2
  Rational lo_shift = 0, hi_shift = 0;                  // min{0, .}, max{0, .}
  for (int i = 0; i < s.num_agents(); ++i) {
    if (s.IsMalicious(i)) continue;
    const Rational step = gain * s.v0[i];
    lo_shift = std::min(lo_shift, step);
    hi_shift = std::max(hi_shift, step);
  }
  const auto [lo, hi] = std::minmax_element(positions.begin(), positions.end());
  return {*lo + lo_shift, *hi + hi_shift};
}

}  // namespace

Interval SafetyInterval(const Scenario& s) {
  std::vector<Rational> positions;
  for (int i = 0; i < s.num_agents(); ++i) {
    if (!s.IsMalicious(i)) positions.push_back(s.x0[i] - s.delta[i]);
  }
  return Widen(s, positions);
}

Interval DelaySafetyInterval(const Scenario& s) {
  std::vector<Rational> positions;
  for (int i = 0; i < s.num_agents(); ++i) {
    if (s.IsMalicious(i)) continue;
    positions.push_back(s.x0[i] - s.delta[i]);
    // Without a history z[0] is x0 repeated: its tau rows add nothing.
    const int64_t rows = s.history.empty() ? 0 : s.tau;
    for (int64_t l = 1; l <= rows; ++l) positions.push_back(s.HistoryPosition(l, i) - s.delta[i]);
  }
  return Widen(s, positions);
}

}  // namespace dpmsr
