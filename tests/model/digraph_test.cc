// Unit tests of model/digraph.h (the graph and its out-neighbour lists) on
// the paper's Fig. 1 graph and on the constructor's errors. Agents are
// 0-based in code; comments use the paper's 1-based numbers.
#include "model/digraph.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace dpmsr {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

// Edges [j, i] (agent i receives agent j), 1-based, as in scenario files.
Digraph Fig1() {
  const int edges[][2] = {{1, 2}, {1, 4}, {1, 5}, {2, 1}, {2, 3}, {2, 4},
                          {2, 5}, {4, 1}, {4, 2}, {4, 3}, {4, 5}, {5, 3}};
  std::vector<Edge> list;
  for (const auto& e : edges) list.push_back({e[0] - 1, e[1] - 1});
  return Digraph(5, list);
}

std::vector<int> Neighbours(const Digraph& g, int i) {
  const auto span = g.in_neighbours(i);
  return {span.begin(), span.end()};
}

TEST(DigraphTest, Fig1InNeighbours) {
  const Digraph g = Fig1();
  EXPECT_EQ(g.num_agents(), 5);
  EXPECT_EQ(g.num_edges(), 12);
  // N1 = {2,4}, N2 = {1,4}, N3 = {2,4,5}, N4 = {1,2}, N5 = {1,2,4}.
  EXPECT_THAT(Neighbours(g, 0), ElementsAre(1, 3));
  EXPECT_THAT(Neighbours(g, 1), ElementsAre(0, 3));
  EXPECT_THAT(Neighbours(g, 2), ElementsAre(1, 3, 4));
  EXPECT_THAT(Neighbours(g, 3), ElementsAre(0, 1));
  EXPECT_THAT(Neighbours(g, 4), ElementsAre(0, 1, 3));
  EXPECT_EQ(g.in_degree(0), 2);
  EXPECT_EQ(g.in_degree(1), 2);
  EXPECT_EQ(g.in_degree(2), 3);
  EXPECT_EQ(g.in_degree(3), 2);
  EXPECT_EQ(g.in_degree(4), 3);
}

TEST(DigraphTest, InputOrderDoesNotMatter) {
  std::vector<Edge> reversed = Fig1().edges();
  std::reverse(reversed.begin(), reversed.end());
  const Digraph g(5, reversed);
  EXPECT_EQ(g.edges(), Fig1().edges());
  EXPECT_THAT(Neighbours(g, 2), ElementsAre(1, 3, 4));
}

TEST(DigraphTest, EdgesAreSortedByReceiverThenSender) {
  const Digraph g = Fig1();
  const std::vector<Edge> expected = {
      {1, 0}, {3, 0},          // into agent 1
      {0, 1}, {3, 1},          // into agent 2
      {1, 2}, {3, 2}, {4, 2},  // into agent 3
      {0, 3}, {1, 3},          // into agent 4
      {0, 4}, {1, 4}, {3, 4},  // into agent 5
  };
  EXPECT_EQ(g.edges(), expected);
}

TEST(DigraphTest, EdgeIndexAndHasEdge) {
  const Digraph g = Fig1();
  // Positions in the concatenated in-neighbour lists (see the test above).
  EXPECT_EQ(g.EdgeIndex(1, 0), 0);   // (2,1)
  EXPECT_EQ(g.EdgeIndex(3, 0), 1);   // (4,1)
  EXPECT_EQ(g.EdgeIndex(0, 1), 2);   // (1,2)
  EXPECT_EQ(g.EdgeIndex(4, 2), 6);   // (5,3)
  EXPECT_EQ(g.EdgeIndex(1, 3), 8);   // (2,4)
  EXPECT_EQ(g.EdgeIndex(3, 4), 11);  // (4,5)
  for (int e = 0; e < g.num_edges(); ++e) {
    EXPECT_EQ(g.EdgeIndex(g.edges()[e].from, g.edges()[e].to), e);
  }
  EXPECT_TRUE(g.HasEdge(1, 4));   // (2,5): agent 5 receives agent 2
  EXPECT_FALSE(g.HasEdge(4, 1));  // (5,2) is not an edge: the graph is directed
  EXPECT_FALSE(g.HasEdge(2, 0));  // agent 3 sends to nobody
  EXPECT_FALSE(g.HasEdge(2, 1));
  EXPECT_FALSE(g.HasEdge(2, 3));
  EXPECT_FALSE(g.HasEdge(2, 4));
  EXPECT_FALSE(g.HasEdge(0, 0));  // no self-loops
  EXPECT_EQ(g.EdgeIndex(2, 0), -1);
  // Agents outside the range are simply absent.
  EXPECT_EQ(g.EdgeIndex(0, 5), -1);
  EXPECT_EQ(g.EdgeIndex(0, -1), -1);
  EXPECT_EQ(g.EdgeIndex(7, 0), -1);
  EXPECT_EQ(g.EdgeIndex(-1, 0), -1);
}

TEST(DigraphTest, Symmetrized) {
  const Digraph s = Fig1().Symmetrized();
  // Unordered pairs of Fig. 1: {1,2} {1,4} {1,5} {2,3} {2,4} {2,5} {3,4}
  // {3,5} {4,5}; nine pairs, both directions: 18 edges.
  EXPECT_EQ(s.num_agents(), 5);
  EXPECT_EQ(s.num_edges(), 18);
  EXPECT_THAT(Neighbours(s, 0), ElementsAre(1, 3, 4));     // {2,4,5}
  EXPECT_THAT(Neighbours(s, 1), ElementsAre(0, 2, 3, 4));  // {1,3,4,5}
  EXPECT_THAT(Neighbours(s, 2), ElementsAre(1, 3, 4));     // {2,4,5}
  EXPECT_THAT(Neighbours(s, 3), ElementsAre(0, 1, 2, 4));  // {1,2,3,5}
  EXPECT_THAT(Neighbours(s, 4), ElementsAre(0, 1, 2, 3));  // {1,2,3,4}
  for (const Edge& e : s.edges()) EXPECT_TRUE(s.HasEdge(e.to, e.from));
  // Symmetrizing twice changes nothing.
  EXPECT_EQ(s.Symmetrized().edges(), s.edges());
}

TEST(DigraphTest, NoEdges) {
  const Digraph g(3, {});
  EXPECT_EQ(g.num_edges(), 0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_THAT(Neighbours(g, i), IsEmpty());
    EXPECT_EQ(g.in_degree(i), 0);
  }
  EXPECT_FALSE(g.HasEdge(0, 1));
}

std::vector<int> Receivers(const OutNeighbourLists& out, int v) {
  const auto span = out.out_neighbours(v);
  return {span.begin(), span.end()};
}

TEST(OutNeighbourListsTest, Fig1) {
  const OutNeighbourLists out(Fig1());
  // Read off the edge list of Fig1(): agent 1 sends to 2, 4, 5; agent 2 to
  // 1, 3, 4, 5; agent 3 to nobody; agent 4 to 1, 2, 3, 5; agent 5 to 3.
  EXPECT_THAT(Receivers(out, 0), ElementsAre(1, 3, 4));
  EXPECT_THAT(Receivers(out, 1), ElementsAre(0, 2, 3, 4));
  EXPECT_THAT(Receivers(out, 2), IsEmpty());
  EXPECT_THAT(Receivers(out, 3), ElementsAre(0, 1, 2, 4));
  EXPECT_THAT(Receivers(out, 4), ElementsAre(2));
  EXPECT_EQ(out.out_degree(0), 3);
  EXPECT_EQ(out.out_degree(1), 4);
  EXPECT_EQ(out.out_degree(2), 0);
  EXPECT_EQ(out.out_degree(3), 4);
  EXPECT_EQ(out.out_degree(4), 1);
}

TEST(OutNeighbourListsTest, AscendingWhateverTheInputOrder) {
  // (1,4), (1,2), (3,2), (1,3), (4,1): agent 1 sends to 4, 2, 3 in input order.
  const OutNeighbourLists out(Digraph(4, {{0, 3}, {0, 1}, {2, 1}, {0, 2}, {3, 0}}));
  EXPECT_THAT(Receivers(out, 0), ElementsAre(1, 2, 3));
  EXPECT_THAT(Receivers(out, 1), IsEmpty());
  EXPECT_THAT(Receivers(out, 2), ElementsAre(1));
  EXPECT_THAT(Receivers(out, 3), ElementsAre(0));
}

TEST(OutNeighbourListsTest, NoEdges) {
  const OutNeighbourLists out(Digraph(3, {}));
  for (int v = 0; v < 3; ++v) {
    EXPECT_THAT(Receivers(out, v), IsEmpty());
    EXPECT_EQ(out.out_degree(v), 0);
  }
  EXPECT_THAT(Receivers(OutNeighbourLists(Digraph(1, {})), 0), IsEmpty());
}

TEST(DigraphTest, EdgeName) {
  EXPECT_EQ(EdgeName({0, 1}), "(1,2)");
  EXPECT_EQ(EdgeName({4, 2}), "(5,3)");
}

void ExpectInvalid(int n, std::vector<Edge> edges, const std::string& message) {
  try {
    Digraph g(n, std::move(edges));
    ADD_FAILURE() << "accepted, expected: " << message;
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(DigraphTest, RejectsUnknownAgents) {
  ExpectInvalid(5, {{0, 1}, {5, 0}}, "edge [6,1] names an agent outside 1..5");
  ExpectInvalid(5, {{0, 5}}, "edge [1,6] names an agent outside 1..5");
  ExpectInvalid(5, {{-1, 2}}, "edge [0,3] names an agent outside 1..5");
  ExpectInvalid(3, {{1, -1}}, "edge [2,0] names an agent outside 1..3");
}

TEST(DigraphTest, RejectsSelfLoops) {
  ExpectInvalid(5, {{0, 1}, {2, 2}}, "edge [3,3] is a self-loop");
}

TEST(DigraphTest, RejectsDuplicateEdges) {
  ExpectInvalid(5, {{0, 1}, {3, 4}, {0, 1}}, "edge [1,2] is listed twice");
  // (1,2) and (2,1) are different edges.
  EXPECT_NO_THROW(Digraph(2, {{0, 1}, {1, 0}}));
}

TEST(DigraphTest, RejectsNoAgents) {
  ExpectInvalid(0, {}, "at least one agent, got 0");
  ExpectInvalid(-2, {}, "at least one agent, got -2");
}

}  // namespace
}  // namespace dpmsr
