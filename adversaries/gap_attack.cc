#include "adversaries/gap_attack.h"

#include <algorithm>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {
namespace {

// G - F on the agents of V \ F in ascending order; `kept` maps its agents
// back to those of G.
Digraph WithoutAgents(const Digraph& g, const std::vector<int>& removed, std::vector<int>& kept) {
  const int n = g.num_agents();
  std::vector<int> index(n, -1);
  kept.clear();
  for (int i = 0; i < n; ++i) {
    if (std::find(removed.begin(), removed.end(), i) == removed.end()) {
      index[i] = static_cast<int>(kept.size());
      kept.push_back(i);
    }
  }
  std::vector<Edge> edges;
  for (const Edge& e : g.edges()) {
    if (index[e.from] >= 0 && index[e.to] >= 0) edges.push_back({index[e.from], index[e.to]});
  }
  return Digraph(static_cast<int>(kept.size()), std::move(edges));
}

std::vector<int> MapBack(const std::vector<int>& agents, const std::vector<int>& kept) {
  std::vector<int> out;
  for (int a : agents) out.push_back(kept[a]);
  std::sort(out.begin(), out.end());
  return out;
}

// The certificate that G - F is not (f+1)-robust, in the agents of G.
std::optional<RobustnessPair> Refutation(const Digraph& g, const std::vector<int>& removed, int f) {
  std::vector<int> kept;
  const Digraph rest = WithoutAgents(g, removed, kept);
  RobustnessOptions options;
  options.algorithm = RobustnessAlgorithm::kBranchAndBound;
  const RobustnessDecision d = DecideRobustness(rest, f + 1, 1, options);
  if (d.verdict != Verdict::kNotRobust) return std::nullopt;
  RobustnessPair pair;
  pair.r = f + 1;
  pair.s1 = MapBack(d.certificate->s1, kept);
  pair.s2 = MapBack(d.certificate->s2, kept);
  pair.x1 = MapBack(d.certificate->x1, kept);
  pair.x2 = MapBack(d.certificate->x2, kept);
  return pair;
}

}  // namespace

std::optional<GapAttack> BuildGapAttack(const Digraph& g, int f, const Rational& T,
                                        const Rational& alpha, int64_t steps) {
  const int n = g.num_agents();
  if (f < 0 || f + 1 > n) {
    throw InputError("f", fmt::format("must be in 0..{} for {} agents, got {}", n - 1, n, f));
  }
  // F by size, then lexicographically; the first refutation wins.
  std::optional<GapAttack> attack;
  std::vector<int> set;
  auto search = [&](auto&& self, int from, int size) -> void {
    if (attack) return;
    if (static_cast<int>(set.size()) == size) {
      if (n - size < 2) return;  // two nonempty sets need two agents
      if (std::optional<RobustnessPair> pair = Refutation(g, set, f)) {
        attack = GapAttack{.scenario = {}, .malicious = set, .certificate = *pair, .a = 0, .b = 10};
      }
      return;
    }
    for (int a = from; a < n && !attack; ++a) {
      set.push_back(a);
      self(self, a + 1, size);
      set.pop_back();
    }
  };
  for (int size = 0; size <= f && !attack; ++size) search(search, 0, size);
  if (!attack) return std::nullopt;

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
