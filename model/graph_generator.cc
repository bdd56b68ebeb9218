#include "model/graph_generator.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "model/exact_json.h"
#include "model/input_error.h"
#include "model/random.h"
#include "model/resource_limits.h"

namespace dpmsr {
namespace {

constexpr int64_t kMaxIndex = std::numeric_limits<int>::max();

}  // namespace

GraphGeneratorSpec ParseGraphGenerator(const nlohmann::json& spec) {
  internal::ReadObject(spec, "graph", {"generator", "agents", "k", "seed"},
                       {"generator", "agents", "k"});
  GraphGeneratorSpec out;
  out.generator = internal::ReadString(spec["generator"], "graph.generator");
  out.agents = internal::ReadInt(spec["agents"], "graph.agents");
  out.k = internal::ReadInt(spec["k"], "graph.k");
  if (spec.contains("seed")) out.seed = internal::ReadInt(spec["seed"], "graph.seed");
  return out;
}

Digraph GenerateGraph(const GraphGeneratorSpec& spec) {
  if (spec.generator != "k-in") {
    throw WrongType("graph.generator", "\"k-in\"", fmt::format("\"{}\"", Excerpt(spec.generator)));
  }
  if (spec.agents < 2 || spec.agents > kMaxIndex) {
    throw OutOfRange("graph.agents", spec.agents, 2, kMaxIndex);
  }
  if (spec.k < 0 || spec.k >= spec.agents) {
    throw OutOfRange("graph.k", spec.k, 0, spec.agents - 1,
                     "agents - 1: an agent cannot receive itself");
  }
  if (spec.seed < 0) throw OutOfRange("graph.seed", spec.seed, 0, INT64_MAX);
  if (spec.k > 0 && spec.agents > kMaxIndex / spec.k) {
    throw OutOfRange("graph", fmt::format("agents * k = {}", spec.agents * spec.k), 0, kMaxIndex,
                     "the edges a graph can hold");
  }
  const int64_t edges = spec.agents * spec.k;
  RequireMemory(
      "graph.agents",
      fmt::format("{} agents with k = {} (the fast engine's estimate)", spec.agents, spec.k),
      EstimatedRunBytes(spec.agents, edges, 0, EngineKind::kFast));
  return KInDigraph(static_cast<int>(spec.agents), static_cast<int>(spec.k),
                    static_cast<uint64_t>(spec.seed));
}

Digraph KInDigraph(int n, int k, uint64_t seed) {
  if (n < 1 || k < 0 || k >= n) {
    throw std::invalid_argument(fmt::format("k-in needs 0 <= k < n, got n = {}, k = {}", n, k));
  }
  Random rng(seed);
  std::vector<Edge> list;
  list.reserve(static_cast<size_t>(n) * static_cast<size_t>(k));
  // Rejection sampling of distinct others, with a marker per agent for the
  // O(1) "already picked" test. For k > (n-1)/2 it samples the n-1-k agents
  // left out instead, so that the expected number of draws per agent stays
  // below 2 (n-1) whatever k is.
  const bool complement = 2 * k > n - 1;
  const int draws = complement ? n - 1 - k : k;
  std::vector<int> marker(n, -1);
  std::vector<int> picks;
  for (int i = 0; i < n; ++i) {
    picks.clear();
    marker[i] = i;
    while (static_cast<int>(picks.size()) < draws) {
      const int j = static_cast<int>(rng.Below(static_cast<uint64_t>(n)));
      if (marker[j] != i) {
        marker[j] = i;
        picks.push_back(j);
      }
    }
    if (complement) {
      for (int j = 0; j < n; ++j) {
        if (marker[j] != i) list.push_back({j, i});
      }
    } else {
      // Sorted, the edges arrive in the Digraph's (to, from) order.
      std::sort(picks.begin(), picks.end());
      for (int j : picks) list.push_back({j, i});
    }
  }
  return Digraph(n, std::move(list));
}

}  // namespace dpmsr
