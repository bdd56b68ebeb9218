// A directed graph of agents with in-neighbour lists, the communication
// structure of Section `graphnot`: edge (j, i) means that agent i receives
// the information of agent j, so j is an in-neighbour of i.
//
// Agents are numbered 0..n-1 in code; every file format and the CLI number
// them 1..n as the paper does, and convert at the boundary.
#ifndef DPMSR_MODEL_DIGRAPH_H_
#define DPMSR_MODEL_DIGRAPH_H_

#include <span>
#include <string>
#include <vector>

namespace dpmsr {

// Edge (from, to): agent `to` receives agent `from` (the paper's (j, i)).
struct Edge {
  int from = 0;
  int to = 0;
  friend bool operator==(const Edge&, const Edge&) = default;
  friend auto operator<=>(const Edge&, const Edge&) = default;
};

class Digraph {
 public:
  // Builds the graph on agents 0..num_agents-1. Throws std::invalid_argument
  // naming the offending edge (in 1-based numbering) for an agent outside
  // the range, a self-loop or a duplicate edge, and for num_agents < 1.
  Digraph(int num_agents, std::vector<Edge> edges);
  Digraph() = default;

  int num_agents() const { return num_agents_; }
  int num_edges() const { return static_cast<int>(edges_.size()); }

  // N_i: the agents that agent i receives, ascending.
  std::span<const int> in_neighbours(int i) const {
    return {in_.data() + in_offsets_[i], in_.data() + in_offsets_[i + 1]};
  }
  // d_i = |N_i|.
  int in_degree(int i) const { return in_offsets_[i + 1] - in_offsets_[i]; }
  bool HasEdge(int from, int to) const;
  // Index of edge (from, to) in edges(), or -1 when absent.
  int EdgeIndex(int from, int to) const;

  // The edges sorted by (to, from): edges()[e] is the e-th entry of the
  // concatenated in-neighbour lists.
  const std::vector<Edge>& edges() const { return edges_; }

  // The graph with every edge reversed added (an undirected graph).
  Digraph Symmetrized() const;

 private:
  int num_agents_ = 0;
  std::vector<Edge> edges_;      // sorted by (to, from)
  std::vector<int> in_offsets_;  // size n + 1, CSR offsets into in_
  std::vector<int> in_;          // concatenated in-neighbour lists
};

// The out-neighbour lists of a graph, built once from it (CSR): the agents
// that receive agent v, ascending. Kept apart from Digraph, which stores the
// in-neighbour lists the update rules read, so that the graphs the engines
// run on carry no second copy of their edges (4 bytes an edge); the searches
// that follow edges forward build one per search.
class OutNeighbourLists {
 public:
  explicit OutNeighbourLists(const Digraph& g);

  // The agents that receive agent v, ascending.
  std::span<const int> out_neighbours(int v) const {
    return {out_.data() + offsets_[v], out_.data() + offsets_[v + 1]};
  }
  // |{i : v in N_i}|.
  int out_degree(int v) const { return offsets_[v + 1] - offsets_[v]; }

 private:
  std::vector<int> offsets_;  // size n + 1, CSR offsets into out_
  std::vector<int> out_;      // concatenated out-neighbour lists
};

// "(j,i)" in the paper's 1-based numbering, for error messages.
std::string EdgeName(const Edge& e);

}  // namespace dpmsr

#endif  // DPMSR_MODEL_DIGRAPH_H_
