#include "adversaries/worst_case.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "adversaries/measures.h"
#include "adversaries/sampling.h"
#include "model/input_error.h"
#include "reference/safety_interval.h"

namespace dpmsr {
namespace {

template <typename Number>
Number Mean(const std::vector<Number>& values) {
  Number sum = 0;
  for (const Number& v : values) sum += v;
  return sum / static_cast<long>(values.size());
}

Rational Abs(const Rational& x) { return x < 0 ? Rational(-x) : x; }
double Abs(double x) { return std::fabs(x); }

}  // namespace

WorstCaseAdversary::WorstCaseAdversary(const Scenario& s, std::vector<int> indices)
    : indices_(std::move(indices)) {
  const MaliciousAgent& first = s.malicious[indices_.front()];
  objective_ = first.objective;
  horizon_ = first.horizon;
  adversarial_timing_ = first.adversarial_timing;
  for (int index : indices_) {
    const MaliciousAgent& m = s.malicious[index];
    if (m.objective != objective_ || m.horizon != horizon_ ||
        m.adversarial_timing != adversarial_timing_) {
      throw InputError(fmt::format("malicious.{}", m.agent + 1),
                       fmt::format("the worst-case agents collude and need one objective, one "
                                   "horizon and one timing; agent {} has others than agent {}",
                                   m.agent + 1, first.agent + 1));
    }
  }
  if (adversarial_timing_) {
    const std::string field = fmt::format("malicious.{}.timing", first.agent + 1);
    if (s.tau < 1) {
      throw InputError(field, "adversarial timing chooses delays in [0, tau]: needs tau >= 1");
    }
    if (!s.delays.empty()) {
      throw InputError(field, "adversarial timing chooses the delays; the scenario lists some");
    }
    for (int i = 0; i < s.num_agents(); ++i) {
      if (!s.IsMalicious(i) && s.updates[i].kind != UpdateSchedule::Kind::kEveryStep) {
        throw InputError(field, fmt::format("adversarial timing chooses the update times; the "
                                            "scenario gives agent {} a schedule",
                                            i + 1));
      }
    }
  }
  const bool asynchronous = s.IsAsynchronous() || s.tau > 0;
  const Interval safe = asynchronous ? DelaySafetyInterval(s) : SafetyInterval(s);
  safe_lo_ = safe.lo;
  safe_hi_ = safe.hi;
  std::vector<Rational> x0;
  for (int i = 0; i < s.num_agents(); ++i) {
    if (!s.IsMalicious(i)) x0.push_back(s.x0[i] - s.delta[i]);
  }
  initial_mean_ = Mean(x0);
  window_ = static_cast<int>(s.tau) + 2;
}

// Physical candidate positions of each agent moved, ascending and distinct.
template <typename Engine>
std::vector<std::vector<EngineNumber<Engine>>> WorstCaseAdversary::Candidates(
    const Engine& engine) const {
  using Number = EngineNumber<Engine>;
  const Scenario& s = engine.scenario();
  const std::vector<std::vector<SampleEventOf<Number>>> events = PredictSamples(engine);
  const std::vector<Number> normal = NormalPositions(engine);
  std::vector<std::vector<Number>> out;
  long combinations = 1;
  for (int index : indices_) {
    const int m = s.malicious[index].agent;
    std::vector<Number> hat = {NumberOf<Number>(safe_lo_), NumberOf<Number>(safe_hi_),
                               MinOf(normal), MaxOf(normal), engine.position_hat(m, engine.k())};
    for (const SampleEventOf<Number>& e : events[index]) {
      const std::optional<Number> up = KeptEnd(e, m, 1), down = KeptEnd(e, m, -1);
      if (up) hat.push_back(*up);
      if (down) hat.push_back(*down);
      if (up && down) hat.push_back((*up + *down) / 2);
    }
    std::sort(hat.begin(), hat.end());
    hat.erase(std::unique(hat.begin(), hat.end()), hat.end());
    for (Number& x : hat) x += NumberOf<Number>(s.delta[m]);
    combinations *= static_cast<long>(hat.size());
    if (combinations > kMaxWorstCaseCombinations) {
      throw InputError("malicious",
                       fmt::format("the worst-case search of {} colluding agents would try more "
                                   "than {} combinations per step; give some another strategy",
                                   indices_.size(), kMaxWorstCaseCombinations));
    }
    out.push_back(std::move(hat));
  }
  return out;
}

// The objective after holding `next` from `engine` until horizon_ steps
// after it first acts: x_m[k+1] enters the normal agents' inputs at k+1, so
// their positions feel it from k+2 on, and the copy runs horizon_ + 1 steps.
template <typename Engine>
std::pair<EngineNumber<Engine>, EngineNumber<Engine>> WorstCaseAdversary::Score(
    const Engine& engine, const std::vector<EngineNumber<Engine>>& next,
    std::optional<TimingRule> rule) const {
  using Number = EngineNumber<Engine>;
  Engine ahead = engine;
  ExtremesWindowOf<Number> window(window_);
  std::vector<Number> before = NormalPositions(ahead);
  window.Push(before);
  Number previous_v = window.V();
  Number slowest = 1;
  std::vector<Number> last;
  for (int l = 0; l <= horizon_; ++l) {
    if constexpr (std::is_same_v<Engine, ExactEngine>) {
      if (rule) {
        ahead.Step(next, MakeTiming(ahead, *rule));
      } else {
        ahead.Step(next);
      }
    } else {
      ahead.Step(next);
    }
    last = NormalPositions(ahead);
    window.Push(last);
    const Number v = window.V();
    const Number ratio = previous_v == 0 ? Number(1) : Number(v / previous_v);
    if (l == 0 || ratio < slowest) slowest = ratio;
    previous_v = v;
  }
  const Number last_spread = MaxOf(last) - MinOf(last);
  switch (objective_) {
    case AttackObjective::kSpread:
      return {window.V(), last_spread};
    case AttackObjective::kBias:
      return {Abs(Mean(last) - NumberOf<Number>(initial_mean_)), last_spread};
    case AttackObjective::kRate:
      return {slowest, last_spread};
  }
  return {0, 0};
}

template <typename Engine>
std::optional<TimingRule> WorstCaseAdversary::Search(
    const Engine& engine, std::vector<EngineNumber<Engine>>& next) const {
  using Number = EngineNumber<Engine>;
  const std::vector<std::vector<Number>> candidates = Candidates(engine);
  std::vector<std::optional<TimingRule>> rules = {std::nullopt};
  if (adversarial_timing_) rules.assign(std::begin(kTimingRules), std::end(kTimingRules));
  std::vector<size_t> at(indices_.size(), 0);
  std::optional<std::pair<Number, Number>> best_score;
  std::vector<Number> best = next;
  std::optional<TimingRule> best_rule;
  std::vector<Number> trial = next;
  while (true) {
    for (size_t a = 0; a < indices_.size(); ++a) trial[indices_[a]] = candidates[a][at[a]];
    for (const std::optional<TimingRule>& rule : rules) {
      const std::pair<Number, Number> score = Score(engine, trial, rule);
      if (!best_score || score > *best_score) {
        best_score = score;
        best = trial;
        best_rule = rule;
      }
    }
    // Next combination, the last agent's candidate varying fastest.
    size_t a = indices_.size();
    while (a > 0 && ++at[a - 1] == candidates[a - 1].size()) at[--a] = 0;
    if (a == 0) break;
  }
  next = std::move(best);
  return best_rule;
}

void WorstCaseAdversary::Choose(const ExactEngine& engine, std::vector<Rational>& next) {
  const std::optional<TimingRule> best_rule = Search(engine, next);
  timing_.reset();
  if (best_rule) timing_ = MakeTiming(engine, *best_rule);
}

bool WorstCaseAdversary::ChooseInDoubles(const NaiveEngine& engine, std::vector<double>& next) {
  if (adversarial_timing_) {
    throw std::invalid_argument(
        "WorstCaseAdversary::ChooseInDoubles: adversarial timing searches on the exact engine "
        "only");
  }
  Search(engine, next);
  timing_.reset();
  return true;
}

}  // namespace dpmsr
