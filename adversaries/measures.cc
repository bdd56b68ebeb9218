#include "adversaries/measures.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace dpmsr {

ConsensusWatch::ConsensusWatch(const ExactEngine& engine, Interval safe, int window)
    : safe_(std::move(safe)),
      speed_factor_(SpeedBoundFactor(engine.scenario())),
      c_(std::max(speed_factor_, Rational(1))),
      extremes_(window) {
  for (int w = 0; w < window; ++w) extremes_.Push(NormalPositions(engine));
}

std::string ConsensusWatch::Observe(const ExactEngine& e) {
  const Scenario& s = e.scenario();
  for (int i = 0; i < s.num_agents(); ++i) {
    if (!s.IsMalicious(i) && !safe_.Contains(e.position_hat(i, e.k()))) {
      return fmt::format("agent {} leaves the safety interval at k = {}", i + 1, e.k());
    }
  }
  extremes_.Push(NormalPositions(e));
  if (e.k() >= 2 && (extremes_.upper() > upper_ || extremes_.lower() < lower_)) {
    return fmt::format("x-bar or x-under moves outward at k = {}", e.k());
  }
  upper_ = extremes_.upper();
  lower_ = extremes_.lower();
  if (MaxNormalSpeed(e) > speed_factor_ * extremes_.V()) {
    return fmt::format("a speed exceeds the speed bound at k = {}", e.k());
  }
  if (e.k() == 1) eps_ = extremes_.V() / 64;
  agreed_ = e.k() >= 1 && c_ * extremes_.V() <= eps_;
  return "";
}

Rational BetaLowerBound(const Scenario& s) {
  if (s.weights == WeightPolicy::kExplicit) {
    throw std::invalid_argument("BetaLowerBound: needs the kept or the degree weight policy");
  }
  const Rational half_t2 = s.T * s.T / 2;
  int max_degree = 0;
  for (int i = 0; i < s.num_agents(); ++i) max_degree = std::max(max_degree, s.graph.in_degree(i));
  std::optional<Rational> beta;
  auto consider = [&](const Rational& entry) {
    if (entry != 0 && (!beta || entry < *beta)) beta = entry;
  };
  // sum_j a_ij for q neighbours weighted 1/(1 + w), w = q (kept) or the
  // in-degree d >= q (degree policy): every q <= w <= max_degree.
  for (int w = 0; w <= max_degree; ++w) {
    for (int q = 0; q <= w; ++q) {
      const Rational sum(q, w + 1);
      if (q > 0) consider(half_t2 * Rational(1, w + 1));
      consider(2 - s.alpha * s.T - half_t2 * sum);
      consider(s.alpha * s.T - 1 - half_t2 * sum);
    }
  }
  return *beta;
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

Rational SpeedBoundFactor(const Scenario& s) {
  const Rational alpha_t = s.alpha * s.T;
  if (alpha_t >= 2) {
    throw std::invalid_argument(
        fmt::format("SpeedBoundFactor: needs alpha T < 2, got {}", FormatExact(alpha_t)));
  }
  const Rational damping = alpha_t > 1 ? Rational(alpha_t - 1) : Rational(1 - alpha_t);
  return (2 * damping + s.T * s.T) / (s.T * (2 - alpha_t));
}

}  // namespace dpmsr
