// Exact-engine throughput (agent-steps per second) and the size of the
// exact state (bits of x_i[K], reduced) for n = 5, 20, 100, and, measured
// in the same run, the paper's synchronous example for 400 steps against a
// straightforward Python model written with fractions
// (bench/python_fractions_model.py), whose final state must be identical.
#include <cstdio>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "model/scenario_json.h"
#include "reference/exact_engine.h"
#include "test_support/child_process.h"

namespace dpmsr {
namespace {

Scenario PaperSync(int64_t steps) {
  Scenario s = ParseScenario(R"({"agents": 5,
    "edges": [[1,2],[1,4],[1,5],[2,1],[2,3],[2,4],[2,5],[4,1],[4,2],[4,3],[4,5],[5,3]],
    "T": "0.3", "alpha": "3.67", "f": 1,
    "x0": ["10","4","2.5","1","8"], "v0": ["0","-6","-5","1","4"],
    "malicious": {"1": {"positions": ["10"]}}})",
                             "paper");
  s.steps = steps;
  return s;
}

// n agents, each with min(n-1, 6) random in-neighbours, f = 1, one malicious
// agent fixed far away, seeded; positions are multiples of 1/4.
Scenario Random(int n, int64_t steps) {
  std::mt19937 rng(n);
  std::vector<Edge> edges;
  const int degree = std::min(n - 1, 6);
  for (int i = 0; i < n; ++i) {
    std::vector<int> others;
    for (int j = 0; j < n; ++j)
      if (j != i) others.push_back(j);
    std::shuffle(others.begin(), others.end(), rng);
    for (int q = 0; q < degree; ++q) edges.push_back({others[q], i});
  }
  Scenario s;
  s.graph = Digraph(n, edges);
  s.T = Rational(3, 10);
  s.alpha = Rational(367, 100);
  s.f = 1;
  std::uniform_int_distribution<int> value(-40, 40);
  for (int i = 0; i < n; ++i) {
    s.x0.push_back(Rational(value(rng), 4));
    s.v0.push_back(Rational(value(rng), 4));
  }
  s.delta.assign(n, Rational(0));
  s.updates.assign(n, UpdateSchedule{});
  MaliciousAgent m;
  m.positions = {Rational(100)};
  s.malicious.push_back(m);
  s.steps = steps;
  return s;
}

void RunAndReport(benchmark::State& state, const Scenario& s) {
  size_t bits = 0;
  for (auto _ : state) {
    ExactEngine e(s);
    while (e.k() < s.steps) e.Step();
    state.PauseTiming();
    bits = 0;
    for (int i = 0; i < s.num_agents(); ++i) bits = std::max(bits, BitLength(e.position(i)));
    state.ResumeTiming();
  }
  state.counters["agent_steps_per_s"] = benchmark::Counter(
      static_cast<double>(s.num_agents() * s.steps), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["max_position_bits"] = static_cast<double>(bits);
}

void BM_ExactPaperSync(benchmark::State& state) { RunAndReport(state, PaperSync(state.range(0))); }
BENCHMARK(BM_ExactPaperSync)->Arg(400)->Unit(benchmark::kMillisecond);

void BM_ExactRandom(benchmark::State& state) {
  RunAndReport(state, Random(static_cast<int>(state.range(0)), state.range(1)));
}
BENCHMARK(BM_ExactRandom)
    ->Args({5, 100})
    ->Args({20, 100})
    ->Args({100, 100})
    ->Unit(benchmark::kMillisecond);

// The Python model times its own simulation (interpreter start excluded):
// best of 3 runs per iteration, reported as manual time.
void BM_PythonFractionsPaperSync(benchmark::State& state) {
  const std::string command = std::string("python3 ") + DPMSR_SOURCE_DIR +
                              "/bench/python_fractions_model.py " + std::to_string(state.range(0)) +
                              " --repeat 3";
  for (auto _ : state) {
    const test::ProcessResult result = test::RunShell(command);
    double seconds = -1;
    if (result.exit_code != 0 || std::sscanf(result.out.c_str(), "seconds=%lf", &seconds) != 1) {
      state.SkipWithError("python3 bench/python_fractions_model.py did not run");
      return;
    }
    state.SetIterationTime(seconds);
  }
  state.counters["agent_steps_per_s"] = benchmark::Counter(
      static_cast<double>(5 * state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PythonFractionsPaperSync)
    ->Arg(400)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dpmsr

BENCHMARK_MAIN();
