#include "model/digraph.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace dpmsr {

std::string EdgeName(const Edge& e) { return fmt::format("({},{})", e.from + 1, e.to + 1); }

Digraph::Digraph(int num_agents, std::vector<Edge> edges)
    : num_agents_(num_agents), edges_(std::move(edges)) {
  if (num_agents < 1) {
    throw std::invalid_argument(
        fmt::format("a graph needs at least one agent, got {}", num_agents));
  }
  for (const Edge& e : edges_) {
    if (e.from < 0 || e.from >= num_agents || e.to < 0 || e.to >= num_agents) {
      throw std::invalid_argument(fmt::format("edge [{},{}] names an agent outside 1..{}",
                                              e.from + 1, e.to + 1, num_agents));
    }
    if (e.from == e.to) {
      throw std::invalid_argument(fmt::format("edge [{},{}] is a self-loop", e.from + 1, e.to + 1));
    }
  }
  std::sort(edges_.begin(), edges_.end(), [](const Edge& a, const Edge& b) {
    return a.to != b.to ? a.to < b.to : a.from < b.from;
  });
  for (size_t e = 1; e < edges_.size(); ++e) {
    if (edges_[e] == edges_[e - 1]) {
      throw std::invalid_argument(
          fmt::format("edge [{},{}] is listed twice", edges_[e].from + 1, edges_[e].to + 1));
    }
  }
  in_offsets_.assign(num_agents + 1, 0);
  for (const Edge& e : edges_) ++in_offsets_[e.to + 1];
  for (int i = 0; i < num_agents; ++i) in_offsets_[i + 1] += in_offsets_[i];
  in_.reserve(edges_.size());
  for (const Edge& e : edges_) in_.push_back(e.from);
}

int Digraph::EdgeIndex(int from, int to) const {
  if (to < 0 || to >= num_agents_) return -1;
  auto first = in_.begin() + in_offsets_[to];
  auto last = in_.begin() + in_offsets_[to + 1];
  auto it = std::lower_bound(first, last, from);
  return (it != last && *it == from) ? static_cast<int>(it - in_.begin()) : -1;
}

bool Digraph::HasEdge(int from, int to) const { return EdgeIndex(from, to) >= 0; }

Digraph Digraph::Symmetrized() const {
  std::vector<Edge> all = edges_;
  for (const Edge& e : edges_) {
    if (!HasEdge(e.to, e.from)) all.push_back({e.to, e.from});
  }
  return Digraph(num_agents_, std::move(all));
}

// Edges come sorted by (to, from), so appending each edge's `to` to the list
// of its `from` leaves every list ascending.
OutNeighbourLists::OutNeighbourLists(const Digraph& g) : offsets_(g.num_agents() + 1, 0) {
  for (const Edge& e : g.edges()) ++offsets_[e.from + 1];
  for (int v = 0; v < g.num_agents(); ++v) offsets_[v + 1] += offsets_[v];
  out_.resize(g.edges().size());
  std::vector<int> next(offsets_.begin(), offsets_.end() - 1);
  for (const Edge& e : g.edges()) out_[next[e.from]++] = e.to;
}

}  // namespace dpmsr
