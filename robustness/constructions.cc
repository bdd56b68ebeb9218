#include "robustness/constructions.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "model/random.h"

namespace dpmsr {
namespace {

void AddComplete(std::vector<Edge>& edges, int first, int count) {
  for (int i = first; i < first + count; ++i) {
    for (int j = first; j < first + count; ++j) {
      if (i != j) edges.push_back({j, i});
    }
  }
}

}  // namespace

Digraph CompleteGraph(int n) {
  if (n < 1) throw std::invalid_argument(fmt::format("n must be >= 1, got {}", n));
  std::vector<Edge> edges;
  AddComplete(edges, 0, n);
  return Digraph(n, std::move(edges));
}

Digraph Fig1Graph() {
  const int kEdges[][2] = {{1, 2}, {1, 4}, {1, 5}, {2, 1}, {2, 3}, {2, 4},
                           {2, 5}, {4, 1}, {4, 2}, {4, 3}, {4, 5}, {5, 3}};
  std::vector<Edge> edges;
  for (const auto& e : kEdges) edges.push_back({e[0] - 1, e[1] - 1});
  return Digraph(5, std::move(edges));
}

PropositionWiring LiteralPropositionWiring(int f) {
  if (f < 1) throw std::invalid_argument(fmt::format("f must be >= 1, got {}", f));
  PropositionWiring w;
  std::vector<int> first2f(2 * f), firstf(f);
  for (int k = 0; k < 2 * f; ++k) first2f[k] = k;
  for (int k = 0; k < f; ++k) firstf[k] = k;
  w.g2_from_g1.assign(f, first2f);
  w.g3_from_g1.assign(f, firstf);
  return w;
}

Digraph PropositionGraph(int f, const PropositionWiring& w) {
  if (f < 1) throw std::invalid_argument(fmt::format("f must be >= 1, got {}", f));
  const int g1 = 0, g2 = 4 * f, g3 = 5 * f, g4 = 6 * f, n = 7 * f;
  auto check = [&](const std::vector<std::vector<int>>& lists, int size, const char* name) {
    if (static_cast<int>(lists.size()) != f) {
      throw std::invalid_argument(fmt::format("{} needs {} lists, got {}", name, f, lists.size()));
    }
    for (const auto& l : lists) {
      std::set<int> distinct(l.begin(), l.end());
      if (static_cast<int>(l.size()) != size || static_cast<int>(distinct.size()) != size ||
          *distinct.begin() < 0 || *distinct.rbegin() >= 4 * f) {
        throw std::invalid_argument(fmt::format(
            "{}: each list needs {} distinct agents of G1 (0..{})", name, size, 4 * f - 1));
      }
    }
  };
  check(w.g2_from_g1, 2 * f, "g2_from_g1");
  check(w.g3_from_g1, f, "g3_from_g1");
  std::vector<Edge> edges;
  AddComplete(edges, g1, 4 * f);
  AddComplete(edges, g2, f);
  AddComplete(edges, g3, f);
  AddComplete(edges, g4, f);
  for (int k = 0; k < f; ++k) {
    for (int j : w.g2_from_g1[k]) edges.push_back({g1 + j, g2 + k});
    for (int j : w.g3_from_g1[k]) edges.push_back({g1 + j, g3 + k});
    for (int j = 0; j < f; ++j) edges.push_back({g2 + j, g3 + k});
    for (int j = 0; j < 4 * f; ++j) edges.push_back({g1 + j, g4 + k});
    for (int j = 0; j < f; ++j) edges.push_back({g2 + j, g4 + k});
  }
  return Digraph(n, std::move(edges));
}

Digraph CirculantGraph(int n, int k) {
  if (k < 1 || 2 * k > n - 1) {
    throw std::invalid_argument(
        fmt::format("a circulant needs 1 <= k and 2k <= n - 1, got n = {}, k = {}", n, k));
  }
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i) {
    for (int d = 1; d <= k; ++d) {
      edges.push_back({(i + d) % n, i});
      edges.push_back({(i - d + n) % n, i});
    }
  }
  return Digraph(n, std::move(edges));
}

Digraph PreferentialAttachmentGraph(int n, int r, uint64_t seed) {
  if (r < 1 || n < 2 * r - 1) {
    throw std::invalid_argument(
        fmt::format("preferential attachment needs r >= 1 and n >= 2r - 1, got n = {}, "
                    "r = {}",
                    n, r));
  }
  Random rng(seed);
  const int m0 = 2 * r - 1;
  std::vector<Edge> edges;
  AddComplete(edges, 0, m0);
  std::vector<int> degree(n, 0);
  for (int v = 0; v < m0; ++v) degree[v] = m0 - 1;
  for (int v = m0; v < n; ++v) {
    std::set<int> chosen;
    while (static_cast<int>(chosen.size()) < r) {
      int64_t total = 0;
      for (int u = 0; u < v; ++u) {
        if (!chosen.count(u)) total += degree[u] + 1;
      }
      int64_t pick = static_cast<int64_t>(rng.Below(static_cast<uint64_t>(total)));
      for (int u = 0; u < v; ++u) {
        if (chosen.count(u)) continue;
        pick -= degree[u] + 1;
        if (pick < 0) {
          chosen.insert(u);
          break;
        }
      }
    }
    for (int u : chosen) {
      edges.push_back({u, v});
      edges.push_back({v, u});
      ++degree[u];
      ++degree[v];
    }
  }
  return Digraph(n, std::move(edges));
}

Digraph ErdosRenyiDigraph(int n, double p, uint64_t seed) {
  if (n < 1 || !(p >= 0 && p <= 1)) {
    throw std::invalid_argument(
        fmt::format("Erdos-Renyi needs n >= 1 and 0 <= p <= 1, got {}, {}", n, p));
  }
  Random rng(seed);
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j && rng.Unit() < p) edges.push_back({j, i});
    }
  }
  return Digraph(n, std::move(edges));
}

}  // namespace dpmsr
