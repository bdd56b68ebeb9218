#include "adversaries/timing.h"

#include <algorithm>
#include <vector>

#include "adversaries/measures.h"

namespace dpmsr {
namespace {

// The delay d in [0, tau] whose sample x-hat_j[k - d] is the highest (up) or
// lowest (!up); the smallest such delay on ties. Times before 0 are the
// history z[0], which the engine keeps down to -tau.
int64_t ExtremeDelay(const ExactEngine& engine, int j, bool up) {
  const int64_t k = engine.k();
  int64_t best = 0;
  Rational best_value = engine.position_hat(j, k);
  for (int64_t d = 1; d <= engine.scenario().tau; ++d) {
    const Rational value = engine.position_hat(j, k - d);
    if (up ? value > best_value : value < best_value) {
      best = d;
      best_value = value;
    }
  }
  return best;
}

}  // namespace

std::string TimingRuleName(TimingRule rule) {
  switch (rule) {
    case TimingRule::kFresh:
      return "fresh";
    case TimingRule::kHold:
      return "hold";
    case TimingRule::kHigh:
      return "high";
    case TimingRule::kLow:
      return "low";
    case TimingRule::kSplit:
      return "split";
  }
  return "";
}

StepTiming MakeTiming(const ExactEngine& engine, TimingRule rule) {
  const Scenario& s = engine.scenario();
  const int n = s.num_agents();
  const int64_t k = engine.k();
  StepTiming timing{std::vector<bool>(n, true), std::vector<int64_t>(s.graph.num_edges(), 0)};
  if (rule == TimingRule::kFresh) return timing;
  if (rule == TimingRule::kHold) {
    for (int i = 0; i < n; ++i) {
      timing.update[i] = k == 0 || k - engine.oldest_sample(i) > s.tau;
    }
    return timing;
  }
  std::vector<Rational> normal = NormalPositions(engine);
  std::nth_element(normal.begin(), normal.begin() + static_cast<long>((normal.size() - 1) / 2),
                   normal.end());
  const Rational median = normal[(normal.size() - 1) / 2];
  // A neighbour's extreme delays do not depend on who samples it: once per
  // agent, not once per edge (this runs at every look-ahead step).
  std::vector<int64_t> highest(n), lowest(n);
  for (int j = 0; j < n; ++j) {
    highest[j] = ExtremeDelay(engine, j, true);
    lowest[j] = ExtremeDelay(engine, j, false);
  }
  for (int i = 0; i < n; ++i) {
    if (s.IsMalicious(i)) continue;
    const bool up = rule == TimingRule::kHigh ||
                    (rule == TimingRule::kSplit && engine.position_hat(i, k) > median);
    for (int j : s.graph.in_neighbours(i)) {
      timing.delay[s.graph.EdgeIndex(j, i)] = up ? highest[j] : lowest[j];
    }
  }
  return timing;
}

}  // namespace dpmsr
