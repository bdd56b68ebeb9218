#include "robustness/exhaustive_search.h"

#include <bit>
#include <cstdint>
#include <vector>

namespace dpmsr::internal {

SearchResult ExhaustiveSearch(const Digraph& g, int r, int bound, bool first_only,
                              const Deadline& deadline) {
  const int n = g.num_agents();
  const uint32_t full = (uint32_t{1} << n) - 1;
  std::vector<uint32_t> in(n, 0);
  for (int v = 0; v < n; ++v) {
    for (int u : g.in_neighbours(v)) in[v] |= uint32_t{1} << u;
  }
  constexpr uint8_t kInadmissible = 0xff;
  std::vector<uint8_t> cost(size_t{full} + 1, kInadmissible);
  for (uint32_t set = 1; set <= full; ++set) {
    int x = 0;
    bool has_t = false;
    for (uint32_t rest = set; rest; rest &= rest - 1) {
      int v = std::countr_zero(rest);
      int outside = g.in_degree(v) - std::popcount(in[v] & set);
      if (outside >= r) {
        ++x;
      } else {
        has_t = true;
      }
    }
    if (has_t) cost[set] = static_cast<uint8_t>(x);
  }
  SearchResult result;
  int best = bound;
  uint32_t best1 = 0, best2 = 0;
  for (uint32_t s1 = 1; s1 <= full; ++s1) {
    if ((s1 & 0xff) == 0 && Passed(deadline)) {
      result.complete = false;
      break;
    }
    if (cost[s1] == kInadmissible || cost[s1] >= best) continue;
    uint32_t low = s1 & (~s1 + 1);
    uint32_t cand = full & ~s1 & ~((low << 1) - 1);
    for (uint32_t s2 = cand; s2; s2 = (s2 - 1) & cand) {
      if (cost[s2] != kInadmissible && cost[s1] + cost[s2] < best) {
        best = cost[s1] + cost[s2];
        best1 = s1;
        best2 = s2;
        if (first_only) break;
      }
    }
    if (first_only && best1) break;
  }
  if (best1) {
    auto agents = [n](uint32_t set) {
      std::vector<int> a;
      for (int v = 0; v < n; ++v) {
        if ((set >> v) & 1) a.push_back(v);
      }
      return a;
    };
    result.best = MakePair(g, r, agents(best1), agents(best2));
  }
  return result;
}

}  // namespace dpmsr::internal
