// Benchmark scenarios for the fast engine: random k-in
// graphs (model/graph_generator.h), DP-MSR with f = 2, dyadic gains
// T = 1/4, alpha = 5, integer initial positions in [-1000, 1000], v0 = 0,
// no malicious agents (the trimming runs all the same).
#ifndef DPMSR_BENCH_OPTIMIZED_BENCH_SCENARIOS_H_
#define DPMSR_BENCH_OPTIMIZED_BENCH_SCENARIOS_H_

#include <cstdint>

#include "model/graph_generator.h"
#include "model/scenario.h"

namespace dpmsr {

// Synchronous: every agent updates at every step with no delay.
// Asynchronous (tau = 5): every other agent updates at even or odd steps
// only, and one edge in ten has a constant delay of 1..3, so a held sample
// is at most 1 + 3 = 4 <= tau steps old. The schedule is periodic, so the
// validation over `steps` = 10 covers every later step a benchmark runs.
// The history z[0] is left empty (x0 repeated, Scenario::HistoryPosition):
// materialised, it would be tau * n rationals, most of the asynchronous
// scenario's memory at a million agents.
inline Scenario BenchScenario(int n, int k, bool asynchronous, uint64_t seed) {
  Scenario s;
  s.graph = GenerateGraph({"k-in", n, k, static_cast<int64_t>(seed)});
  s.T = Rational(1, 4);
  s.alpha = 5;
  s.f = 2;
  // Deterministic pseudo-random draws (a 64-bit LCG, Knuth's MMIX
  // constants); the high bits are well mixed.
  uint64_t state = seed ^ 0x5eed;
  auto below = [&state](uint64_t bound) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (state >> 33) % bound;
  };
  s.x0.resize(n);
  for (Rational& x : s.x0) x = static_cast<long>(below(2001)) - 1000;
  s.v0.assign(n, Rational(0));
  s.delta.assign(n, Rational(0));
  s.updates.assign(n, UpdateSchedule{});
  s.steps = 10;
  if (asynchronous) {
    s.tau = 5;
    for (int i = 0; i < n; i += 2) {
      s.updates[i].kind = UpdateSchedule::Kind::kPeriodic;
      s.updates[i].period = 2;
      s.updates[i].offset = static_cast<int64_t>(below(2));
    }
    for (const Edge& e : s.graph.edges()) {
      if (below(10) == 0) s.delays.push_back({e, {static_cast<int64_t>(1 + below(3))}});
    }
  }
  return s;
}

}  // namespace dpmsr

#endif  // DPMSR_BENCH_OPTIMIZED_BENCH_SCENARIOS_H_
