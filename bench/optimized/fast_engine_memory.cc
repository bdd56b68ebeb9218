// Peak memory of a large fast-engine run (target: below 64 bytes per edge
// at n = 10^6, tau = 5, graph generation included).
//   fast_engine_memory N ASYNC [STEPS]
// builds BenchScenario(N, 10, ASYNC) (ASYNC = 1: tau = 5), moves it into a
// FastEngine, runs STEPS steps (default 10) and prints the peak resident set
// (VmHWM) and resident set after each phase, in bytes per edge.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "bench/optimized/bench_scenarios.h"
#include "optimized/fast_engine.h"

namespace {

// A field of /proc/self/status in bytes (the kernel reports kB).
double StatusBytes(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key + ":", 0) == 0) return std::atof(line.c_str() + key.size() + 1) * 1024;
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s N ASYNC [STEPS]\n", argv[0]);
    return 2;
  }
  const int n = std::atoi(argv[1]);
  const bool asynchronous = std::atoi(argv[2]) != 0;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 10;
  dpmsr::Scenario s = dpmsr::BenchScenario(n, 10, asynchronous, 1);
  const double edges = s.graph.num_edges();
  const double after_scenario = StatusBytes("VmRSS");
  dpmsr::FastEngine engine(std::move(s));
  const double after_engine = StatusBytes("VmRSS");
  for (int k = 0; k < steps; ++k) engine.Step();
  std::printf("n = %d, edges = %.0f, tau = %lld, %d steps\n", n, edges,
              static_cast<long long>(engine.scenario().tau), steps);
  std::printf(
      "resident after scenario: %.1f B/edge, after engine: %.1f B/edge, peak (VmHWM): %.1f "
      "B/edge\n",
      after_scenario / edges, after_engine / edges, StatusBytes("VmHWM") / edges);
  return 0;
}
