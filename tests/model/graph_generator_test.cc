// Unit tests of the generated graphs (model/graph_generator.h): shape,
// determinism, and a clear error for every bad option.
#include "model/graph_generator.h"

#include <string>

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "model/resource_limits.h"

namespace dpmsr {
namespace {

TEST(GraphGeneratorTest, KInHasInDegreeKAndIsDeterministic) {
  for (int k : {0, 1, 3, 6, 7}) {  // 6 and 7 take the complement path (n = 8)
    SCOPED_TRACE(k);
    const Digraph g = GenerateGraph({"k-in", 8, k, 5});
    EXPECT_EQ(g.num_agents(), 8);
    EXPECT_EQ(g.num_edges(), 8 * k);
    for (int i = 0; i < 8; ++i) {
      EXPECT_EQ(g.in_degree(i), k);
      for (int j : g.in_neighbours(i)) EXPECT_NE(j, i);
    }
    EXPECT_EQ(GenerateGraph({"k-in", 8, k, 5}).edges(), g.edges());
  }
  // k = n - 1 is the complete digraph.
  const Digraph complete = GenerateGraph({"k-in", 5, 4, 1});
  EXPECT_EQ(complete.num_edges(), 20);
  // A different seed gives a different graph (for this n, k and seeds).
  EXPECT_NE(GenerateGraph({"k-in", 100, 3, 1}).edges(), GenerateGraph({"k-in", 100, 3, 2}).edges());
}

// Out-degrees of a k-in graph are random with mean k: over 20000 agents with
// k = 10 every agent is received by someone with overwhelming probability
// (P(out-degree 0) = (1 - 1/n)^(nk) ~ e^-10 per agent), and the total is n k.
TEST(GraphGeneratorTest, KInNeighboursSpreadOverAgents) {
  const Digraph g = GenerateGraph({"k-in", 20000, 10, 1});
  std::vector<int> out(20000, 0);
  for (const Edge& e : g.edges()) ++out[e.from];
  int zero = 0;
  for (int d : out) zero += d == 0;
  EXPECT_LT(zero, 20);  // expected about 20000 * e^-10 = 0.9
}

void ExpectError(const GraphGeneratorSpec& spec, const std::string& field) {
  try {
    GenerateGraph(spec);
    FAIL() << "accepted a bad spec for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(GraphGeneratorTest, BadOptionsAreClearErrors) {
  ExpectError({"erdos", 10, 2, 1}, "graph.generator");
  ExpectError({"k-in", 10, 10, 1}, "graph.k");
  ExpectError({"k-in", 10, 12, 1}, "graph.k");
  ExpectError({"k-in", 10, -1, 1}, "graph.k");
  ExpectError({"k-in", 1, 0, 1}, "graph.agents");
  ExpectError({"k-in", 10, 2, -3}, "graph.seed");
  ExpectError({"k-in", 3000000000LL, 1, 1}, "graph.agents");
  ExpectError({"k-in", 1000000000, 10, 1}, "graph");  // 10^10 edges: beyond the index range
  // Beyond memory: 2 * 10^9 agents need 800 GB at 400 bytes per agent alone.
  ASSERT_GT(int64_t{2000000000} * 400, MemoryLimitBytes());
  try {
    GenerateGraph({"k-in", 2000000000, 1, 1});
    FAIL() << "accepted a graph beyond memory";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "graph.agents");
    EXPECT_NE(std::string(e.what()).find("GB this process may use"), std::string::npos) << e.what();
  }
}

TEST(GraphGeneratorTest, ParsesTheJsonSpec) {
  const GraphGeneratorSpec s = ParseGraphGenerator(
      nlohmann::json::parse(R"({"generator": "k-in", "agents": 1000000, "k": 10, "seed": 1})"));
  EXPECT_EQ(s.generator, "k-in");
  EXPECT_EQ(s.agents, 1000000);
  EXPECT_EQ(s.k, 10);
  EXPECT_EQ(s.seed, 1);
  auto field_of = [](const char* json) {
    try {
      ParseGraphGenerator(nlohmann::json::parse(json));
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(field_of(R"({"generator": "k-in", "agents": 10, "k": 2, "colour": 1})"),
            "graph.colour");
  EXPECT_EQ(field_of(R"({"generator": "k-in", "agents": 10})"), "graph.k");
  EXPECT_EQ(field_of(R"({"generator": "k-in", "agents": 1.5, "k": 2})"), "graph.agents");
  EXPECT_EQ(field_of(R"({"generator": 3, "agents": 10, "k": 2})"), "graph.generator");
  EXPECT_EQ(field_of(R"([1, 2])"), "graph");
}

}  // namespace
}  // namespace dpmsr
