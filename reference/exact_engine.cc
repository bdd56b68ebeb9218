#include "reference/exact_engine.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <gmp.h>

#include "model/debug_check.h"
#include "model/validation.h"
#include "reference/trimming.h"

namespace dpmsr {
namespace {

// Divide out the common factor every this many steps: often enough that the
// numbers stay near their reduced size, rarely enough that the gcds (the
// cost this representation avoids) stay a small part of a step.
constexpr int64_t kReduceInterval = 8;

BigInt Lcm(const BigInt& a, const BigInt& b) {
  BigInt out;
  mpz_lcm(out.backend().data(), a.backend().data(), b.backend().data());
  return out;
}

int64_t Mod(int64_t t, int64_t m) { return ((t % m) + m) % m; }

}  // namespace

ExactEngine::LinearForm operator+(ExactEngine::LinearForm a, const ExactEngine::LinearForm& b) {
  a.constant += b.constant;
  a.terms.insert(a.terms.end(), b.terms.begin(), b.terms.end());
  return a;
}

ExactEngine::LinearForm operator*(const Rational& c, ExactEngine::LinearForm a) {
  a.constant *= c;
  for (ExactEngine::Term& t : a.terms) t.coefficient *= c;
  return a;
}

ExactEngine::LinearForm operator-(ExactEngine::LinearForm a, const ExactEngine::LinearForm& b) {
  return a + Rational(-1) * b;
}

ExactEngine::ExactEngine(Scenario scenario)
    : scenario_(std::move(scenario)),
      n_(scenario_.num_agents()),
      ring_size_(scenario_.tau + 1),
      held_(n_),
      updated_(n_, false),
      ignored_(n_),
      missed_(n_, 0),
      oldest_sample_(n_, 0) {
  Validate(scenario_);
  RequireScripted(scenario_);
  delay_index_.assign(scenario_.graph.num_edges(), -1);
  for (size_t d = 0; d < scenario_.delays.size(); ++d) {
    const Edge& e = scenario_.delays[d].edge;
    delay_index_[scenario_.graph.EdgeIndex(e.from, e.to)] = static_cast<int>(d);
  }
  // z[0]: x-hat[0] = x0 - delta and x-hat[-l] = history[l-1] - delta.
  std::vector<std::vector<Rational>> hat(ring_size_, std::vector<Rational>(n_));
  for (int j = 0; j < n_; ++j) {
    hat[0][j] = scenario_.x0[j] - scenario_.delta[j];
    for (int64_t l = 1; l <= scenario_.tau; ++l) {
      hat[l][j] = scenario_.HistoryPosition(l, j) - scenario_.delta[j];
    }
  }
  denominator_ = 1;
  for (const auto& row : hat) {
    for (const Rational& value : row) denominator_ = Lcm(denominator_, denominator(value));
  }
  for (const Rational& value : scenario_.v0) denominator_ = Lcm(denominator_, denominator(value));
  auto numerator_over_d = [&](const Rational& value) {
    return BigInt(numerator(value) * (denominator_ / denominator(value)));
  };
  ring_.assign(ring_size_, std::vector<BigInt>(n_));
  for (int64_t l = 0; l <= scenario_.tau; ++l) {
    for (int j = 0; j < n_; ++j) ring_[Mod(-l, ring_size_)][j] = numerator_over_d(hat[l][j]);
  }
  velocity_.resize(n_);
  for (int j = 0; j < n_; ++j) velocity_[j] = numerator_over_d(scenario_.v0[j]);
}

int ExactEngine::Slot(int j, int64_t time) const {
  DPMSR_DCHECK(time <= k_ && time >= k_ - scenario_.tau);
  return static_cast<int>(Mod(time, ring_size_)) * n_ + j;
}

const BigInt& ExactEngine::SlotValue(int slot) const {
  const int position_slots = static_cast<int>(ring_size_) * n_;
  return slot < position_slots ? ring_[slot / n_][slot % n_] : velocity_[slot - position_slots];
}

ExactEngine::LinearForm ExactEngine::X(int j, int64_t time) const {
  return {Rational(0), {{Slot(j, time), Rational(1)}}};
}

ExactEngine::LinearForm ExactEngine::V(int j) const {
  return {Rational(0), {{static_cast<int>(ring_size_) * n_ + j, Rational(1)}}};
}

ExactEngine::LinearForm ExactEngine::Constant(const Rational& c) const { return {c, {}}; }

int64_t ExactEngine::delay(int j, int i, int64_t k) const {
  const int d = delay_index_[scenario_.graph.EdgeIndex(j, i)];
  return d < 0 ? 0 : scenario_.delays[d].At(k);
}

Rational ExactEngine::position_hat(int i, int64_t time) const {
  if (i < 0 || i >= n_ || time > k_ || time < k_ - scenario_.tau) {
    throw std::out_of_range(
        fmt::format("position_hat({}, {}): need agent in 0..{} and time in [{}, {}]", i, time,
                    n_ - 1, k_ - scenario_.tau, k_));
  }
  return Rational(SlotValue(Slot(i, time)), denominator_);
}

Rational ExactEngine::position(int i) const { return position_hat(i, k_) + scenario_.delta[i]; }

Rational ExactEngine::velocity(int i) const { return Rational(velocity_[i], denominator_); }

// Steps 1-2 of the (asynchronous) DP-MSR algorithm for normal agent i at an
// update time k: sample x-hat_j[k - tau_ij[k]] of every neighbour in G0[k]
// that transmitted, trim, and fix the weights a_ij[k] until the next update.
void ExactEngine::SampleAndTrim(int i, const Digraph& graph, const StepTiming* timing) {
  std::vector<int> received;
  std::vector<int64_t> times;
  int missed = 0;
  oldest_sample_[i] = k_;
  for (int j : graph.in_neighbours(i)) {
    const int m = scenario_.MaliciousIndex(j);
    if (m >= 0 && scenario_.malicious[m].OmitsAt(k_)) {
      ++missed;
      continue;
    }
    received.push_back(j);
    times.push_back(k_ -
                    (timing ? timing->delay[scenario_.graph.EdgeIndex(j, i)] : delay(j, i, k_)));
    oldest_sample_[i] = std::min(oldest_sample_[i], times.back());
  }
  // Relative positions x-hat_j[k - tau_ij] - x-hat_i[k]: numerators over the
  // common denominator D > 0 order exactly as the rationals do.
  std::vector<BigInt> relative(received.size());
  for (size_t q = 0; q < received.size(); ++q) {
    relative[q] = SlotValue(Slot(received[q], times[q])) - SlotValue(Slot(i, k_));
  }
  const int trim = scenario_.algorithm == Algorithm::kDpMsr ? std::max(0, scenario_.f - missed) : 0;
  const std::vector<bool> drop = IgnoredByDpMsr<BigInt>(relative, trim);
  held_[i].clear();
  ignored_[i].clear();
  missed_[i] = missed;
  for (size_t q = 0; q < received.size(); ++q) {
    if (drop[q]) {
      ignored_[i].push_back(received[q]);
    } else {
      held_[i].push_back({received[q], times[q], Rational(0)});
    }
  }
  for (HeldSample& h : held_[i]) {
    switch (scenario_.weights) {
      case WeightPolicy::kKept:
        h.weight = Rational(1, static_cast<long>(held_[i].size()) + 1);
        break;
      case WeightPolicy::kDegree:
        h.weight = Rational(1, graph.in_degree(i) + 1);
        break;
      case WeightPolicy::kExplicit:
        h.weight = scenario_.edge_weights[scenario_.graph.EdgeIndex(h.neighbour, i)];
        break;
    }
  }
}

void ExactEngine::Step() {
  std::vector<Rational> scripted;
  scripted.reserve(scenario_.malicious.size());
  for (const MaliciousAgent& m : scenario_.malicious) {
    scripted.push_back(m.positions[static_cast<size_t>(k_) % m.positions.size()]);
  }
  Step(scripted);
}

void ExactEngine::Step(const std::vector<Rational>& malicious_next) {
  Advance(malicious_next, nullptr);
}

void ExactEngine::Step(const std::vector<Rational>& malicious_next, const StepTiming& timing) {
  CheckTiming(timing);
  Advance(malicious_next, &timing);
}

void ExactEngine::CheckTiming(const StepTiming& timing) const {
  const Scenario& s = scenario_;
  if (static_cast<int>(timing.update.size()) != n_ ||
      static_cast<int>(timing.delay.size()) != s.graph.num_edges()) {
    throw std::invalid_argument(
        fmt::format("Step: timing for {} agents and {} edges, the scenario has {} and {}",
                    timing.update.size(), timing.delay.size(), n_, s.graph.num_edges()));
  }
  for (int e = 0; e < s.graph.num_edges(); ++e) {
    if (timing.delay[e] < 0 || timing.delay[e] > s.tau) {
      const Edge& edge = s.graph.edges()[e];
      throw std::invalid_argument(
          fmt::format("Step: delay {} of edge {} -> {} outside [0, tau = {}]", timing.delay[e],
                      edge.from + 1, edge.to + 1, s.tau));
    }
  }
  for (int i = 0; i < n_; ++i) {
    if (s.IsMalicious(i) || timing.update[i]) continue;
    if (k_ == 0 || k_ - oldest_sample_[i] > s.tau) {
      throw std::invalid_argument(
          fmt::format("Step: agent {} holds at k = {} though {}", i + 1, k_,
                      k_ == 0 ? std::string("every normal agent updates at k = 0")
                              : fmt::format("its oldest sample is from time {} (tau = {})",
                                            oldest_sample_[i], s.tau)));
    }
  }
}

void ExactEngine::Advance(const std::vector<Rational>& malicious_next, const StepTiming* timing) {
  const Scenario& s = scenario_;
  if (malicious_next.size() != s.malicious.size()) {
    throw std::invalid_argument(fmt::format("Step: {} malicious positions for {} malicious agents",
                                            malicious_next.size(), s.malicious.size()));
  }
  const Digraph& graph = GraphAt(s, k_);
  const Rational& T = s.T;
  const Rational& alpha = s.alpha;
  const Rational half_t2 = T * T / 2;
  std::vector<LinearForm> x_next(n_), v_next(n_);
  for (int i = 0; i < n_; ++i) {
    const int m = s.MaliciousIndex(i);
    if (m >= 0) {
      // A malicious agent moves to the position its strategy chooses; its
      // input u follows from eqn: SecondOrderDynamicsDicrete, exactly:
      // u = (x[k+1] - x[k] - T v[k]) * 2 / T^2, v[k+1] = v[k] + T u.
      const Rational target = malicious_next[m] - s.delta[i];
      const LinearForm u = (1 / half_t2) * (Constant(target) - X(i, k_) - T * V(i));
      x_next[i] = Constant(target);
      v_next[i] = V(i) + T * u;
      updated_[i] = false;
      continue;
    }
    updated_[i] = timing ? static_cast<bool>(timing->update[i]) : s.updates[i].IsUpdateTime(k_);
    if (updated_[i]) SampleAndTrim(i, graph, timing);
    // Control law eqn: DelayControl1 (eq3 when every delay is zero), over the
    // neighbours kept at the last update: u_i = sum_j a_ij (x_j - x_i) - alpha v_i.
    LinearForm u = (-alpha) * V(i);
    for (const HeldSample& h : held_[i]) {
      u = u + h.weight * (X(h.neighbour, h.time) - X(i, k_));
    }
    // eqn: SecondOrderDynamicsDicrete.
    x_next[i] = X(i, k_) + T * V(i) + half_t2 * u;
    v_next[i] = V(i) + T * u;
  }
  // New common denominator D * M, M the lcm of every denominator in this step.
  // (The GMP calls below work on the coefficients in place: copies of small
  // rationals, not the big numerators, were the main cost of a step.)
  BigInt scale = 1;
  mpz_ptr m = scale.backend().data();
  for (const auto* forms : {&x_next, &v_next}) {
    for (const LinearForm& form : *forms) {
      mpz_lcm(m, m, mpq_denref(form.constant.backend().data()));
      for (const Term& t : form.terms) mpz_lcm(m, m, mpq_denref(t.coefficient.backend().data()));
    }
  }
  const BigInt new_denominator = denominator_ * scale;
  BigInt c;
  mpz_ptr cp = c.backend().data();
  auto evaluate = [&](const LinearForm& form) {
    // numerator = constant * D * M + sum (coefficient * M) * slot numerator.
    BigInt out = 0;
    mpz_ptr op = out.backend().data();
    if (form.constant != 0) {
      mpz_divexact(op, new_denominator.backend().data(),
                   mpq_denref(form.constant.backend().data()));
      mpz_mul(op, op, mpq_numref(form.constant.backend().data()));
    }
    for (const Term& t : form.terms) {
      mpz_divexact(cp, m, mpq_denref(t.coefficient.backend().data()));
      mpz_mul(cp, cp, mpq_numref(t.coefficient.backend().data()));
      mpz_addmul(op, cp, SlotValue(t.slot).backend().data());
    }
    return out;
  };
  std::vector<BigInt> new_x(n_), new_v(n_);
  for (int i = 0; i < n_; ++i) {
    new_x[i] = evaluate(x_next[i]);
    new_v[i] = evaluate(v_next[i]);
  }
  // Keep x-hat[k+1-tau .. k] on the new denominator; x-hat[k-tau] leaves.
  for (int64_t t = k_ - s.tau + 1; t <= k_; ++t) {
    for (BigInt& value : ring_[Mod(t, ring_size_)]) value *= scale;
  }
  ring_[Mod(k_ + 1, ring_size_)] = std::move(new_x);
  velocity_ = std::move(new_v);
  denominator_ = new_denominator;
  ++k_;
  if (k_ % kReduceInterval == 0) ReduceCommonFactor();
}

void ExactEngine::ReduceCommonFactor() {
  BigInt g = denominator_;
  auto fold = [&](const BigInt& value) {
    if (g == 1) return;
    mpz_gcd(g.backend().data(), g.backend().data(), value.backend().data());
  };
  for (const auto& row : ring_) {
    for (const BigInt& value : row) fold(value);
  }
  for (const BigInt& value : velocity_) fold(value);
  if (g == 1) return;
  for (auto& row : ring_) {
    for (BigInt& value : row)
      mpz_divexact(value.backend().data(), value.backend().data(), g.backend().data());
  }
  for (BigInt& value : velocity_)
    mpz_divexact(value.backend().data(), value.backend().data(), g.backend().data());
  mpz_divexact(denominator_.backend().data(), denominator_.backend().data(), g.backend().data());
}

}  // namespace dpmsr
