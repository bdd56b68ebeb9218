#include "adversaries/attack_setup.h"

#include <algorithm>

#include <fmt/format.h>

#include "adversaries/attack_run.h"
#include "adversaries/measures.h"
#include "model/input_error.h"
#include "model/interrupt.h"
#include "model/out_of_memory.h"
#include "model/random.h"
#include "model/validation.h"

namespace dpmsr {
namespace {

// C(n, k), or kMaxRatedSets + 1 once it exceeds kMaxRatedSets.
long CappedBinomial(int n, int k) {
  long c = 1;
  for (int q = 1; q <= k; ++q) {
    c = c * (n - k + q) / q;
    if (c > kMaxRatedSets) return kMaxRatedSets + 1;
  }
  return c;
}

}  // namespace

Scenario AttackScenario(const Digraph& g, int f, MaliciousModel model, int64_t steps,
                        uint64_t seed) {
  const int n = g.num_agents();
  Scenario s;
  s.graph = g;
  s.T = Rational(3, 10);
  s.alpha = Rational(367, 100);
  s.f = f;
  s.model = model;
  s.steps = steps;
  Random random(seed);
  const DyadicUniform uniform(0, 10);
  for (int i = 0; i < n; ++i) s.x0.push_back(uniform(random));
  s.v0.assign(n, Rational(0));
  s.delta.assign(n, Rational(0));
  s.updates.assign(n, UpdateSchedule{});
  return s;
}

void StaggerUpdates(Scenario& s, int64_t tau) {
  s.tau = tau;
  for (int i = 0; i < s.num_agents(); ++i) {
    if (s.IsMalicious(i)) continue;
    s.updates[i].kind = UpdateSchedule::Kind::kPeriodic;
    s.updates[i].period = tau + 1;
    s.updates[i].offset = i % (tau + 1);
  }
}

void SetMalicious(Scenario& s, const std::vector<int>& agents, const MaliciousAgent& strategy) {
  s.malicious.clear();
  std::vector<int> sorted = agents;
  std::sort(sorted.begin(), sorted.end());
  for (int m : sorted) {
    MaliciousAgent a = strategy;
    a.agent = m;
    s.malicious.push_back(a);
    s.updates[m] = UpdateSchedule{};
  }
}

void CheckMaliciousModel(const Scenario& s, const std::string& field) {
  for (const std::string& warning : ModelWarnings(s)) throw InputError(field, warning);
}

RatedSet WorstMaliciousSet(const Scenario& scenario, const MaliciousAgent& strategy,
                           int64_t rating_steps, const std::string& field) {
  const int n = scenario.num_agents();
  const int f = std::min(scenario.f, n - 1);
  const long count = CappedBinomial(n, f);
  if (count > kMaxRatedSets) {
    throw InputError(field, fmt::format("choosing the worst of the C({}, {}) sets of {} agents "
                                        "would rate more than {}: give --malicious",
                                        n, f, f, kMaxRatedSets));
  }
  RatedSet best;
  std::vector<int> set(f);
  for (int q = 0; q < f; ++q) set[q] = q;
  bool first = true;
  Activity activity("rating the candidate malicious sets");
  while (true) {
    StopIfInterrupted([&] {
      return fmt::format(
          "stopped while rating the candidate malicious sets ({} of {} rated), "
          "before the attack; no report",
          best.sets_rated, count);
    });
    activity.Update(
        fmt::format("rating candidate malicious set {} of {}", best.sets_rated + 1, count));
    Scenario s = scenario;
    SetMalicious(s, set, strategy);
    s.steps = std::min(s.steps, rating_steps);
    AttackRun run(std::move(s));
    ExtremesWindow window(static_cast<int>(run.scenario().tau) + 2);
    window.Push(NormalPositions(run.engine()));
    while (run.engine().k() < run.scenario().steps) {
      run.Step();
      window.Push(NormalPositions(run.engine()));
    }
    ++best.sets_rated;
    if (first || window.V() > best.rating) {
      best.agents = set;
      best.rating = window.V();
      first = false;
    }
    // Next f-subset of 0..n-1 in lexicographic order.
    int q = f - 1;
    while (q >= 0 && set[q] == n - f + q) --q;
    if (q < 0) break;
    ++set[q];
    for (int r = q + 1; r < f; ++r) set[r] = set[r - 1] + 1;
  }
  return best;
}

}  // namespace dpmsr
