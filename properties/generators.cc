#include "properties/generators.h"

#include <algorithm>
#include <fstream>
#include <iostream>

#include "model/scenario_json.h"

namespace dpmsr {
namespace {

struct Gains {
  int t_num, t_den, alpha_num, alpha_den;
};
// Dyadic (T, alpha) with 1 + T^2/2 <= alpha T <= 2 - T^2/2, both ends of the
// condition included: T = 1/2, alpha T = 9/8 is the lower boundary.
constexpr Gains kGains[] = {{1, 2, 3, 1}, {1, 4, 5, 1}, {1, 4, 6, 1},
                            {1, 2, 5, 2}, {1, 2, 9, 4}, {1, 8, 12, 1}};

std::vector<Rational> Draw(const rc::Gen<Rational>& g, int count) {
  std::vector<Rational> out;
  for (int q = 0; q < count; ++q) out.push_back(*g);
  return out;
}

// Largest gap between consecutive update times in [0, steps] minus one: the
// longest a held sample ages beyond its delay.
int64_t LongestHold(const UpdateSchedule& u, int64_t steps) {
  int64_t last = 0, longest = 0;
  for (int64_t k = 1; k < steps; ++k) {
    if (u.IsUpdateTime(k)) {
      longest = std::max(longest, k - 1 - last);
      last = k;
    }
  }
  return std::max(longest, steps - 1 - last);
}

}  // namespace

rc::Gen<Rational> genDyadic(int range, int bits) {
  return rc::gen::oneOf(rc::gen::map(rc::gen::inRange(-1, 2), [](int v) { return Rational(v); }),
                        rc::gen::map(rc::gen::inRange(-(range << bits), (range << bits) + 1),
                                     [bits](int v) { return Rational(v, 1L << bits); }));
}

rc::Gen<Digraph> genDigraph(int n) {
  return rc::gen::exec([n] {
    const int density = *rc::gen::element(30, 60, 100);
    std::vector<Edge> edges;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i != j && *rc::gen::inRange(0, 100) < density) edges.push_back({j, i});
      }
    }
    return Digraph(n, edges);
  });
}

rc::Gen<Digraph> genGroupedDigraph(int n, int lanes) {
  return rc::gen::exec([n, lanes] {
    std::vector<Edge> edges;
    auto degree_draw = [n] {
      switch (*rc::gen::inRange(0, 4)) {
        case 0:
          return n - 1;
        case 1:
          return *rc::gen::inRange(n / 2, n);
        default:
          return *rc::gen::inRange(0, n);
      }
    };
    for (int first = 0; first < n; first += lanes) {
      const bool mixed = *rc::gen::inRange(0, 4) == 0;
      const int shared = degree_draw();
      for (int i = first; i < std::min(n, first + lanes); ++i) {
        const int degree = mixed ? degree_draw() : shared;
        // `degree` distinct in-neighbours other than i: a random subset of
        // the others by a partial Fisher-Yates shuffle.
        std::vector<int> others;
        for (int j = 0; j < n; ++j) {
          if (j != i) others.push_back(j);
        }
        for (int q = 0; q < degree; ++q) {
          std::swap(others[q], others[*rc::gen::inRange<size_t>(q, others.size())]);
          edges.push_back({others[q], i});
        }
      }
    }
    return Digraph(n, edges);
  });
}

namespace {

// The draws of genScenario, in the order it makes them (a seed replays the
// same scenario only if the order stays). Each is called inside its
// rc::gen::exec and fills one part of `s`.

// T and alpha, f, the control law and the weights.
void DrawGainsAndLaw(Scenario& s, const ScenarioShape& shape) {
  const Gains g = *rc::gen::elementOf(std::vector<Gains>(std::begin(kGains), std::end(kGains)));
  s.T = Rational(g.t_num, g.t_den);
  s.alpha = Rational(g.alpha_num, g.alpha_den);
  s.f = *rc::gen::inRange(0, shape.max_f + 1);
  s.algorithm = *rc::gen::inRange(0, 5) == 0 ? Algorithm::kConventional : Algorithm::kDpMsr;
  s.weights =
      *rc::gen::element(WeightPolicy::kKept, WeightPolicy::kDegree, WeightPolicy::kExplicit);
  if (s.weights == WeightPolicy::kExplicit) {
    for (const Edge& e : s.graph.edges()) {
      // c / (4 d_i) with c in 1..3 keeps a_ij in (0, 1) and sum_j a_ij < 1.
      s.edge_weights.push_back(Rational(*rc::gen::inRange(1, 4), 4 * s.graph.in_degree(e.to)));
    }
  }
}

// At most f malicious agents (at most n - 1), at random, with 1..3
// positions often far outside the normal range; omissions when
// asynchronous.
void DrawMalicious(Scenario& s, const ScenarioShape& shape) {
  const int n = s.num_agents();
  const int n_malicious = *rc::gen::inRange(0, std::min(s.f, n - 1) + 1);
  std::vector<int> agents(n);
  for (int i = 0; i < n; ++i) agents[i] = i;
  agents = *rc::gen::exec([agents] {
    std::vector<int> shuffled = agents;
    for (size_t q = shuffled.size(); q > 1; --q)
      std::swap(shuffled[q - 1], shuffled[*rc::gen::inRange<size_t>(0, q)]);
    return shuffled;
  });
  std::sort(agents.begin(), agents.begin() + n_malicious);
  for (int m = 0; m < n_malicious; ++m) {
    MaliciousAgent a;
    a.agent = agents[m];
    a.positions = Draw(genDyadic(64, 2), *rc::gen::inRange(1, 4));  // often far outside
    if (shape.asynchronous && *rc::gen::inRange(0, 3) == 0) {
      for (int64_t k = 0; k < s.steps; ++k) {
        if (*rc::gen::inRange(0, 3) == 0) a.omit_times.push_back(k);
      }
    }
    s.malicious.push_back(a);
  }
}

// Each normal agent updates at every step, periodically or at listed times.
void DrawSchedules(Scenario& s) {
  for (int i = 0; i < s.num_agents(); ++i) {
    if (s.IsMalicious(i)) continue;
    UpdateSchedule& u = s.updates[i];
    switch (*rc::gen::inRange(0, 3)) {
      case 0:
        break;
      case 1:
        u.kind = UpdateSchedule::Kind::kPeriodic;
        u.period = *rc::gen::inRange(1, 5);
        u.offset = *rc::gen::inRange<int64_t>(0, u.period);
        break;
      default:
        u.kind = UpdateSchedule::Kind::kTimes;
        for (int64_t k = 1; k < s.steps; ++k) {
          if (*rc::gen::inRange(0, 2) == 0) u.times.push_back(k);
        }
    }
  }
}

// Delays on about half of the edges, constant or cycling; returns the
// largest.
int64_t DrawDelays(Scenario& s, const ScenarioShape& shape) {
  int64_t max_delay = 0;
  for (const Edge& e : s.graph.edges()) {
    if (*rc::gen::inRange(0, 2) == 0) continue;
    EdgeDelay d{e, {}};
    const int length = *rc::gen::inRange(1, 4);
    for (int q = 0; q < length; ++q) {
      d.delays.push_back(*rc::gen::inRange(0, shape.max_delay + 1));
      max_delay = std::max(max_delay, d.delays.back());
    }
    s.delays.push_back(d);
  }
  std::sort(s.delays.begin(), s.delays.end(),
            [](const EdgeDelay& a, const EdgeDelay& b) { return a.edge < b.edge; });
  return max_delay;
}

// Half of the time, 2..3 pieces of random subgraphs, sometimes periodic.
void DrawEdgeSets(Scenario& s) {
  if (*rc::gen::inRange(0, 2) != 0) return;
  const int pieces = *rc::gen::inRange(2, 4);
  for (int p = 0; p < pieces; ++p) {
    std::vector<Edge> subset;
    for (const Edge& e : s.graph.edges()) {
      if (*rc::gen::inRange(0, 3) != 0) subset.push_back(e);
    }
    s.edge_sets.push_back({p == 0 ? 0 : s.edge_sets.back().from + *rc::gen::inRange(1, 4),
                           Digraph(s.num_agents(), subset)});
  }
  if (*rc::gen::inRange(0, 2) == 0)
    s.edge_set_period = s.edge_sets.back().from + *rc::gen::inRange(1, 3);
}

// tau covering every effective delay (the longest hold plus the largest
// delay), and the history x[-1..-tau], often x0 repeated.
void SetTauAndHistory(Scenario& s, int64_t max_delay, const rc::Gen<Rational>& value) {
  for (int i = 0; i < s.num_agents(); ++i) {
    if (!s.IsMalicious(i)) s.tau = std::max(s.tau, LongestHold(s.updates[i], s.steps) + max_delay);
  }
  s.tau = std::max(s.tau, max_delay);
  for (int64_t l = 0; l < s.tau; ++l) {
    s.history.push_back(*rc::gen::inRange(0, 2) == 0 ? s.x0 : Draw(value, s.num_agents()));
  }
}

}  // namespace

rc::Gen<Scenario> genScenario(const ScenarioShape& shape) {
  return rc::gen::exec([shape] {
    Scenario s;
    const int n = *rc::gen::inRange(shape.min_agents, shape.max_agents + 1);
    s.graph = shape.group_lanes > 0 ? *genGroupedDigraph(n, shape.group_lanes) : *genDigraph(n);
    DrawGainsAndLaw(s, shape);
    const rc::Gen<Rational> value = genDyadic(8, 2);
    s.x0 = Draw(value, n);
    s.v0 = Draw(value, n);
    s.delta = *rc::gen::inRange(0, 4) == 0 ? Draw(value, n) : std::vector<Rational>(n, Rational(0));
    s.steps = *rc::gen::inRange(1, shape.max_steps + 1);
    s.updates.assign(n, UpdateSchedule{});
    DrawMalicious(s, shape);
    int64_t max_delay = 0;
    if (shape.asynchronous) {
      DrawSchedules(s);
      max_delay = DrawDelays(s, shape);
    }
    if (shape.time_varying) DrawEdgeSets(s);
    SetTauAndHistory(s, max_delay, value);
    return s;
  });
}

void showValue(const Scenario& scenario, std::ostream& os) { os << ToJson(scenario); }

void SaveCounterexample(const Scenario& scenario, const std::string& property) {
  const std::string path = "counterexample-" + property + ".json";
  std::ofstream(path) << ToJson(scenario) << "\n";
  std::cerr << "counterexample written to " << path << " (rerun: dpmsr simulate " << path << ")\n";
}

}  // namespace dpmsr
