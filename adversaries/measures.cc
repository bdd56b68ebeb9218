#include "adversaries/measures.h"

#include <algorithm>
#include <utility>

#include "model/debug_check.h"

namespace dpmsr {

std::vector<Rational> NormalPositions(const ExactEngine& engine) {
  const Scenario& s = engine.scenario();
  std::vector<Rational> out;
  for (int i = 0; i < s.num_agents(); ++i) {
    if (!s.IsMalicious(i)) out.push_back(engine.position_hat(i, engine.k()));
  }
  return out;
}

Rational MaxOf(const std::vector<Rational>& values) {
  DPMSR_DCHECK(!values.empty());
  return *std::max_element(values.begin(), values.end());
}

Rational MinOf(const std::vector<Rational>& values) {
  DPMSR_DCHECK(!values.empty());
  return *std::min_element(values.begin(), values.end());
}

void ExtremesWindow::Push(std::vector<Rational> normal_positions) {
  history_.push_back(std::move(normal_positions));
  if (static_cast<int>(history_.size()) > window_) history_.pop_front();
  upper_ = MaxOf(history_.front());
  lower_ = MinOf(history_.front());
  for (const auto& row : history_) {
    upper_ = std::max(upper_, MaxOf(row));
    lower_ = std::min(lower_, MinOf(row));
  }
}

Rational MaxNormalSpeed(const ExactEngine& engine) {
  const Scenario& s = engine.scenario();
  Rational out = 0;
  for (int i = 0; i < s.num_agents(); ++i) {
    if (s.IsMalicious(i)) continue;
    const Rational v = engine.velocity(i);
    out = std::max(out, v < 0 ? Rational(-v) : v);
  }
  return out;
}

}  // namespace dpmsr
