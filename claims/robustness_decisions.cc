#include "claims/robustness_decisions.h"

#include <algorithm>
#include <functional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

namespace dpmsr {

int LiteralSMax(const Digraph& g, int r) {
  const int n = g.num_agents();
  int best = n;
  std::vector<int> side(n, 0);  // 0 outside, 1 in S1, 2 in S2
  std::function<void(int)> visit = [&](int i) {
    if (i < n) {
      for (int s = 0; s < 3; ++s) {
        side[i] = s;
        visit(i + 1);
      }
      return;
    }
    int size[3] = {0, 0, 0}, reach[3] = {0, 0, 0};
    for (int a = 0; a < n; ++a) {
      ++size[side[a]];
      if (side[a] == 0) continue;
      int outside = 0;
      for (int j : g.in_neighbours(a)) outside += side[j] != side[a];
      if (outside >= r) ++reach[side[a]];
    }
    if (size[1] == 0 || size[2] == 0) return;
    if (reach[1] == size[1] || reach[2] == size[2]) return;
    best = std::min(best, reach[1] + reach[2]);
  };
  visit(0);
  return best;
}

int CeilHalf(int n) { return (n + 1) / 2; }

std::vector<int> Profile(const Digraph& g) {
  RobustnessOptions o;
  o.algorithm = RobustnessAlgorithm::kBranchAndBound;
  return ComputeProfile(g, o).s_upper;
}

int MaxR(const std::vector<int>& s_max) {
  int r = 0;
  while (r < static_cast<int>(s_max.size()) && s_max[r] >= 1) ++r;
  return r;
}

std::string AgentSet(const std::vector<int>& agents) {
  std::vector<int> one_based;
  for (int a : agents) one_based.push_back(a + 1);
  return fmt::format("{{{}}}", fmt::join(one_based, ","));
}

std::string Describe(const Digraph& g) {
  const int n = g.num_agents();
  if (n > 1 && g.num_edges() == n * (n - 1)) return fmt::format("K{}", n);
  std::vector<std::string> edges;
  for (const Edge& e : g.edges()) edges.push_back(fmt::format("{}->{}", e.from + 1, e.to + 1));
  return fmt::format("the digraph on {} agent{} with {}", n, n == 1 ? "" : "s",
                     edges.empty()       ? "no edge"
                     : edges.size() == 1 ? "edge " + edges[0]
                                         : fmt::format("edges {}", fmt::join(edges, ", ")));
}

Digraph Without(const Digraph& g, const Edge& drop) {
  std::vector<Edge> edges;
  for (const Edge& e : g.edges()) {
    if (!(e == drop)) edges.push_back(e);
  }
  return Digraph(g.num_agents(), edges);
}

std::string PairJson(const RobustnessPair& p, int s) {
  const auto one_based = [](const std::vector<int>& v) {
    std::vector<int> w;
    for (int a : v) w.push_back(a + 1);
    return w;
  };
  nlohmann::json j = {{"not robust", {{"r", p.r}, {"s", s}}},
                      {"S1", one_based(p.s1)},
                      {"S2", one_based(p.s2)},
                      {"X1", one_based(p.x1)},
                      {"X2", one_based(p.x2)}};
  return j.dump(1) + "\n";
}

CertifiedDecision DecideAndCertify(const Digraph& g, int r, int s) {
  RobustnessOptions o;
  o.algorithm = RobustnessAlgorithm::kBranchAndBound;
  const RobustnessDecision d = DecideRobustness(g, r, s, o);
  if (d.verdict == Verdict::kRobust) return {true, fmt::format("({},{})-robust", r, s)};
  const RobustnessPair& p = *d.certificate;
  const std::string problem = CheckCertificate(g, r, s, p);
  return {false, fmt::format(
                     "not ({},{})-robust: S1 = {}, S2 = {}, X1 = {}, X2 = {}, cost {} < {} ({})", r,
                     s, AgentSet(p.s1), AgentSet(p.s2), AgentSet(p.x1), AgentSet(p.x2), p.cost(), s,
                     problem.empty() ? "the certificate checker accepts it" : problem)};
}

}  // namespace dpmsr
