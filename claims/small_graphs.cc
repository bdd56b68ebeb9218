#include "claims/small_graphs.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace dpmsr {
namespace {

void RequireSmall(int n, int limit) {
  if (n < 1 || n > limit)
    throw std::invalid_argument(fmt::format("small graphs: n = {} not in 1..{}", n, limit));
}

uint64_t Mask(int n, const std::vector<Edge>& edges, const std::vector<int>& relabel) {
  uint64_t m = 0;
  for (const Edge& e : edges) m |= uint64_t{1} << (relabel[e.from] * n + relabel[e.to]);
  return m;
}

Digraph FromMask(int n, uint64_t mask) {
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if ((mask >> (i * n + j)) & 1) edges.push_back({i, j});
    }
  }
  return Digraph(n, edges);
}

// Every labelled graph whose edges are a subset of `slots` (each slot one or
// two directed edges), reduced to one per canonical form.
std::vector<Digraph> Family(int n, const std::vector<std::vector<Edge>>& slots) {
  std::set<uint64_t> forms;
  for (uint64_t subset = 0; subset < (uint64_t{1} << slots.size()); ++subset) {
    std::vector<Edge> edges;
    for (size_t s = 0; s < slots.size(); ++s) {
      if ((subset >> s) & 1) edges.insert(edges.end(), slots[s].begin(), slots[s].end());
    }
    forms.insert(CanonicalForm(Digraph(n, edges)));
  }
  std::vector<Digraph> graphs;
  for (uint64_t m : forms) graphs.push_back(FromMask(n, m));
  return graphs;
}

}  // namespace

uint64_t CanonicalForm(const Digraph& g) {
  const int n = g.num_agents();
  RequireSmall(n, kMaxSmallGraphAgents);
  const std::vector<Edge> edges = g.edges();
  std::vector<int> relabel(n);
  std::iota(relabel.begin(), relabel.end(), 0);
  uint64_t best = Mask(n, edges, relabel);
  while (std::next_permutation(relabel.begin(), relabel.end()))
    best = std::min(best, Mask(n, edges, relabel));
  return best;
}

std::vector<Digraph> AllDigraphs(int n) {
  RequireSmall(n, 4);
  std::vector<std::vector<Edge>> slots;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j) slots.push_back({{i, j}});
    }
  }
  return Family(n, slots);
}

std::vector<Digraph> AllGraphs(int n) {
  RequireSmall(n, kMaxSmallGraphAgents);
  std::vector<std::vector<Edge>> slots;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) slots.push_back({{i, j}, {j, i}});
  }
  return Family(n, slots);
}

}  // namespace dpmsr
