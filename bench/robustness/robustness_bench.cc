// Exact (r,s)-robustness benchmarks. Each case is one seeded graph;
// counters: n, decided (1 when the answer is exact within the time limit),
// value (the largest r, or the sum of the profile). Families:
//   Profile16/{plain,exhaustive,bnb,portfolio}/seed  n = 16, 20 seeds of
//                                     mixed density; plain = untabulated
//                                     brute force
//   Profile25/p/seed                  n = 25, p in {0.3, 0.5, 0.8}, 60 s cap
//   MaxR/{exhaustive,bnb,portfolio,cbc}/n/seed  largest r of ER(n, 0.5):
//                                     the plot
//   Profile40/p/seed, KIn100/k/seed,  (only with DPMSR_ROBUSTNESS_FULL=1:
//   KInThreshold/{portfolio,clasp}/k/seed  they can take hours; caps 600 s
//                                      and 120 s per graph, or
//                                      DPMSR_ROBUSTNESS_LIMIT seconds)
// CBC solves the exported Usevitch-Panagou MILP (robustness/milp.h), clasp
// the exported closed-pair formula (robustness/opb.h).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "robustness/constructions.h"
#include "robustness/milp.h"
#include "robustness/opb.h"
#include "robustness/robustness.h"
#include "test_support/solvers.h"

namespace dpmsr {
namespace {

RobustnessOptions Options(RobustnessAlgorithm a, double limit_seconds) {
  RobustnessOptions o;
  o.algorithm = a;
  // DPMSR_ROBUSTNESS_PROOF_WORK=0 measures the portfolio without the
  // sufficient conditions (the before of their introduction).
  if (const char* work = std::getenv("DPMSR_ROBUSTNESS_PROOF_WORK")) {
    o.proof_work = std::atoll(work);
  }
  o.deadline = std::chrono::steady_clock::now() +
               std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                   std::chrono::duration<double>(limit_seconds));
  return o;
}

void RunProfile(benchmark::State& state, const Digraph& g, RobustnessAlgorithm a, double limit) {
  bool complete = true;
  int sum = 0;
  for (auto _ : state) {
    RobustnessProfile p = ComputeProfile(g, Options(a, limit));
    complete = p.complete();
    sum = 0;
    for (int s : p.s_upper) sum += s;
  }
  state.counters["n"] = g.num_agents();
  state.counters["decided"] = complete;
  state.counters["value"] = sum;
}

void RunMaxR(benchmark::State& state, const Digraph& g, RobustnessAlgorithm a, double limit) {
  MaxRResult m;
  for (auto _ : state) m = MaxRobustness(g, Options(a, limit));
  state.counters["n"] = g.num_agents();
  state.counters["decided"] = m.lower == m.upper;
  state.counters["value"] = m.upper;
}

// CBC on the largest-r programme, `limit` seconds.
void RunCbc(benchmark::State& state, const Digraph& g, double limit) {
  const std::string lp = MaxRobustnessLp(g);
  bool decided = false;
  double value = -1;
  for (auto _ : state) {
    const test::ProcessResult result = test::RunCbc(lp, limit);
    if (result.exit_code != 0) {
      // CBC 2.10.8 aborts on some of these programmes (an assertion in
      // CbcModel::reducedCostFix); a missing cbc also lands here.
      state.SkipWithError(("cbc exited with status " + std::to_string(result.exit_code)).c_str());
      return;
    }
    try {
      std::optional<double> v = ParseCbcSolution(result.out);
      decided = v.has_value();
      value = v.value_or(-1);
    } catch (const std::runtime_error&) {
      decided = false;
    }
  }
  state.counters["n"] = g.num_agents();
  state.counters["decided"] = decided;
  state.counters["value"] = value;
}

// The threshold question "r-robust?" (two disjoint closed sets), by the
// portfolio: value 1 when robust, 0 when not.
void RunThreshold(benchmark::State& state, const Digraph& g, int r, double limit) {
  RobustnessDecision d;
  for (auto _ : state)
    d = DecideRobustness(g, r, 1, Options(RobustnessAlgorithm::kPortfolio, limit));
  state.counters["n"] = g.num_agents();
  state.counters["decided"] = d.verdict != Verdict::kUndecided;
  state.counters["value"] = d.verdict == Verdict::kRobust;
}

// The same question as ClosedPairsOpb solved by clasp (configuration frumpy,
// the fastest of clasp's six on these formulas), `limit` seconds; a model
// must pass CheckCertificate.
void RunClasp(benchmark::State& state, const Digraph& g, int r, double limit) {
  const std::string opb = ClosedPairsOpb(g, r);
  bool decided = false;
  double value = -1;
  for (auto _ : state) {
    const test::ProcessResult result = test::RunClasp(
        opb, {"--configuration=frumpy", "--time-limit=" + std::to_string(static_cast<int>(limit))});
    if (result.exit_code == 127 || result.exit_code >= 128) {
      state.SkipWithError(
          ("clasp failed to run, status " + std::to_string(result.exit_code)).c_str());
      return;
    }
    const std::string& text = result.out;
    try {
      std::optional<RobustnessPair> pair = ParseOpbSolution(text, g.num_agents(), r);
      if (pair && !CheckCertificate(g, r, 1, *pair).empty()) {
        state.SkipWithError("clasp's model is not a pair of disjoint closed sets");
        return;
      }
      decided = true;
      value = !pair.has_value();
    } catch (const std::runtime_error&) {
      decided = false;  // UNKNOWN: the time limit
    }
  }
  state.counters["n"] = g.num_agents();
  state.counters["decided"] = decided;
  state.counters["value"] = value;
}

// The plain brute force of the target's baseline ("about 6 s for one
// 16-node profile"): for every r, every unordered pair of disjoint nonempty
// subsets, X^r computed from scratch, no tables and no pruning. Returns the sum of
// the profile, to compare with the other algorithms.
int PlainBruteForceProfileSum(const Digraph& g) {
  const int n = g.num_agents();
  const uint32_t full = (uint32_t{1} << n) - 1;
  std::vector<uint32_t> in(n, 0);
  for (int v = 0; v < n; ++v) {
    for (int u : g.in_neighbours(v)) in[v] |= uint32_t{1} << u;
  }
  // |X^r_S| and whether X^r_S != S.
  auto x = [&](uint32_t set, int r, bool& has_t) {
    int count = 0;
    has_t = false;
    for (uint32_t rest = set; rest; rest &= rest - 1) {
      int v = __builtin_ctz(rest);
      if (__builtin_popcount(in[v] & ~set) >= r)
        ++count;
      else
        has_t = true;
    }
    return count;
  };
  int sum = 0;
  for (int r = 1; r <= (n + 1) / 2; ++r) {
    int best = n;
    for (uint32_t s1 = 1; s1 <= full; ++s1) {
      bool t1;
      int x1 = x(s1, r, t1);
      uint32_t low = s1 & (~s1 + 1);
      uint32_t cand = full & ~s1 & ~((low << 1) - 1);
      for (uint32_t s2 = cand; s2; s2 = (s2 - 1) & cand) {
        bool t2;
        int x2 = x(s2, r, t2);
        if (t1 && t2 && x1 + x2 < best) best = x1 + x2;
      }
    }
    sum += best;
  }
  return sum;
}

double MixedDensity(int seed) {
  const double kP[] = {0.2, 0.35, 0.5, 0.65, 0.8};
  return kP[seed % 5];
}

// Registers one benchmark run once (wall time, milliseconds).
template <typename F>
void Once(const std::string& name, F run) {
  benchmark::RegisterBenchmark(name.c_str(), run)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->Iterations(1);
}

// Profile16/{plain,exhaustive,bnb,portfolio}/seed.
void RegisterProfile16() {
  for (int seed = 1; seed <= 20; ++seed) {
    Digraph g = ErdosRenyiDigraph(16, MixedDensity(seed), seed);
    Once("Profile16/plain/" + std::to_string(seed), [g](benchmark::State& s) {
      int sum = 0;
      for (auto _ : s) sum = PlainBruteForceProfileSum(g);
      s.counters["n"] = g.num_agents();
      s.counters["decided"] = 1;
      s.counters["value"] = sum;
    });
    for (auto a : {RobustnessAlgorithm::kExhaustive, RobustnessAlgorithm::kBranchAndBound,
                   RobustnessAlgorithm::kPortfolio}) {
      benchmark::RegisterBenchmark(
          ("Profile16/" + std::string(AlgorithmName(a)) + "/" + std::to_string(seed)).c_str(),
          [g, a](benchmark::State& s) { RunProfile(s, g, a, 600); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
}

// Profile{25,40}/p/seed: full profiles by the portfolio, `limit` seconds.
void RegisterProfiles(int n, double limit) {
  for (double p : {0.3, 0.5, 0.8}) {
    for (int seed = 1; seed <= 10; ++seed) {
      Digraph g = ErdosRenyiDigraph(n, p, seed);
      Once("Profile" + std::to_string(n) + "/" + std::to_string(p).substr(0, 3) + "/" +
               std::to_string(seed),
           [g, limit](benchmark::State& s) {
             RunProfile(s, g, RobustnessAlgorithm::kPortfolio, limit);
           });
    }
  }
}

// MaxR/{exhaustive,bnb,portfolio,cbc}/n/seed: the largest r of ER(n, 0.5).
void RegisterMaxR(int max_n) {
  for (int n = 10; n <= max_n; n += 2) {
    for (int seed = 1; seed <= 3; ++seed) {
      Digraph g = ErdosRenyiDigraph(n, 0.5, seed);
      std::string tail = "/" + std::to_string(n) + "/" + std::to_string(seed);
      if (n <= 20) {
        Once("MaxR/exhaustive" + tail,
             [g](benchmark::State& s) { RunMaxR(s, g, RobustnessAlgorithm::kExhaustive, 600); });
      }
      for (auto a : {RobustnessAlgorithm::kBranchAndBound, RobustnessAlgorithm::kPortfolio}) {
        Once("MaxR/" + std::string(AlgorithmName(a)) + tail,
             [g, a](benchmark::State& s) { RunMaxR(s, g, a, 600); });
      }
      if (n <= 30) Once("MaxR/cbc" + tail, [g](benchmark::State& s) { RunCbc(s, g, 120); });
    }
  }
}

// KIn100/k/seed: the largest r of 100-agent k-in digraphs; KInThreshold:
// their hard thresholds, r = ceil(k/2), by the portfolio and by clasp on the
// exported formula.
void RegisterKIn100(double limit) {
  for (int k = 6; k <= 10; ++k) {
    for (int seed = 1; seed <= 5; ++seed) {
      Digraph g = KInDigraph(100, k, seed);
      Once("KIn100/" + std::to_string(k) + "/" + std::to_string(seed),
           [g, limit](benchmark::State& s) {
             RunMaxR(s, g, RobustnessAlgorithm::kPortfolio, limit);
           });
    }
  }
  for (int k : {7, 9, 10}) {
    for (int seed = 1; seed <= 5; ++seed) {
      Digraph g = KInDigraph(100, k, seed);
      const int r = (k + 1) / 2;
      const std::string tail = "/" + std::to_string(k) + "/" + std::to_string(seed);
      Once("KInThreshold/portfolio" + tail,
           [g, r, limit](benchmark::State& s) { RunThreshold(s, g, r, limit); });
      Once("KInThreshold/clasp" + tail,
           [g, r, limit](benchmark::State& s) { RunClasp(s, g, r, limit); });
    }
  }
}

void Register() {
  const bool full = std::getenv("DPMSR_ROBUSTNESS_FULL") != nullptr;
  RegisterProfile16();
  RegisterProfiles(25, 60);
  RegisterMaxR(full ? 40 : 30);
  if (!full) return;
  const char* cap = std::getenv("DPMSR_ROBUSTNESS_LIMIT");
  RegisterProfiles(40, cap ? std::atof(cap) : 600);
  RegisterKIn100(cap ? std::atof(cap) : 120);
}

}  // namespace
}  // namespace dpmsr

int main(int argc, char** argv) {
  dpmsr::Register();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
