#include "adversaries/necessity.h"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {

NecessityAttack BuildNecessityAttack(const Digraph& g, int f, const Rational& T,
                                     const Rational& alpha, int64_t steps,
                                     const RobustnessOptions& options) {
  const int n = g.num_agents();
  if (f < 0 || f + 1 > n) {
    throw InputError("f", fmt::format("must be in 0..{} for {} agents, got {}", n - 1, n, f));
  }
  const RobustnessDecision decision = DecideRobustness(g, f + 1, f + 1, options);
  if (decision.verdict == Verdict::kRobust) {
    throw InputError("graph",
                     fmt::format("is ({0},{0})-robust: no pair of sets refutes it, so the "
                                 "necessity attack of Theorem NecSufSynch does not exist (the "
                                 "theorem then promises resilient consensus)",
                                 f + 1));
  }
  if (decision.verdict == Verdict::kUndecided) {
    throw InputError("graph", fmt::format("({0},{0})-robustness was not decided in time", f + 1));
  }
  NecessityAttack attack;
  attack.certificate = *decision.certificate;
  attack.a = 0;
  attack.b = 10;
  Scenario& s = attack.scenario;
  s.graph = g;
  s.T = T;
  s.alpha = alpha;
  s.f = f;
  s.steps = steps;
  s.x0.assign(n, Rational(0));
  s.v0.assign(n, Rational(0));
  s.delta.assign(n, Rational(0));
  s.updates.assign(n, UpdateSchedule{});
  const RobustnessPair& c = attack.certificate;
  auto in = [](const std::vector<int>& set, int i) {
    return std::find(set.begin(), set.end(), i) != set.end();
  };
  std::vector<int> rest;
  for (int i = 0; i < n; ++i) {
    if (in(c.s1, i)) {
      s.x0[i] = attack.a;
    } else if (in(c.s2, i)) {
      s.x0[i] = attack.b;
    } else {
      rest.push_back(i);
    }
  }
  for (size_t q = 0; q < rest.size(); ++q) {
    s.x0[rest[q]] = attack.a + (attack.b - attack.a) * Rational(static_cast<long>(q) + 1,
                                                                static_cast<long>(rest.size()) + 1);
  }
  std::vector<int> malicious = c.x1;
  malicious.insert(malicious.end(), c.x2.begin(), c.x2.end());
  std::sort(malicious.begin(), malicious.end());
  for (int m : malicious) {
    MaliciousAgent agent;
    agent.agent = m;
    agent.strategy = MaliciousAgent::Strategy::kNecessity;
    s.malicious.push_back(agent);
  }
  return attack;
}

}  // namespace dpmsr
