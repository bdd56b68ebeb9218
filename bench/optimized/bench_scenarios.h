// Benchmark scenarios for the fast engine (issue 4, item 5): random k-in
// graphs (every agent receives k distinct others chosen uniformly), DP-MSR
// with f = 2, dyadic gains T = 1/4, alpha = 5 and integer initial positions.
#ifndef DPMSR_BENCH_OPTIMIZED_BENCH_SCENARIOS_H_
#define DPMSR_BENCH_OPTIMIZED_BENCH_SCENARIOS_H_

#include <algorithm>
#include <cstdint>
#include <vector>

#include "model/scenario.h"

namespace dpmsr {

// splitmix64: a tiny, seedable, well-mixed generator, so that a benchmark
// scenario is a function of (n, k, seed) on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, bound) (the modulo bias is below 2^-40 for the bounds
  // used here).
  uint64_t Below(uint64_t bound) { return Next() % bound; }

 private:
  uint64_t state_;
};

// Every agent receives k distinct agents other than itself, uniformly at
// random. Requires 0 <= k < n.
inline Digraph KInGraph(int n, int k, uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<Edge> edges;
  edges.reserve(static_cast<size_t>(n) * k);
  std::vector<int> picks;
  for (int i = 0; i < n; ++i) {
    picks.clear();
    while (static_cast<int>(picks.size()) < k) {
      const int j = static_cast<int>(rng.Below(n));
      if (j != i && std::find(picks.begin(), picks.end(), j) == picks.end()) picks.push_back(j);
    }
    std::sort(picks.begin(), picks.end());
    for (int j : picks) edges.push_back({j, i});
  }
  return Digraph(n, std::move(edges));
}

// Synchronous: every agent updates at every step with no delay.
// Asynchronous (tau = 5): every other agent updates at even or odd steps
// only, and one edge in ten has a constant delay of 1..3, so a held sample
// is at most 1 + 3 = 4 <= tau steps old. The schedule is periodic, so the
// validation over `steps` = 10 covers every later step a benchmark runs.
inline Scenario BenchScenario(int n, int k, bool asynchronous, uint64_t seed) {
  Scenario s;
  s.graph = KInGraph(n, k, seed);
  s.T = Rational(1, 4);
  s.alpha = 5;
  s.f = 2;
  SplitMix64 rng(seed ^ 0x5eed);
  s.x0.resize(n);
  for (Rational& x : s.x0) x = static_cast<long>(rng.Below(2001)) - 1000;
  s.v0.assign(n, Rational(0));
  s.delta.assign(n, Rational(0));
  s.updates.assign(n, UpdateSchedule{});
  s.steps = 10;
  if (asynchronous) {
    s.tau = 5;
    for (int i = 0; i < n; i += 2) {
      s.updates[i].kind = UpdateSchedule::Kind::kPeriodic;
      s.updates[i].period = 2;
      s.updates[i].offset = static_cast<int64_t>(rng.Below(2));
    }
    for (const Edge& e : s.graph.edges()) {
      if (rng.Below(10) == 0) s.delays.push_back({e, {static_cast<int64_t>(1 + rng.Below(3))}});
    }
    s.history.assign(s.tau, s.x0);
  }
  return s;
}

}  // namespace dpmsr

#endif  // DPMSR_BENCH_OPTIMIZED_BENCH_SCENARIOS_H_
