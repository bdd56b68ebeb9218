// Generated graphs for runs too large to list edge by edge, e.g.
// {"generator": "k-in", "agents": 1000000, "k": 10, "seed": 1}.
//
//   "k-in"  every agent receives k distinct other agents, chosen uniformly
//           at random (model/random.h seeded with `seed`), so in-degrees
//           are exactly k and out-degrees are random.
//
// The same (generator, agents, k, seed) gives the same graph on every
// platform. Memory is linear in the edges: 12 bytes per edge in the Digraph
// (generation reserves exactly that, nothing is copied).
#ifndef DPMSR_MODEL_GRAPH_GENERATOR_H_
#define DPMSR_MODEL_GRAPH_GENERATOR_H_

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "model/digraph.h"

namespace dpmsr {

struct GraphGeneratorSpec {
  std::string generator;
  int64_t agents = 0;
  int64_t k = 0;
  int64_t seed = 0;
};

// Reads {"generator": ..., "agents": N, "k": K, "seed": S} (seed defaults to
// 0) with the scenario reader's exact JSON reading. Throws InputError naming
// the field ("graph" when it is not an object, "graph.generator",
// "graph.agents", "graph.k", "graph.seed", "graph.KEY" for an unknown key),
// in the words of model/input_error.h.
GraphGeneratorSpec ParseGraphGenerator(const nlohmann::json& spec);

// Generates the graph. Throws InputError for an unknown generator, agents
// < 2 or above 2^31 - 1, k < 0 or k >= agents, agents * k above 2^31 - 1
// edges, a negative seed, and a graph whose simulation on the fast engine
// would not fit in the memory this process may use (model/resource_limits.h),
// before any of it is allocated.
Digraph GenerateGraph(const GraphGeneratorSpec& spec);

// The k-in digraph itself, the one used everywhere (scenario files,
// `dpmsr graph --construction kin`, tests and benchmarks): agent i receives
// k distinct others drawn uniformly, agent by agent from 1 to n, from
// Random(seed). Requires 1 <= n and 0 <= k < n (throws
// std::invalid_argument otherwise); no memory check.
Digraph KInDigraph(int n, int k, uint64_t seed);

}  // namespace dpmsr

#endif  // DPMSR_MODEL_GRAPH_GENERATOR_H_
