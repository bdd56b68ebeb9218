#include "robustness/local_search.h"

#include <algorithm>
#include <random>

namespace dpmsr::internal {
namespace {

// Moves per agent without a new best energy before the search restarts
// from a fresh random bisection.
constexpr int64_t kRestartStepsPerAgent = 50;

// Cores' working space, kept across calls: per agent its in-neighbours
// outside its core and whether it has left the core; the agents to process.
struct PeelScratch {
  std::vector<int> outside;
  std::vector<char> removed;
  std::vector<int> queue;
};

// The two cores of the bisection (side[v]: v's half; other[v]: its
// in-neighbours in the other half; out: g's out-neighbour lists), each half
// peeled to its largest subset in which every agent has fewer than r
// in-neighbours outside, if both are nonempty.
std::optional<std::pair<std::vector<int>, std::vector<int>>> Cores(const OutNeighbourLists& out,
                                                                   const std::vector<char>& side,
                                                                   const std::vector<int>& other,
                                                                   int r, PeelScratch& scratch) {
  const int n = static_cast<int>(side.size());
  std::vector<int>& outside = scratch.outside;
  std::vector<char>& removed = scratch.removed;
  std::vector<int>& queue = scratch.queue;
  queue.clear();
  for (int v = 0; v < n; ++v) {
    outside[v] = other[v];
    removed[v] = outside[v] >= r;
    if (removed[v]) queue.push_back(v);
  }
  while (!queue.empty()) {
    const int u = queue.back();
    queue.pop_back();
    for (int w : out.out_neighbours(u)) {
      if (side[w] == side[u] && !removed[w] && ++outside[w] >= r) {
        removed[w] = 1;
        queue.push_back(w);
      }
    }
  }
  std::pair<std::vector<int>, std::vector<int>> pair;
  for (int v = 0; v < n; ++v) {
    if (!removed[v]) (side[v] ? pair.second : pair.first).push_back(v);
  }
  if (pair.first.empty() || pair.second.empty()) return std::nullopt;
  return pair;
}

}  // namespace

// A tabu search over bisections (A, B) of the agents. The energy is the total
// excess sum_v max(0, o_v - (r-1)), o_v = v's in-neighbours on the other side;
// each step flips the agent whose flip lowers it most (ties at random), and a
// flipped agent stays put for 5-14 steps unless flipping it back reaches a new
// best. Energy 0 means both halves are closed. Before that, whenever at most
// a quarter of the agents are in excess, both halves are peeled to their
// largest closed subsets (removing an agent only adds outside in-neighbours
// to its old set): two nonempty cores are a pair.
std::optional<std::pair<std::vector<int>, std::vector<int>>> LocalSearchClosedPair(
    const Digraph& g, int r, int64_t max_steps, const Deadline& deadline) {
  const int n = g.num_agents();
  if (n < 2) return std::nullopt;
  const OutNeighbourLists out(g);
  auto excess = [&](int o) { return std::max(0, o - (r - 1)); };
  std::mt19937_64 rng(0x9e3779b97f4a7c15ULL + static_cast<uint64_t>(r));
  std::vector<char> side(n);
  std::vector<int> other(n);     // o_v
  std::vector<int64_t> tabu(n);  // v may flip from this step on
  PeelScratch scratch{std::vector<int>(n), std::vector<char>(n), {}};

  const int64_t restart_steps = kRestartStepsPerAgent * n;
  int64_t step = 0;
  while (step < max_steps) {
    for (int v = 0; v < n; ++v) side[v] = rng() & 1;
    int energy = 0, in_excess = 0;
    for (int v = 0; v < n; ++v) {
      other[v] = 0;
      for (int u : g.in_neighbours(v)) other[v] += side[u] != side[v];
      energy += excess(other[v]);
      in_excess += other[v] >= r;
      tabu[v] = 0;
    }
    int best = energy;
    for (int64_t since = 0; since < restart_steps && step < max_steps; ++since, ++step) {
      if ((step & 255) == 0 && Passed(deadline)) {
        return std::nullopt;
      }
      if (4 * in_excess <= n) {
        if (auto pair = Cores(out, side, other, r, scratch)) return pair;
      }
      int move = -1, move_delta = 0, ties = 0;
      for (int v = 0; v < n; ++v) {
        // Flipping v turns its same-side in-neighbours into other-side ones
        // and moves v across for each out-neighbour.
        int delta = excess(g.in_degree(v) - other[v]) - excess(other[v]);
        for (int w : out.out_neighbours(v)) {
          const int o = other[w];
          delta += excess(side[w] == side[v] ? o + 1 : o - 1) - excess(o);
        }
        if (tabu[v] > step && energy + delta >= best) continue;
        if (move < 0 || delta < move_delta) {
          move = v, move_delta = delta, ties = 1;
        } else if (delta == move_delta && rng() % ++ties == 0) {
          move = v;
        }
      }
      if (move < 0) continue;  // every agent tabu: wait a step
      auto set_other = [&](int v, int o) {
        in_excess += (o >= r) - (other[v] >= r);
        other[v] = o;
      };
      for (int w : out.out_neighbours(move)) {
        set_other(w, side[w] == side[move] ? other[w] + 1 : other[w] - 1);
      }
      set_other(move, g.in_degree(move) - other[move]);
      side[move] ^= 1;
      energy += move_delta;
      tabu[move] = step + 5 + static_cast<int64_t>(rng() % 10);
      if (energy < best) best = energy, since = -1;
    }
  }
  return std::nullopt;
}

}  // namespace dpmsr::internal
