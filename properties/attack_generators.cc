#include "properties/attack_generators.h"

#include <algorithm>
#include <vector>

#include "model/validation.h"
#include "properties/generators.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

Digraph Dense(int n, int percent) {
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j && *rc::gen::inRange(0, 100) < percent) edges.push_back({j, i});
    }
  }
  return Digraph(n, edges);
}

// Ascending distinct times in 0..max_steps, each with probability 1/4.
rc::Gen<std::vector<int64_t>> genOmitTimes(int max_steps) {
  return rc::gen::exec([max_steps] {
    std::vector<int64_t> times;
    for (int64_t k = 0; k <= max_steps; ++k) {
      if (*rc::gen::inRange(0, 4) == 0) times.push_back(k);
    }
    return times;
  });
}

}  // namespace

rc::Gen<Digraph> genRobustDigraph(int f, int r, int s, int max_agents) {
  return rc::gen::exec([=] {
    // K_{2r-1} is the smallest r-robust graph.
    const int n =
        *rc::gen::inRange(std::min(std::max(2 * f + 2, 2 * r - 1), max_agents), max_agents + 1);
    const Digraph g = Dense(n, *rc::gen::element(85, 95, 100));
    RC_PRE(IsRobust(g, r, s));
    return g;
  });
}

rc::Gen<Digraph> genJustBelowDigraph(int f, int max_agents) {
  return rc::gen::exec([=] {
    const int n = *rc::gen::inRange(std::min(2 * f + 2, max_agents), max_agents + 1);
    if (*rc::gen::arbitrary<bool>()) {
      const Digraph g = Dense(n, *rc::gen::element(20, 40));
      RC_PRE(!IsRobust(g, f + 1, f + 1));
      return g;
    }
    Digraph g = Dense(n, 100);
    std::vector<Edge> edges = g.edges();
    while (true) {
      RC_PRE(!edges.empty());
      const size_t drop = *rc::gen::inRange<size_t>(0, edges.size());
      std::vector<Edge> fewer = edges;
      fewer.erase(fewer.begin() + static_cast<long>(drop));
      const Digraph h(n, fewer);
      if (!IsRobust(h, f + 1, f + 1)) return h;
      edges = std::move(fewer);
    }
  });
}

rc::Gen<MaliciousAgent> genAdversary() {
  using S = MaliciousAgent::Strategy;
  return rc::gen::exec([] {
    MaliciousAgent a;
    a.strategy =
        *rc::gen::element(S::kConstant, S::kRandom, S::kInsideTrim, S::kTwoFaced, S::kWorstCase);
    switch (a.strategy) {
      case S::kConstant:
        a.value = *genDyadic(40, 3);
        break;
      case S::kRandom:
        a.lo = *genDyadic(40, 3);
        a.hi = a.lo + *rc::gen::inRange(0, 80);
        a.seed = *rc::gen::inRange<uint64_t>(0, 1000);
        break;
      case S::kInsideTrim:
        a.side = *rc::gen::element(1, -1);
        break;
      case S::kWorstCase:
        a.objective = *rc::gen::element(AttackObjective::kSpread, AttackObjective::kBias,
                                        AttackObjective::kRate);
        a.horizon = 1;
        break;
      default:
        break;
    }
    return a;
  });
}

rc::Gen<Scenario> genAttackScenario(const Digraph& g, const AttackShape& shape) {
  return rc::gen::exec([g, shape] {
    // The gains and the law of a generated scenario, on this graph.
    ScenarioShape base;
    base.min_agents = base.max_agents = g.num_agents();
    Scenario s = *genScenario(base);
    s.graph = g;
    s.f = shape.f;
    s.model = MaliciousModel::kFTotal;
    s.algorithm = Algorithm::kDpMsr;
    s.weights = WeightPolicy::kKept;
    s.edge_weights.clear();
    s.delays.clear();
    s.edge_sets.clear();
    s.edge_set_period = 0;
    s.history.clear();
    s.tau = 0;
    const int n = g.num_agents();
    s.updates.assign(n, UpdateSchedule{});
    s.delta.assign(n, Rational(0));
    s.steps = *rc::gen::inRange(1, shape.max_steps + 1);
    MaliciousAgent strategy = *genAdversary();
    // Asynchronous worst-case searches choose the timing themselves half
    // the time (then no schedule is drawn below).
    if (shape.asynchronous && strategy.strategy == MaliciousAgent::Strategy::kWorstCase) {
      strategy.adversarial_timing = *rc::gen::arbitrary<bool>();
    }
    std::vector<int> agents(n);
    for (int i = 0; i < n; ++i) agents[i] = i;
    for (int q = 0; q < n; ++q) std::swap(agents[q], agents[*rc::gen::inRange(q, n)]);
    s.model = shape.model;
    s.malicious.clear();
    for (int m : agents) {
      if (static_cast<int>(s.malicious.size()) == n - 1) break;
      if (shape.model == MaliciousModel::kFTotal &&
          static_cast<int>(s.malicious.size()) == shape.f) {
        break;
      }
      MaliciousAgent a = strategy;
      a.agent = m;
      if (shape.omissions) a.omit_times = *genOmitTimes(shape.max_steps);
      Scenario trial = s;
      trial.malicious.push_back(a);
      std::sort(trial.malicious.begin(), trial.malicious.end(),
                [](const MaliciousAgent& x, const MaliciousAgent& y) { return x.agent < y.agent; });
      if (shape.model == MaliciousModel::kFLocal && !ModelWarnings(trial).empty()) continue;
      s.malicious = std::move(trial.malicious);
    }
    if (shape.time_varying) {
      const int h = *rc::gen::inRange(2, 4);
      std::vector<std::vector<Edge>> pieces(h);
      for (const Edge& e : g.edges()) pieces[*rc::gen::inRange(0, h)].push_back(e);
      for (int p = 0; p < h; ++p) s.edge_sets.push_back({p, Digraph(n, pieces[p])});
      s.edge_set_period = h;
      s.tau = h;
      return s;
    }
    if (shape.asynchronous) {
      s.tau = *rc::gen::inRange(1, 4);
      if (strategy.adversarial_timing) return s;
      for (int i = 0; i < n; ++i) {
        if (s.IsMalicious(i)) continue;
        const int64_t period = *rc::gen::inRange<int64_t>(1, s.tau + 2);
        s.updates[i].kind = UpdateSchedule::Kind::kPeriodic;
        s.updates[i].period = period;
        s.updates[i].offset = *rc::gen::inRange<int64_t>(0, period);
      }
    }
    return s;
  });
}

}  // namespace dpmsr
