#include "robustness/removal.h"

#include <algorithm>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {
namespace {

std::vector<int> MapBack(const std::vector<int>& agents, const std::vector<int>& kept) {
  std::vector<int> out;
  for (int a : agents) out.push_back(kept[a]);
  std::sort(out.begin(), out.end());
  return out;
}

// The certificate that G - F is not r-robust, in the agents of G.
std::optional<RobustnessPair> Refutation(const Digraph& g, const std::vector<int>& removed, int r) {
  std::vector<int> kept;
  const Digraph rest = WithoutAgents(g, removed, kept);
  RobustnessOptions options;
  options.algorithm = RobustnessAlgorithm::kBranchAndBound;
  const RobustnessDecision d = DecideRobustness(rest, r, 1, options);
  if (d.verdict != Verdict::kNotRobust) return std::nullopt;
  RobustnessPair pair;
  pair.r = r;
  pair.s1 = MapBack(d.certificate->s1, kept);
  pair.s2 = MapBack(d.certificate->s2, kept);
  pair.x1 = MapBack(d.certificate->x1, kept);
  pair.x2 = MapBack(d.certificate->x2, kept);
  return pair;
}

}  // namespace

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

std::optional<RemovalRefutation> FindNonRobustRemoval(const Digraph& g, int f, int r) {
  const int n = g.num_agents();
  if (f < 0 || f + 1 > n) {
    throw InputError("f", fmt::format("must be in 0..{} for {} agents, got {}", n - 1, n, f));
  }
  if (r < 1) throw InputError("r", fmt::format("must be at least 1, got {}", r));
  std::optional<RemovalRefutation> found;
  std::vector<int> set;
  auto search = [&](auto&& self, int from, int size) -> void {
    if (found) return;
    if (static_cast<int>(set.size()) == size) {
      if (n - size < 2) return;  // two nonempty sets need two agents
      if (std::optional<RobustnessPair> pair = Refutation(g, set, r)) {
        found = RemovalRefutation{.removed = set, .certificate = *pair};
      }
      return;
    }
    for (int a = from; a < n && !found; ++a) {
      set.push_back(a);
      self(self, a + 1, size);
      set.pop_back();
    }
  };
  for (int size = 0; size <= f && !found; ++size) search(search, 0, size);
  return found;
}

}  // namespace dpmsr
