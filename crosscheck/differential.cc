#include "crosscheck/differential.h"

#include <algorithm>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "optimized/fast_engine.h"
#include "optimized/forward_error.h"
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

class Comparison {
 public:
  explicit Comparison(const Scenario& scenario)
      : exact_(scenario),
        fast_(scenario),
        bound_(fast_),
        s_(exact_.scenario()),
        n_(s_.num_agents()) {
    for (int64_t t = -s_.tau; t <= 0; ++t) Record(t);
  }

  DifferentialResult Run(int64_t steps) {
    if (CheckValues()) {
      while (exact_.k() < steps && result_.outcome == DifferentialResult::Outcome::kAgree)
        StepAndCheck();
    }
    result_.final_position_bound = bound_.position_hat_error();
    result_.final_velocity_bound = bound_.velocity_error();
    return result_;
  }

 private:
  void Record(int64_t t) {
    std::vector<Rational> row(n_);
    for (int j = 0; j < n_; ++j) row[j] = exact_.position_hat(j, t);
    history_.push_back(std::move(row));
  }
  const Rational& X(int j, int64_t t) const { return history_[t + s_.tau][j]; }

  void Fail(DifferentialResult::Outcome outcome, std::string message) {
    result_.outcome = outcome;
    result_.message = std::move(message);
  }

  // Positions and velocities at the current k against the bound.
  bool CheckValues() {
    const int64_t k = exact_.k();
    const Rational position_bound = FromDouble(bound_.position_hat_error());
    const Rational velocity_bound = FromDouble(bound_.velocity_error());
    for (int i = 0; i < n_; ++i) {
      const Rational dx = Abs(FromDouble(fast_.position_hat(i, k)) - X(i, k));
      if (s_.IsMalicious(i)) {
        if (dx > FromDouble(bound_.sample_error(i))) {
          Fail(DifferentialResult::Outcome::kMismatch,
               fmt::format("k = {}: malicious agent {} position differs by {}", k, i + 1,
                           ToDouble(dx)));
          return false;
        }
        continue;
      }
      result_.max_position_error = std::max(result_.max_position_error, ToDouble(dx));
      const Rational dv = Abs(FromDouble(fast_.velocity(i)) - exact_.velocity(i));
      if (dx > position_bound || dv > velocity_bound) {
        Fail(DifferentialResult::Outcome::kMismatch,
             fmt::format("k = {}: agent {} differs by {} in x-hat (bound {}), {} in v (bound {})",
                         k, i + 1, ToDouble(dx), bound_.position_hat_error(), ToDouble(dv),
                         bound_.velocity_error()));
        return false;
      }
    }
    return true;
  }

  // Whether neighbour j's status at agent i's update at time k is within a
  // near tie (see differential.h): some comparison that decides it (r_j with
  // 0, or r_j with r_l) has an exact margin within the error bounds of its
  // two values, and at least one of those values differs from the exact one
  // in the fast engine (two exact values compare exactly, so exact ties,
  // such as equal initial positions, must agree). `received` are the
  // neighbours i received.
  bool NearTie(int i, int64_t k, int j, const std::vector<int>& received,
               const std::vector<double>& err, double own_error) const {
    auto time = [&](int l) { return k - DelayOf(s_, l, i, k); };
    auto inexact = [&](int l, int64_t t) {
      return FromDouble(fast_.position_hat(l, t)) != X(l, t);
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

  void StepAndCheck() {
    const int64_t k = exact_.k();
    std::vector<double> err(n_);
    for (int j = 0; j < n_; ++j) err[j] = bound_.sample_error(j);
    const double own_error = bound_.position_hat_error();
    exact_.Step();
    bound_.Step(fast_);
    Record(k + 1);
    for (int i = 0; i < n_; ++i) {
      if (s_.IsMalicious(i)) continue;
      if (exact_.updated_last_step(i) != fast_.updated_last_step(i)) {
        return Fail(DifferentialResult::Outcome::kMismatch,
                    fmt::format("k = {}: agent {} update time differs", k, i + 1));
      }
      if (!exact_.updated_last_step(i)) continue;  // decisions are held
      if (exact_.missed(i) != fast_.missed(i)) {
        return Fail(DifferentialResult::Outcome::kMismatch,
                    fmt::format("k = {}: agent {} missed count differs", k, i + 1));
      }
      const std::vector<HeldSample>& used = exact_.used(i);
      const std::vector<FastSample> kept = fast_.kept(i);
      const std::vector<int> exact_ignored = exact_.ignored(i);
      const std::vector<int>& fast_ignored = fast_.ignored(i);
      if (exact_ignored != fast_ignored) {
        std::vector<int> received = exact_ignored;
        for (const HeldSample& h : used) received.push_back(h.neighbour);
        std::vector<int> differing;
        std::set_symmetric_difference(exact_ignored.begin(), exact_ignored.end(),
                                      fast_ignored.begin(), fast_ignored.end(),
                                      std::back_inserter(differing));
        for (int j : differing) {
          if (!NearTie(i, k, j, received, err, own_error)) {
            return Fail(
                DifferentialResult::Outcome::kMismatch,
                fmt::format("k = {}: agent {} trims neighbour {} differently with no near tie", k,
                            i + 1, j + 1));
          }
        }
        return Fail(DifferentialResult::Outcome::kNearTie,
                    fmt::format("k = {}: agent {} trims differently at a near tie (bound {})", k,
                                i + 1, own_error));
      }
      bool same = used.size() == kept.size();
      for (size_t q = 0; same && q < used.size(); ++q) {
        const double w = ToDouble(used[q].weight);
        same = used[q].neighbour == kept[q].neighbour && used[q].time == kept[q].time &&
               std::abs(kept[q].weight - w) <= 0x1p-50 * w;
      }
      if (!same) {
        return Fail(DifferentialResult::Outcome::kMismatch,
                    fmt::format("k = {}: agent {} kept samples (neighbour, time, weight) differ", k,
                                i + 1));
      }
    }
    if (CheckValues()) ++result_.steps_compared;
  }

  ExactEngine exact_;
  FastEngine fast_;
  ForwardErrorBound bound_;
  const Scenario& s_;
  int n_;
  std::vector<std::vector<Rational>> history_;  // history_[t + tau][j] = exact x-hat_j[t]
  DifferentialResult result_;
};

}  // namespace

DifferentialResult RunDifferential(const Scenario& scenario, int64_t max_steps) {
  Comparison comparison(scenario);
  const int64_t steps = max_steps >= 0 ? std::min(max_steps, scenario.steps) : scenario.steps;
  return comparison.Run(steps);
}

}  // namespace dpmsr
