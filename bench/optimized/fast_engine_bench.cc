// Benchmarks of the fast engine, all reporting agent-steps
// per second as the counter `agent_steps_per_s`:
//   BM_FastEngine/n/async   the engine at n = 10^3..10^6, in-degree 10, f = 2,
//                           synchronous and asynchronous (tau = 5), with the
//                           counter `roofline_ratio` = its throughput over
//                           the roofline kernel's, measured in the same run
//   BM_FastEnginePath/n/async/path/k/f   the same on one kernel path
//                           (index into AvailableKernelPaths(): 0 scalar,
//                           then the Highway targets, best first; its name is
//                           the label) at in-degree k with f (10/2,
//                           synchronous for n = 10^3..10^7; 20/5)
//   BM_Roofline/n           gather the same neighbour positions through the
//                           same CSR arrays and sum them: the memory-bound
//                           floor of any step
//   BM_Naive/n              the naive baseline (optimized/naive_engine.h), a
//                           plainly written per-agent std::sort version
//   BM_SmallRun/engine      exact, naive and fast engines on one small
//                           scenario (n = 1000, 8 steps from k = 0)
#include <chrono>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <omp.h>

#include "bench/optimized/bench_scenarios.h"
#include "optimized/fast_engine.h"
#include "optimized/kernel_path.h"
#include "optimized/naive_engine.h"
#include "reference/exact_engine.h"

namespace dpmsr {
namespace {

constexpr int kInDegree = 10;
constexpr uint64_t kSeed = 1;

// One pass of the roofline kernel: out_i = sum_{j in N_i} x_j over the CSR
// arrays of the graph, parallel as the engine.
void GatherSum(const Digraph& g, const double* x, double* out) {
  const int n = g.num_agents();
#pragma omp parallel for schedule(static) if (n >= 4096)
  for (int i = 0; i < n; ++i) {
    double sum = 0;
    for (int j : g.in_neighbours(i)) sum += x[j];
    out[i] = sum;
  }
}

void SetRate(benchmark::State& state, int n) {
  state.counters["agent_steps_per_s"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
}

// The roofline kernel's agent-steps per second on `engine`'s graph and
// positions, timed over at least 0.3 s.
double RooflineRate(const FastEngine& engine) {
  const Digraph& g = engine.scenario().graph;
  const int n = g.num_agents();
  std::vector<double> x(n), out(n);
  for (int i = 0; i < n; ++i) x[i] = engine.position_hat(i, engine.k());
  int64_t passes = 0;
  const auto start = std::chrono::steady_clock::now();
  double seconds = 0;
  while (seconds < 0.3) {
    GatherSum(g, x.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    ++passes;
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return static_cast<double>(n) * passes / seconds;
}

// Times engine.Step() and sets the counters of BM_FastEngine.
void TimeSteps(benchmark::State& state, FastEngine& engine) {
  const int n = engine.scenario().num_agents();
  const double roofline = RooflineRate(engine);
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) engine.Step();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  benchmark::DoNotOptimize(engine.position(0));
  SetRate(state, n);
  state.counters["roofline_ratio"] =
      static_cast<double>(n) * state.iterations() / seconds / roofline;
  state.counters["threads"] = omp_get_max_threads();
}

void BM_FastEngine(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool asynchronous = state.range(1) != 0;
  FastEngine engine(BenchScenario(n, kInDegree, asynchronous, kSeed));
  TimeSteps(state, engine);
}
BENCHMARK(BM_FastEngine)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {0, 1}})
    ->ArgNames({"n", "async"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_FastEnginePath(benchmark::State& state) {
  const std::vector<KernelPath> paths = AvailableKernelPaths();
  const size_t path = static_cast<size_t>(state.range(2));
  if (path >= paths.size()) {
    state.SkipWithError("no such kernel path on this machine");
    return;
  }
  Scenario s = BenchScenario(static_cast<int>(state.range(0)), static_cast<int>(state.range(3)),
                             state.range(1) != 0, kSeed);
  s.f = static_cast<int>(state.range(4));
  FastEngine engine(std::move(s), paths[path]);
  state.SetLabel(paths[path].name);
  TimeSteps(state, engine);
}
BENCHMARK(BM_FastEnginePath)
    ->ArgsProduct({{1000, 10000, 100000, 1000000, 10000000}, {0}, {0, 1, 2, 3, 4}, {10}, {2}})
    ->ArgsProduct({{100000, 1000000}, {1}, {0, 1, 2, 3, 4}, {10}, {2}})
    ->ArgsProduct({{100000, 1000000}, {0, 1}, {0, 1, 2, 3, 4}, {20}, {5}})
    ->ArgNames({"n", "async", "path", "k", "f"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Roofline(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scenario s = BenchScenario(n, kInDegree, false, kSeed);
  std::vector<double> x(n), out(n);
  for (int i = 0; i < n; ++i) x[i] = ToDouble(s.x0[i]);
  for (auto _ : state) {
    GatherSum(s.graph, x.data(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  SetRate(state, n);
}
BENCHMARK(BM_Roofline)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Arg(10000000)
    ->ArgName("n")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Naive(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scenario s = BenchScenario(n, kInDegree, false, kSeed);
  // The baseline must compute the same thing: check it against the fast
  // engine for a few steps before timing it.
  {
    NaiveEngine naive(s);
    FastEngine fast(s);
    for (int k = 0; k < 3; ++k) {
      naive.Step();
      fast.Step();
    }
    for (int i = 0; i < n; ++i) {
      if (std::abs(naive.position(i) - fast.position(i)) >
          1e-9 * (1 + std::abs(fast.position(i)))) {
        state.SkipWithError("naive baseline disagrees with the fast engine");
        return;
      }
    }
  }
  NaiveEngine naive(s);
  for (auto _ : state) naive.Step();
  SetRate(state, n);
}
BENCHMARK(BM_Naive)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->ArgName("n")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The three engines on one small scenario, 8 steps from k = 0 per iteration
// (the exact engine's numbers grow with every step, so each iteration starts
// afresh).
constexpr int kSmallN = 1000;
constexpr int kSmallSteps = 8;

template <typename Engine>
void BM_SmallRun(benchmark::State& state) {
  const Scenario s = BenchScenario(kSmallN, kInDegree, false, kSeed);
  for (auto _ : state) {
    Engine engine(s);
    for (int k = 0; k < kSmallSteps; ++k) engine.Step();
    benchmark::DoNotOptimize(engine.position(0));
  }
  state.counters["agent_steps_per_s"] = benchmark::Counter(
      static_cast<double>(kSmallN) * kSmallSteps * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SmallRun<ExactEngine>)
    ->Name("BM_SmallRun/exact")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SmallRun<NaiveEngine>)
    ->Name("BM_SmallRun/naive")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SmallRun<FastEngine>)
    ->Name("BM_SmallRun/fast")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace dpmsr

BENCHMARK_MAIN();
