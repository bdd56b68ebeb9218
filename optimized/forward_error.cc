#include "optimized/forward_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dpmsr {
namespace {

// Relative slack for evaluating the bound itself in double.
constexpr double kSlack = 1 + 0x1p-40;

Rational Abs(const Rational& r) { return r < 0 ? Rational(-r) : r; }

// An upper bound in double of a nonnegative rational.
double Up(const Rational& r) { return ToDouble(r) * kSlack + 0x1p-1074; }

// |computed - exact|, exactly, for a finite double or long double.
template <typename Float>
Rational ErrorOf(Float computed, const Rational& exact) {
  return Abs(FromFloat(computed) - exact);
}

// Chooses c in the feasible set described in forward_error.h, exactly: the
// unconstrained maximiser sqrt(a/T) of the slack alpha T - h - a/c - c T,
// clamped to [lo, hi], else lo, hi or their midpoint.
Rational ChooseC(const Rational& T, const Rational& alpha) {
  const Rational h = T * T / 2;
  const Rational a = T - alpha * h;
  const Rational b = 1 - alpha * T;
  if (a <= 0 || h >= 1)
    throw std::invalid_argument("forward error bound: eqn:alpha_T does not hold");
  const Rational lo = a / (1 - h);
  const bool bounded = b < 0;
  const Rational hi = bounded ? Rational(a / -b) : Rational(lo * 4);
  auto feasible = [&](const Rational& c) {
    return c >= lo && (!bounded || c <= hi) && 1 - b - h - a / c - c * T >= 0;
  };
  Rational best = FromDouble(std::sqrt(ToDouble(a) / ToDouble(T)));
  best = std::clamp(best, lo, hi);
  for (const Rational& c : {best, lo, hi, Rational((lo + hi) / 2)}) {
    if (feasible(c)) return c;
  }
  throw std::invalid_argument(
      "forward error bound: no convex coordinates (eqn:alpha_T does not hold)");
}

}  // namespace

template <typename Engine>
BasicForwardErrorBound<Engine>::BasicForwardErrorBound(const Engine& engine)
    : scenario_(engine.scenario()) {
  using Float = EngineNumber<Engine>;
  const double unit_roundoff = std::ldexp(1.0, -std::numeric_limits<Float>::digits);
  const Scenario& s = scenario_;
  if (engine.k() != 0) throw std::invalid_argument("forward error bound: engine must be at k = 0");
  const Rational c = ChooseC(s.T, s.alpha);
  c_ = ToDouble(c);
  int max_degree = 0;
  for (int i = 0; i < s.num_agents(); ++i) max_degree = std::max(max_degree, s.graph.in_degree(i));
  const double K = max_degree + 10;
  gamma_ = K * unit_roundoff / (1 - K * unit_roundoff) * kSlack;

  auto exact_hat = [&](int j, int64_t t) {
    return (t == 0 ? s.x0[j] : s.HistoryPosition(-t, j)) - s.delta[j];
  };
  malicious_error_.assign(s.num_agents(), 0.0);
  for (const MaliciousAgent& a : s.malicious) {
    const int j = a.agent;
    Rational worst = 0;
    for (int64_t t = -s.tau; t <= 0; ++t)
      worst = std::max(worst, ErrorOf(engine.position_hat(j, t), exact_hat(j, t)));
    // The engine's targets are ToFloat(p) - ToFloat(delta), as here.
    for (const Rational& p : a.positions) {
      const Float target = ToFloat<Float>(p) - ToFloat<Float>(s.delta[j]);
      worst = std::max(worst, ErrorOf(target, p - s.delta[j]));
    }
    malicious_error_[j] = Up(worst);
  }
  Rational e0 = 0;
  for (int j = 0; j < s.num_agents(); ++j) {
    if (s.IsMalicious(j)) continue;
    for (int64_t t = -s.tau; t <= 0; ++t)
      e0 = std::max(e0, ErrorOf(engine.position_hat(j, t), exact_hat(j, t)));
    const Rational ex = FromFloat(engine.position_hat(j, 0)) - exact_hat(j, 0);
    const Rational ev = FromFloat(engine.velocity(j)) - s.v0[j];
    e0 = std::max(e0, Abs(Rational(ex + c * ev)));
  }
  error_ = Up(e0);
  abs_x_.resize(s.num_agents());
  abs_v_.resize(s.num_agents());
}

template <typename Engine>
double BasicForwardErrorBound<Engine>::sample_error(int j) const {
  return scenario_.IsMalicious(j) ? malicious_error_[j] : error_;
}

template <typename Engine>
void BasicForwardErrorBound<Engine>::Step(Engine& engine) {
  const Scenario& s = scenario_;
  const int n = s.num_agents();
  const double T = ToDouble(s.T) * kSlack, alpha = ToDouble(s.alpha) * kSlack;
  const double h = T * T / 2 * kSlack;
  for (int i = 0; i < n; ++i) {
    using std::fabs;  // and Boost's for WideFloat
    abs_x_[i] = static_cast<double>(fabs(engine.position_hat(i, engine.k())));
    abs_v_[i] = static_cast<double>(fabs(engine.velocity(i)));
  }
  engine.Step();
  double next = error_;
  for (int i = 0; i < n; ++i) {
    if (s.IsMalicious(i)) continue;
    double read = error_, weighted = 0, weight = 0;
    for (const auto& sample : engine.used(i)) {
      read = std::max(read, malicious_error_[sample.neighbour]);
      using std::fabs;
      weighted += static_cast<double>(sample.weight) * static_cast<double>(fabs(sample.value));
      weight += static_cast<double>(sample.weight);
    }
    const double U = (weighted + weight * abs_x_[i] + alpha * abs_v_[i]) * kSlack;
    const double rho =
        gamma_ * (abs_x_[i] + T * abs_v_[i] + h * U + c_ * (abs_v_[i] + T * U)) * kSlack;
    next = std::max(next, (read + rho) * kSlack);
  }
  error_ = next;
}

template class BasicForwardErrorBound<FastEngine>;
template class BasicForwardErrorBound<NaiveEngine>;
template class BasicForwardErrorBound<LongDoubleEngine>;
template class BasicForwardErrorBound<WideEngine>;

}  // namespace dpmsr
