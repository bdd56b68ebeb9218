#include "optimized/naive_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "model/input_error.h"
#include "model/validation.h"

namespace dpmsr {
namespace {

template <typename Float>
constexpr const char* kFloatName = std::is_same_v<Float, double>        ? "a double"
                                   : std::is_same_v<Float, long double> ? "a long double"
                                                                        : "a 192-bit float";

// std::isfinite, and Boost's for WideFloat (found by argument lookup).
template <typename Float>
bool IsFinite(const Float& x) {
  using std::isfinite;
  return isfinite(x);
}

template <typename Float>
Float Convert(const Rational& value, const std::string& field) {
  const Float out = ToFloat<Float>(value);
  if (!IsFinite(out)) {
    throw InputError(field, fmt::format("{} is beyond the range of {}; the naive engine "
                                        "cannot represent it (use --engine exact)",
                                        FormatSignificant(value, 6), kFloatName<Float>));
  }
  return out;
}

// x - delta, refused when it overflows.
template <typename Float>
Float Hat(const Rational& x, Float delta, const std::string& field) {
  const Float out = Convert<Float>(x, field) - delta;
  if (!IsFinite(out)) {
    throw InputError(field, fmt::format("position minus delta overflows {} (use --engine exact)",
                                        kFloatName<Float>));
  }
  return out;
}

// Step 2 of DP-MSR as reference/trimming.h states it, for the received
// values x-hat_j[t_j] (list order, weights not yet set) of an agent at x-hat_i[k] = own: among
// r_j = x-hat_j[t_j] - own >= 0 drop the t largest, among r_j <= 0 the t
// smallest, equal values in list order, a zero taken by both rules dropped
// once. The signs and the order of the r_j are read from the values
// themselves: comparing the rounded differences fl(x-hat_j - own) could
// merge two distinct doubles into a tie, comparing the doubles cannot.
template <typename Float>
std::vector<bool> Trimmed(const std::vector<BasicUsedSample<Float>>& received, Float own, int t) {
  std::vector<size_t> upper, lower;
  upper.reserve(received.size());
  lower.reserve(received.size());
  for (size_t q = 0; q < received.size(); ++q) {
    if (received[q].value >= own) upper.push_back(q);
    if (received[q].value <= own) lower.push_back(q);
  }
  std::stable_sort(upper.begin(), upper.end(),
                   [&](size_t a, size_t b) { return received[a].value > received[b].value; });
  std::stable_sort(lower.begin(), lower.end(),
                   [&](size_t a, size_t b) { return received[a].value < received[b].value; });
  std::vector<bool> drop(received.size(), false);
  for (size_t q = 0; q < std::min(static_cast<size_t>(t), upper.size()); ++q) drop[upper[q]] = true;
  for (size_t q = 0; q < std::min(static_cast<size_t>(t), lower.size()); ++q) drop[lower[q]] = true;
  return drop;
}

}  // namespace

template <typename Float>
BasicNaiveEngine<Float>::BasicNaiveEngine(Scenario scenario)
    : scenario_(std::make_shared<const Scenario>(std::move(scenario))),
      n_(scenario_->num_agents()),
      used_(n_),
      divisor_(n_, 1),
      ignored_(n_),
      missed_(n_, 0),
      updated_(n_, false) {
  const Scenario& s = *scenario_;
  Validate(s);
  RequireScripted(s);
  T_ = Convert<Float>(s.T, "T");
  alpha_ = Convert<Float>(s.alpha, "alpha");
  half_t2_ = Convert<Float>(s.T * s.T / 2, "T");
  velocity_.resize(n_);
  delta_.resize(n_);
  for (int j = 0; j < n_; ++j) {
    delta_[j] = Convert<Float>(s.delta[j], fmt::format("delta[{}]", j + 1));
    velocity_[j] = Convert<Float>(s.v0[j], fmt::format("v0[{}]", j + 1));
  }
  // z[0]: x-hat[-tau], ..., x-hat[0].
  for (int64_t l = s.tau; l >= 0; --l) {
    std::vector<Float> row(n_);
    for (int j = 0; j < n_; ++j) {
      row[j] = l == 0 ? Hat(s.x0[j], delta_[j], fmt::format("x0[{}]", j + 1))
                      : Hat(s.HistoryPosition(l, j), delta_[j],
                            fmt::format("history[{}][{}]", l, j + 1));
    }
    hat_.push_back(std::move(row));
  }
  for (const MaliciousAgent& a : s.malicious) {
    std::vector<Float> targets;
    for (size_t q = 0; q < a.positions.size(); ++q) {
      targets.push_back(Hat(a.positions[q], delta_[a.agent],
                            fmt::format("malicious[{}].positions[{}]", a.agent + 1, q)));
    }
    targets_.push_back(std::move(targets));
  }
  if (s.weights == WeightPolicy::kExplicit) {
    for (int e = 0; e < s.graph.num_edges(); ++e) {
      edge_weight_.push_back(Convert<Float>(
          s.edge_weights[e], fmt::format("weights of edge {}", EdgeName(s.graph.edges()[e]))));
    }
  }
  delay_index_.assign(s.graph.num_edges(), -1);
  for (size_t d = 0; d < s.delays.size(); ++d) {
    const Edge& e = s.delays[d].edge;
    delay_index_[s.graph.EdgeIndex(e.from, e.to)] = static_cast<int>(d);
  }
}

template <typename Float>
Float BasicNaiveEngine<Float>::position_hat(int i, int64_t time) const {
  const int64_t back = k_ - time;
  if (i < 0 || i >= n_ || back < 0 || back >= static_cast<int64_t>(hat_.size())) {
    throw std::out_of_range(
        fmt::format("position_hat({}, {}): need agent in 0..{} and time in [{}, {}]", i, time,
                    n_ - 1, k_ - static_cast<int64_t>(hat_.size()) + 1, k_));
  }
  return hat_[hat_.size() - 1 - back][i];
}

template <typename Float>
int64_t BasicNaiveEngine<Float>::delay(int j, int i, int64_t k) const {
  const Scenario& s = *scenario_;
  if (s.delays.empty()) return 0;
  const int d = delay_index_[s.graph.EdgeIndex(j, i)];
  return d < 0 ? 0 : s.delays[d].At(k);
}

template <typename Float>
void BasicNaiveEngine<Float>::SampleAndTrim(int i, const Digraph& graph) {
  const Scenario& s = *scenario_;
  const Float own = hat_.back()[i];
  std::vector<BasicUsedSample<Float>> received;
  received.reserve(graph.in_degree(i));
  int missed = 0;
  for (int j : graph.in_neighbours(i)) {
    const int m = s.MaliciousIndex(j);
    if (m >= 0 && s.malicious[m].OmitsAt(k_)) {
      ++missed;
      continue;
    }
    const int64_t t = k_ - delay(j, i, k_);
    received.push_back({j, t, Float{0}, position_hat(j, t)});
  }
  const int trim = s.algorithm == Algorithm::kDpMsr ? std::max(0, s.f - missed) : 0;
  const std::vector<bool> drop = Trimmed(received, own, trim);
  used_[i].clear();
  ignored_[i].clear();
  missed_[i] = missed;
  for (size_t q = 0; q < received.size(); ++q) {
    if (drop[q]) {
      ignored_[i].push_back(received[q].neighbour);
    } else {
      used_[i].push_back(received[q]);
    }
  }
  divisor_[i] = 1 + (s.weights == WeightPolicy::kDegree ? graph.in_degree(i)
                                                        : static_cast<int>(used_[i].size()));
  for (BasicUsedSample<Float>& sample : used_[i]) {
    sample.weight = s.weights == WeightPolicy::kExplicit
                        ? edge_weight_[s.graph.EdgeIndex(sample.neighbour, i)]
                        : Float{1} / divisor_[i];
  }
}

template <typename Float>
void BasicNaiveEngine<Float>::Step(const std::vector<Float>& malicious_next) {
  const Scenario& s = *scenario_;
  for (size_t m = 0; m < s.malicious.size(); ++m) {
    targets_[m].assign(1, malicious_next[m] - delta_[s.malicious[m].agent]);
  }
  Step();
}

template <typename Float>
void BasicNaiveEngine<Float>::Step() {
  const Scenario& s = *scenario_;
  const Digraph& graph = GraphAt(s, k_);
  const Float T = T_, alpha = alpha_, h = half_t2_;
  const std::vector<Float>& x = hat_.back();
  std::vector<Float> x_next(n_), v_next(n_);
  for (int i = 0; i < n_; ++i) {
    const int m = s.MaliciousIndex(i);
    if (m >= 0) {
      // The scripted next position; u follows from
      // eqn: SecondOrderDynamicsDicrete.
      const std::vector<Float>& targets = targets_[m];
      x_next[i] = targets[static_cast<size_t>(k_) % targets.size()];
      const Float u = (x_next[i] - x[i] - T * velocity_[i]) / h;
      v_next[i] = velocity_[i] + T * u;
      updated_[i] = false;
    } else {
      updated_[i] = s.updates[i].IsUpdateTime(k_);
      if (updated_[i]) SampleAndTrim(i, graph);
      // u_i = sum_kept a_ij (x-hat_j[t_j] - x-hat_i[k]) - alpha v_i.
      Float sum = 0;
      for (const BasicUsedSample<Float>& sample : used_[i]) {
        const Float r = sample.value - x[i];
        sum += s.weights == WeightPolicy::kExplicit ? sample.weight * r : r;
      }
      const Float consensus = s.weights == WeightPolicy::kExplicit ? sum : sum / divisor_[i];
      const Float u = consensus - alpha * velocity_[i];
      // eqn: SecondOrderDynamicsDicrete.
      x_next[i] = x[i] + T * velocity_[i] + h * u;
      v_next[i] = velocity_[i] + T * u;
    }
    if (!IsFinite(x_next[i]) || !IsFinite(v_next[i])) {
      throw std::overflow_error(fmt::format(
          "naive engine: the state of agent {} at k = {} is not finite (use --engine exact)", i + 1,
          k_ + 1));
    }
  }
  hat_.push_back(std::move(x_next));
  // Keep x-hat[k + 1 - tau - 1 .. k + 1].
  if (static_cast<int64_t>(hat_.size()) > s.tau + 2) hat_.pop_front();
  velocity_ = std::move(v_next);
  ++k_;
}

template class BasicNaiveEngine<double>;
template class BasicNaiveEngine<long double>;
template class BasicNaiveEngine<WideFloat>;

}  // namespace dpmsr
