#include "crosscheck/differential.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "model/engine.h"
#include "optimized/fast_engine.h"
#include "optimized/forward_error.h"
#include "optimized/naive_engine.h"
#include "reference/exact_engine.h"

namespace dpmsr {
namespace {

Rational Abs(const Rational& r) { return r < 0 ? Rational(-r) : r; }

// A double sum of nonnegative bounds, rounded so that it is not below the
// real sum, as an exact rational.
Rational UpperSum(double a, double b) { return FromDouble((a + b) * (1 + 0x1p-50)); }

int64_t DelayOf(const Scenario& s, int j, int i, int64_t k) {
  for (const EdgeDelay& d : s.delays) {
    if (d.edge.from == j && d.edge.to == i) return d.At(k);
  }
  return 0;
}

using Outcome = DifferentialResult::Outcome;
using Pair = DifferentialResult::Pair;

constexpr double kUnitRoundoff = 0x1p-53;
// Relative slack for evaluating the naive bound in double (as
// optimized/forward_error.cc does for its own).
constexpr double kSlack = 1 + 0x1p-40;

class Comparison {
 public:
  explicit Comparison(const Scenario& scenario)
      : exact_(scenario),
        fast_(scenario),
        naive_(scenario),
        bound_(fast_),
        s_(exact_.scenario()),
        n_(s_.num_agents()),
        naive_error_(bound_.position_hat_error()),
        naive_growth_(NaiveGrowth()) {
    for (int64_t t = -s_.tau; t <= 0; ++t) Record(t);
  }

  DifferentialResult Run(int64_t steps) {
    if (InitialStatesEqual() && CheckValues(fast_, Pair::kExactFast) &&
        CheckValues(naive_, Pair::kExactNaive)) {
      while (exact_.k() < steps && result_.outcome == Outcome::kAgree) StepAndCheck();
    }
    result_.final_position_bound = bound_.position_hat_error();
    result_.final_velocity_bound = bound_.velocity_error();
    result_.naive_final_position_bound = naive_error_;
    result_.naive_final_velocity_bound = NaiveVelocityError();
    return result_;
  }

 private:
  // gamma_K C of the naive recurrence (differential.h), rounded up: gamma_K
  // as optimized/forward_error.cc takes it (K = max in-degree + 10), C from
  // T, alpha, h = T^2/2 and the bound's coordinate weight c.
  double NaiveGrowth() const {
    int max_degree = 0;
    for (int i = 0; i < n_; ++i) max_degree = std::max(max_degree, s_.graph.in_degree(i));
    const double K = max_degree + 10;
    const double gamma = K * kUnitRoundoff / (1 - K * kUnitRoundoff) * kSlack;
    const double T = ToDouble(s_.T) * kSlack, alpha = ToDouble(s_.alpha) * kSlack;
    const double h = T * T / 2 * kSlack, c = bound_.c() / kSlack;
    const double C = (3 + 2 * T / c + (h + c * T) * (2 + 2 * alpha / c)) * kSlack;
    return gamma * C * kSlack;
  }
  double NaiveVelocityError() const { return 2 * naive_error_ / bound_.c() * kSlack; }
  // The naive engine's bound on a value of agent j read at time k: E'_k for
  // a normal agent, the malicious conversion error (the fast engine's, as
  // its values are the same doubles) for a malicious one.
  double NaiveSampleError(int j) const {
    return s_.IsMalicious(j) ? bound_.sample_error(j) : naive_error_;
  }

  void Record(int64_t t) {
    std::vector<Rational> row(n_);
    for (int j = 0; j < n_; ++j) row[j] = exact_.position_hat(j, t);
    history_.push_back(std::move(row));
  }
  const Rational& X(int j, int64_t t) const { return history_[t + s_.tau][j]; }

  // Records the first mismatch, or else the first near tie.
  void Fail(Outcome outcome, Pair pair, const std::string& message) {
    if (result_.outcome == Outcome::kMismatch) return;
    if (result_.outcome == Outcome::kNearTie && outcome == Outcome::kNearTie) return;
    result_.outcome = outcome;
    result_.pair = pair;
    result_.message = fmt::format("{}: {}", PairName(pair), message);
  }

  // Whether the two double engines start from the same doubles z[0] and v0,
  // which the naive bound's E'_0 = E_0 rests on.
  bool InitialStatesEqual() {
    for (int i = 0; i < n_; ++i) {
      bool same = fast_.velocity(i) == naive_.velocity(i);
      for (int64_t t = -s_.tau; same && t <= 0; ++t)
        same = fast_.position_hat(i, t) == naive_.position_hat(i, t);
      if (!same) {
        Fail(Outcome::kMismatch, Pair::kFastNaive,
             fmt::format("agent {} starts from different doubles", i + 1));
        return false;
      }
    }
    return true;
  }

  // Whether the malicious agents moved to the same doubles in both double
  // engines (the naive bound takes their errors from the fast bound).
  bool MaliciousPositionsEqual() {
    const int64_t k = exact_.k();
    for (const MaliciousAgent& m : s_.malicious) {
      if (fast_.position_hat(m.agent, k) != naive_.position_hat(m.agent, k)) {
        Fail(Outcome::kMismatch, Pair::kFastNaive,
             fmt::format("k = {}: malicious agent {} is at different doubles", k, m.agent + 1));
        return false;
      }
    }
    return true;
  }

  double PositionBound(Pair pair) const {
    return pair == Pair::kExactFast ? bound_.position_hat_error() : naive_error_;
  }
  double VelocityBound(Pair pair) const {
    return pair == Pair::kExactFast ? bound_.velocity_error() : NaiveVelocityError();
  }

  // Positions and velocities of `engine` at the current k against its bound.
  template <DpMsrEngine Engine>
  bool CheckValues(const Engine& engine, Pair pair) {
    const int64_t k = exact_.k();
    const double position_bound = PositionBound(pair), velocity_bound = VelocityBound(pair);
    double& max_error =
        pair == Pair::kExactFast ? result_.max_position_error : result_.naive_max_position_error;
    for (int i = 0; i < n_; ++i) {
      const Rational dx = Abs(FromDouble(engine.position_hat(i, k)) - X(i, k));
      if (s_.IsMalicious(i)) {
        if (dx > FromDouble(bound_.sample_error(i))) {
          Fail(Outcome::kMismatch, pair,
               fmt::format("k = {}: malicious agent {} position differs by {}", k, i + 1,
                           ToDouble(dx)));
          return false;
        }
        continue;
      }
      max_error = std::max(max_error, ToDouble(dx));
      const Rational dv = Abs(FromDouble(engine.velocity(i)) - exact_.velocity(i));
      if (dx > FromDouble(position_bound) || dv > FromDouble(velocity_bound)) {
        Fail(Outcome::kMismatch, pair,
             fmt::format("k = {}: agent {} differs by {} in x-hat (bound {}), {} in v (bound {})",
                         k, i + 1, ToDouble(dx), position_bound, ToDouble(dv), velocity_bound));
        return false;
      }
    }
    return true;
  }

  // Whether neighbour j's status at agent i's update at time k is within a
  // near tie (see differential.h): some comparison that decides it (r_j with
  // 0, or r_j with r_l) has an exact margin within the error bounds of its
  // two values, and at least one of those values differs from the exact one
  // in `engine` (two exact values compare exactly, so exact ties, such as
  // equal initial positions, must agree). `received` are the neighbours i
  // received, `err` the bounds on the values `engine` read at k.
  template <DpMsrEngine Engine>
  bool NearTie(const Engine& engine, int i, int64_t k, int j, const std::vector<int>& received,
               const std::vector<double>& err, double own_error) const {
    auto time = [&](int l) { return k - DelayOf(s_, l, i, k); };
    auto inexact = [&](int l, int64_t t) {
      return FromDouble(engine.position_hat(l, t)) != X(l, t);
    };
    const Rational& own = X(i, k);
    const Rational& xj = X(j, time(j));
    const bool j_inexact = inexact(j, time(j));
    if ((j_inexact || inexact(i, k)) && Abs(Rational(xj - own)) <= UpperSum(err[j], own_error))
      return true;
    for (int l : received) {
      if (l == j || !(j_inexact || inexact(l, time(l)))) continue;
      if (Abs(Rational(xj - X(l, time(l)))) <= UpperSum(err[j], err[l])) return true;
    }
    return false;
  }

  // The decisions `engine` took in the step from k against the exact
  // engine's: update times, missed counts, ignored and used neighbours with
  // their sampling times and weights.
  template <DpMsrEngine Engine>
  bool CheckDecisions(const Engine& engine, Pair pair, int64_t k, const std::vector<double>& err,
                      double own_error) {
    for (int i = 0; i < n_; ++i) {
      if (s_.IsMalicious(i)) continue;
      if (exact_.updated_last_step(i) != engine.updated_last_step(i)) {
        Fail(Outcome::kMismatch, pair,
             fmt::format("k = {}: agent {} update time differs", k, i + 1));
        return false;
      }
      if (!exact_.updated_last_step(i)) continue;  // decisions are held
      if (exact_.missed(i) != engine.missed(i)) {
        Fail(Outcome::kMismatch, pair,
             fmt::format("k = {}: agent {} missed count differs", k, i + 1));
        return false;
      }
      const std::vector<HeldSample>& exact_used = exact_.used(i);
      const auto& used = engine.used(i);
      const std::vector<int>& exact_ignored = exact_.ignored(i);
      const std::vector<int> ignored = engine.ignored(i);
      if (exact_ignored != ignored) {
        std::vector<int> received = exact_ignored;
        for (const HeldSample& h : exact_used) received.push_back(h.neighbour);
        std::vector<int> differing;
        std::set_symmetric_difference(exact_ignored.begin(), exact_ignored.end(), ignored.begin(),
                                      ignored.end(), std::back_inserter(differing));
        for (int j : differing) {
          if (!NearTie(engine, i, k, j, received, err, own_error)) {
            Fail(Outcome::kMismatch, pair,
                 fmt::format("k = {}: agent {} trims neighbour {} differently with no near tie", k,
                             i + 1, j + 1));
            return false;
          }
        }
        Fail(Outcome::kNearTie, pair,
             fmt::format("k = {}: agent {} trims differently at a near tie (bound {})", k, i + 1,
                         own_error));
        return false;
      }
      bool same = exact_used.size() == used.size();
      for (size_t q = 0; same && q < exact_used.size(); ++q) {
        const double w = ToDouble(exact_used[q].weight);
        same = exact_used[q].neighbour == used[q].neighbour && exact_used[q].time == used[q].time &&
               std::abs(used[q].weight - w) <= 0x1p-50 * w;
      }
      if (!same) {
        Fail(Outcome::kMismatch, pair,
             fmt::format("k = {}: agent {} kept samples (neighbour, time, weight) differ", k,
                         i + 1));
        return false;
      }
    }
    return true;
  }

  // One step of the three engines and the two bounds, then every check. The
  // naive values are checked only when the fast engine's decisions agreed,
  // as the naive bound is built on the fast one.
  void StepAndCheck() {
    const int64_t k = exact_.k();
    std::vector<double> fast_err(n_), naive_err(n_);
    for (int j = 0; j < n_; ++j) {
      fast_err[j] = bound_.sample_error(j);
      naive_err[j] = NaiveSampleError(j);
    }
    const double fast_own = bound_.position_hat_error(), naive_own = naive_error_;
    exact_.Step();
    bound_.Step(fast_);
    naive_.Step();
    // E'_{k+1} = E'_k + (E_{k+1} - E_k) + gamma_K C (E_k + E'_k).
    naive_error_ = (naive_own + (bound_.position_hat_error() - fast_own) +
                    naive_growth_ * (fast_own + naive_own)) *
                   kSlack;
    Record(k + 1);
    const bool fast_agrees = CheckDecisions(fast_, Pair::kExactFast, k, fast_err, fast_own);
    const bool naive_agrees = CheckDecisions(naive_, Pair::kExactNaive, k, naive_err, naive_own);
    const bool fast_values = fast_agrees && CheckValues(fast_, Pair::kExactFast);
    if (fast_values && naive_agrees && MaliciousPositionsEqual() &&
        CheckValues(naive_, Pair::kExactNaive))
      ++result_.steps_compared;
  }

  ExactEngine exact_;
  FastEngine fast_;
  NaiveEngine naive_;
  ForwardErrorBound bound_;
  const Scenario& s_;
  int n_;
  double naive_error_;                          // E'_k
  double naive_growth_;                         // gamma_K C
  std::vector<std::vector<Rational>> history_;  // history_[t + tau][j] = exact x-hat_j[t]
  DifferentialResult result_;
};

}  // namespace

const char* PairName(DifferentialResult::Pair pair) {
  switch (pair) {
    case Pair::kNone:
      return "none";
    case Pair::kExactFast:
      return "exact vs fast";
    case Pair::kExactNaive:
      return "exact vs naive";
    case Pair::kFastNaive:
      return "fast vs naive";
  }
  return "none";
}

DifferentialResult RunDifferential(const Scenario& scenario, int64_t max_steps) {
  Comparison comparison(scenario);
  const int64_t steps = max_steps >= 0 ? std::min(max_steps, scenario.steps) : scenario.steps;
  return comparison.Run(steps);
}

}  // namespace dpmsr
