#include "robustness/sufficient_conditions.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace dpmsr {
namespace {

// Threshold closures of many seeds in one graph: the out-neighbour lists
// once, and scratch reset in the size of each closure rather than of n.
class Closer {
 public:
  explicit Closer(const Digraph& g)
      : out_(g), count_(g.num_agents(), 0), inside_(g.num_agents(), 0) {}

  // The number of agents in the r-threshold closure of `seed`; adds the
  // arcs it scans to *work. With `members`, the closure's membership too.
  int Size(const std::vector<int>& seed, int r, int64_t* work,
           std::vector<char>* members = nullptr) {
    queue_.clear();
    for (int v : seed) Join(v);
    for (size_t head = 0; head < queue_.size(); ++head) {
      const int u = queue_[head];
      for (int w : out_.out_neighbours(u)) {
        if (!inside_[w] && ++count_[w] >= r) Join(w);
      }
      *work += out_.out_degree(u) + 1;
    }
    if (members) *members = inside_;
    const int size = static_cast<int>(queue_.size());
    // Reset: every counted agent is an out-neighbour of a member.
    for (int u : queue_) {
      inside_[u] = 0;
      count_[u] = 0;
      for (int w : out_.out_neighbours(u)) count_[w] = 0;
    }
    return size;
  }

  int out_degree(int v) const { return out_.out_degree(v); }
  std::span<const int> out_neighbours(int v) const { return out_.out_neighbours(v); }

 private:
  void Join(int v) {
    if (inside_[v]) return;
    inside_[v] = 1;
    queue_.push_back(v);
  }

  OutNeighbourLists out_;
  std::vector<int> count_;
  std::vector<char> inside_;
  std::vector<int> queue_;
};

// Whether every r-subset of `seed` (2r - 1 distinct agents) closes to all of
// V: empty string if so, else why not. Stops with "out of work" once *work
// exceeds `limit` or the deadline passes.
//
// One closure of the whole seed, then for each r-subset A first the closure
// of A inside the seed (bit masks of the in-neighbours each seed agent has
// in the seed): when that reaches the whole seed, the closure of A contains
// the seed's, which is V by the first step, and no scan of the graph is
// needed. Only the subsets that stall inside the seed get a full closure.
std::string SeedFailure(const Digraph& g, Closer& closer, const std::vector<int>& seed, int r,
                        int64_t* work, int64_t limit, const Deadline& deadline) {
  const int n = g.num_agents();
  const int w = static_cast<int>(seed.size());
  if (closer.Size(seed, r, work) != n) {
    return fmt::format("the closure of the seed itself is not all {} agents", n);
  }
  std::vector<int> position(n, -1);
  for (int i = 0; i < w; ++i) position[seed[i]] = i;
  std::vector<uint64_t> in_mask(w, 0);
  for (int i = 0; i < w; ++i) {
    for (int u : g.in_neighbours(seed[i])) {
      if (position[u] >= 0) in_mask[i] |= uint64_t{1} << position[u];
    }
  }
  const uint64_t all = w == 64 ? ~uint64_t{0} : (uint64_t{1} << w) - 1;
  std::vector<int> agents;
  // Gosper's hack: the w-bit masks with r bits, in increasing order.
  for (uint64_t a = (uint64_t{1} << r) - 1; a <= all;) {
    uint64_t set = a;
    for (bool grew = true; grew && set != all;) {
      grew = false;
      for (int i = 0; i < w; ++i) {
        if (!(set >> i & 1) && std::popcount(in_mask[i] & set) >= r) {
          set |= uint64_t{1} << i;
          grew = true;
        }
      }
      *work += w;
    }
    if (set != all) {
      agents.clear();
      for (int i = 0; i < w; ++i) {
        if (set >> i & 1) agents.push_back(seed[i]);
      }
      if (closer.Size(agents, r, work) != n) {
        std::vector<int> subset;
        for (int i = 0; i < w; ++i) {
          if (a >> i & 1) subset.push_back(seed[i] + 1);
        }
        return fmt::format("the closure of {{{}}} is not all {} agents", fmt::join(subset, ","), n);
      }
    }
    const uint64_t low = a & -a, ripple = a + low;
    a = ripple | (((a ^ ripple) >> 2) / low);
    if (a <= all && (*work > limit || Passed(deadline))) {
      return "out of work";
    }
  }
  return "";
}

int MinInDegree(const Digraph& g) {
  int d = g.in_degree(0);
  for (int v = 1; v < g.num_agents(); ++v) d = std::min(d, g.in_degree(v));
  return d;
}

// The agent a depth-first search over the out-arcs, started from agents 0,
// 1, ... in turn, finishes last.
int LastFinished(const Digraph& g, const Closer& closer) {
  const int n = g.num_agents();
  std::vector<char> seen(n, 0);
  std::vector<std::pair<int, int>> stack;  // agent, next out-arc index
  int last = 0;
  for (int root = 0; root < n; ++root) {
    if (seen[root]) continue;
    seen[root] = 1;
    stack.push_back({root, 0});
    while (!stack.empty()) {
      auto& [v, next] = stack.back();
      std::span<const int> out = closer.out_neighbours(v);
      if (next < static_cast<int>(out.size())) {
        const int w = out[next++];
        if (!seen[w]) {
          seen[w] = 1;
          stack.push_back({w, 0});
        }
      } else {
        last = v;
        stack.pop_back();
      }
    }
  }
  return last;
}

// The candidate seeds for r, distinct, in the order they are tried: for
// r = 1 the one agent that settles it; else the first 2r - 1 agents, then from each of the 16
// agents of highest degree (in plus out, ties to the lower number) the greedy dense neighbourhood
// that adds, 2r - 2 times, the agent with the most arcs to and from the set (ties to higher degree,
// then the lower number).
std::vector<std::vector<int>> Candidates(const Digraph& g, const Closer& closer, int r) {
  const int n = g.num_agents();
  const int w = 2 * r - 1;
  std::vector<std::vector<int>> out;
  if (w > n) return out;
  std::set<std::vector<int>> seen;
  auto add = [&](std::vector<int> c) {
    std::sort(c.begin(), c.end());
    if (seen.insert(c).second) out.push_back(std::move(c));
  };
  if (r == 1) {
    // Exact: G is 1-robust iff one agent reaches all, and if one does, so
    // does the agent a depth-first search finishes last (it lies in a
    // source component of the condensation, the only one if G is 1-robust).
    add({LastFinished(g, closer)});
    return out;
  }
  std::vector<int> first(w);
  std::iota(first.begin(), first.end(), 0);
  add(first);
  std::vector<int> degree(n);
  for (int v = 0; v < n; ++v) degree[v] = g.in_degree(v) + closer.out_degree(v);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const int starts = std::min(n, 16);
  std::partial_sort(order.begin(), order.begin() + starts, order.end(), [&](int a, int b) {
    return degree[a] != degree[b] ? degree[a] > degree[b] : a < b;
  });
  std::vector<int> score(n, 0);
  std::vector<char> member(n, 0);
  for (int k = 0; k < starts; ++k) {
    std::vector<int> set = {order[k]}, frontier;
    member[order[k]] = 1;
    auto touch = [&](int x) {
      auto bump = [&](int u) {
        if (member[u]) return;
        if (score[u]++ == 0) frontier.push_back(u);
      };
      for (int u : g.in_neighbours(x)) bump(u);
      for (int u : closer.out_neighbours(x)) bump(u);
    };
    touch(order[k]);
    while (static_cast<int>(set.size()) < w && !frontier.empty()) {
      size_t best = 0;
      for (size_t i = 1; i < frontier.size(); ++i) {
        const int u = frontier[i], b = frontier[best];
        if (score[u] != score[b]     ? score[u] > score[b]
            : degree[u] != degree[b] ? degree[u] > degree[b]
                                     : u < b) {
          best = i;
        }
      }
      const int x = frontier[best];
      frontier[best] = frontier.back();
      frontier.pop_back();
      member[x] = 1;
      score[x] = 0;
      set.push_back(x);
      touch(x);
    }
    for (int u : frontier) score[u] = 0;
    for (int u : set) member[u] = 0;
    if (static_cast<int>(set.size()) == w) add(std::move(set));
  }
  return out;
}

}  // namespace

std::string ProofKindName(RobustnessProof::Kind kind) {
  return kind == RobustnessProof::Kind::kMinInDegree ? "minimum in-degree" : "percolating seed";
}

int ProvenS(const RobustnessProof& p, int r, int n) {
  if (r < 1 || r > p.r) return 0;
  return p.kind == RobustnessProof::Kind::kMinInDegree ? n : p.r - r + 1;
}

std::vector<char> ThresholdClosure(const Digraph& g, const std::vector<int>& seed, int r) {
  Closer closer(g);
  std::vector<char> members;
  int64_t work = 0;
  closer.Size(seed, r, &work, &members);
  return members;
}

std::string CheckRobustnessProof(const Digraph& g, const RobustnessProof& p) {
  const int n = g.num_agents();
  if (p.r < 1) return fmt::format("proves r = {}, not a positive r", p.r);
  if (p.kind == RobustnessProof::Kind::kMinInDegree) {
    const int need = n / 2 + p.r - 1;
    for (int v = 0; v < n; ++v) {
      if (g.in_degree(v) < need) {
        return fmt::format("agent {} has {} in-neighbours, fewer than floor(n/2) + r - 1 = {}",
                           v + 1, g.in_degree(v), need);
      }
    }
    if (p.r > (n + 1) / 2) return fmt::format("r = {} exceeds ceil(n/2) = {}", p.r, (n + 1) / 2);
    return "";
  }
  if (p.r > kMaxSeedR) return fmt::format("seed proofs take r <= {}, got {}", kMaxSeedR, p.r);
  if (static_cast<int>(p.seed.size()) != 2 * p.r - 1) {
    return fmt::format("the seed has {} agents, not 2r - 1 = {}", p.seed.size(), 2 * p.r - 1);
  }
  for (size_t i = 0; i < p.seed.size(); ++i) {
    if (p.seed[i] < 0 || p.seed[i] >= n) {
      return fmt::format("the seed names agent {} outside 1..{}", p.seed[i] + 1, n);
    }
    if (i > 0 && p.seed[i] <= p.seed[i - 1]) return "the seed is not strictly ascending";
  }
  Closer closer(g);
  int64_t work = 0;
  return SeedFailure(g, closer, p.seed, p.r, &work, std::numeric_limits<int64_t>::max(),
                     Deadline());
}

std::optional<RobustnessProof> MinInDegreeProof(const Digraph& g) {
  const int n = g.num_agents();
  const int r = std::min((n + 1) / 2, MinInDegree(g) - n / 2 + 1);
  if (r < 1) return std::nullopt;
  return RobustnessProof{RobustnessProof::Kind::kMinInDegree, r, {}};
}

std::optional<RobustnessProof> FindPercolatingSeed(const Digraph& g, int r, int64_t work,
                                                   const Deadline& deadline) {
  if (r < 1 || r > kMaxSeedR || 2 * r - 1 > g.num_agents()) return std::nullopt;
  // An r-robust graph (r >= 2) has minimum in-degree >= r; below it no seed
  // can exist, and none is sought.
  if (r >= 2 && MinInDegree(g) < r) return std::nullopt;
  Closer closer(g);
  int64_t used = 0;
  for (std::vector<int>& seed : Candidates(g, closer, r)) {
    const std::string why = SeedFailure(g, closer, seed, r, &used, work, deadline);
    if (why.empty()) {
      return RobustnessProof{RobustnessProof::Kind::kPercolatingSeed, r, std::move(seed)};
    }
    if (why == "out of work") break;
  }
  return std::nullopt;
}

std::vector<RobustnessProof> ProveRobustness(const Digraph& g, int64_t work,
                                             const Deadline& deadline) {
  const int n = g.num_agents();
  std::vector<RobustnessProof> proofs;
  int proven = 0;
  if (std::optional<RobustnessProof> p = MinInDegreeProof(g)) {
    proven = p->r;
    proofs.push_back(std::move(*p));
  }
  const int top = std::min({(n + 1) / 2, std::max(1, MinInDegree(g)), kMaxSeedR});
  for (int r = top; r > proven; --r) {
    if (std::optional<RobustnessProof> p = FindPercolatingSeed(g, r, work, deadline)) {
      proofs.push_back(std::move(*p));
      break;
    }
    if (Passed(deadline)) break;
  }
  return proofs;
}

}  // namespace dpmsr
