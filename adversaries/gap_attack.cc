#include "adversaries/gap_attack.h"

#include <algorithm>

#include "robustness/removal.h"

namespace dpmsr {

std::optional<GapAttack> BuildGapAttack(const Digraph& g, int f, const Rational& T,
                                        const Rational& alpha, int64_t steps) {
  const int n = g.num_agents();
  const std::optional<RemovalRefutation> refutation = FindNonRobustRemoval(g, f, f + 1);
  if (!refutation) return std::nullopt;
  std::optional<GapAttack> attack = GapAttack{.scenario = {},
                                              .malicious = refutation->removed,
                                              .certificate = refutation->certificate,
                                              .a = 0,
                                              .b = 10};
  Scenario& s = attack->scenario;
  const RobustnessPair& c = attack->certificate;
  const Rational& a = attack->a;
  const Rational& b = attack->b;
  auto in = [](const std::vector<int>& v, int i) {
    return std::find(v.begin(), v.end(), i) != v.end();
  };
  s.graph = g;
  s.T = T;
  s.alpha = alpha;
  s.f = f;
  s.steps = steps;
  s.tau = 1;
  s.x0.assign(n, Rational(0));
  s.v0.assign(n, Rational(0));
  s.delta.assign(n, Rational(0));
  s.updates.assign(n, UpdateSchedule{});
  std::vector<int> rest;
  for (int i = 0; i < n; ++i) {
    if (in(c.s1, i) || in(attack->malicious, i)) {
      s.x0[i] = a;  // the malicious agents: a at the even time 0
    } else if (in(c.s2, i)) {
      s.x0[i] = b;
    } else {
      rest.push_back(i);
    }
  }
  for (size_t q = 0; q < rest.size(); ++q) {
    s.x0[rest[q]] =
        a + (b - a) * Rational(static_cast<long>(q) + 1, static_cast<long>(rest.size()) + 1);
  }
  std::vector<Rational> before = s.x0;  // x[-1]
  for (int m : attack->malicious) before[m] = b;
  s.history = {before};
  for (int m : attack->malicious) {
    MaliciousAgent agent;
    agent.agent = m;
    agent.positions = {b, a};  // x_m[1] = b, x_m[2] = a, ...
    s.malicious.push_back(agent);
    for (int i = 0; i < n; ++i) {
      if (!g.HasEdge(m, i)) continue;
      if (in(c.s1, i)) s.delays.push_back({{m, i}, {0, 1}});
      if (in(c.s2, i)) s.delays.push_back({{m, i}, {1, 0}});
    }
  }
  std::sort(s.delays.begin(), s.delays.end(),
            [](const EdgeDelay& x, const EdgeDelay& y) { return x.edge < y.edge; });
  return attack;
}

}  // namespace dpmsr
