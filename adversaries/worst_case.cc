#include "adversaries/worst_case.h"

#include <algorithm>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "adversaries/measures.h"
#include "adversaries/sampling.h"
#include "model/input_error.h"
#include "reference/safety_interval.h"

namespace dpmsr {
namespace {

Rational Mean(const std::vector<Rational>& values) {
  Rational sum = 0;
  for (const Rational& v : values) sum += v;
  return sum / static_cast<long>(values.size());
}

Rational Abs(const Rational& x) { return x < 0 ? Rational(-x) : x; }

}  // namespace

WorstCaseAdversary::WorstCaseAdversary(const Scenario& s, std::vector<int> indices)
    : indices_(std::move(indices)) {
  const MaliciousAgent& first = s.malicious[indices_.front()];
  objective_ = first.objective;
  horizon_ = first.horizon;
  for (int index : indices_) {
    const MaliciousAgent& m = s.malicious[index];
    if (m.objective != objective_ || m.horizon != horizon_) {
      throw InputError(fmt::format("malicious.{}", m.agent + 1),
                       fmt::format("the worst-case agents collude and need one objective and one "
                                   "horizon; agent {} has others than agent {}",
                                   m.agent + 1, first.agent + 1));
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
std::vector<std::vector<Rational>> WorstCaseAdversary::Candidates(const ExactEngine& engine) const {
  const Scenario& s = engine.scenario();
  const std::vector<std::vector<SampleEvent>> events = PredictSamples(engine);
  const std::vector<Rational> normal = NormalPositions(engine);
  std::vector<std::vector<Rational>> out;
  long combinations = 1;
  for (int index : indices_) {
    const int m = s.malicious[index].agent;
    std::vector<Rational> hat = {safe_lo_, safe_hi_, MinOf(normal), MaxOf(normal),
                                 engine.position_hat(m, engine.k())};
    for (const SampleEvent& e : events[index]) {
      const std::optional<Rational> up = KeptEnd(e, m, 1), down = KeptEnd(e, m, -1);
      if (up) hat.push_back(*up);
      if (down) hat.push_back(*down);
      if (up && down) hat.push_back((*up + *down) / 2);
    }
    std::sort(hat.begin(), hat.end());
    hat.erase(std::unique(hat.begin(), hat.end()), hat.end());
    for (Rational& x : hat) x += s.delta[m];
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
Rational WorstCaseAdversary::Score(const ExactEngine& engine,
                                   const std::vector<Rational>& next) const {
  ExactEngine ahead = engine;
  ExtremesWindow window(window_);
  std::vector<Rational> before = NormalPositions(ahead);
  window.Push(before);
  Rational previous_v = window.V();
  Rational slowest = 1;
  for (int l = 0; l <= horizon_; ++l) {
    ahead.Step(next);
    window.Push(NormalPositions(ahead));
    const Rational v = window.V();
    const Rational ratio = previous_v == 0 ? Rational(1) : v / previous_v;
    if (l == 0 || ratio < slowest) slowest = ratio;
    previous_v = v;
  }
  switch (objective_) {
    case AttackObjective::kSpread:
      return window.V();
    case AttackObjective::kBias:
      return Abs(Mean(NormalPositions(ahead)) - initial_mean_);
    case AttackObjective::kRate:
      return slowest;
  }
  return 0;
}

void WorstCaseAdversary::Choose(const ExactEngine& engine, std::vector<Rational>& next) {
  const std::vector<std::vector<Rational>> candidates = Candidates(engine);
  std::vector<size_t> at(indices_.size(), 0);
  std::optional<Rational> best_score;
  std::vector<Rational> best = next;
  std::vector<Rational> trial = next;
  while (true) {
    for (size_t a = 0; a < indices_.size(); ++a) trial[indices_[a]] = candidates[a][at[a]];
    const Rational score = Score(engine, trial);
    if (!best_score || score > *best_score) {
      best_score = score;
      best = trial;
    }
    // Next combination, the last agent's candidate varying fastest.
    size_t a = indices_.size();
    while (a > 0 && ++at[a - 1] == candidates[a - 1].size()) at[--a] = 0;
    if (a == 0) break;
  }
  next = std::move(best);
}

}  // namespace dpmsr
