#include "adversaries/proposition_attack.h"

#include "robustness/constructions.h"

namespace dpmsr {

Scenario PropositionAttackScenario(int f, int64_t steps) {
  Scenario s;
  s.graph = PropositionGraph(f, LiteralPropositionWiring(f));
  const int n = s.graph.num_agents();
  const int g2 = 4 * f, g3 = 5 * f, g4 = 6 * f;
  const Rational a = 0, c = 5, b = 10;
  s.T = Rational(3, 10);
  s.alpha = Rational(367, 100);
  s.f = f;
  s.steps = steps;
  s.tau = 1;
  s.x0.assign(n, c);
  s.v0.assign(n, Rational(0));
  s.delta.assign(n, Rational(0));
  s.updates.assign(n, UpdateSchedule{});
  for (int i = g3; i < g4; ++i) s.x0[i] = a;
  for (int i = g4; i < n; ++i) s.x0[i] = b;
  for (int i = g2; i < g3; ++i) s.x0[i] = a;  // even time 0
  std::vector<Rational> before = s.x0;        // x[-1]
  for (int i = g2; i < g3; ++i) before[i] = b;
  s.history = {before};
  for (int m = g2; m < g3; ++m) {
    MaliciousAgent agent;
    agent.agent = m;
    agent.positions = {b, a};  // x_m[1] = b, x_m[2] = a, ...
    s.malicious.push_back(agent);
    for (int i = g3; i < g4; ++i) s.delays.push_back({{m, i}, {0, 1}});
    for (int i = g4; i < n; ++i) s.delays.push_back({{m, i}, {1, 0}});
  }
  return s;
}

}  // namespace dpmsr
