// The spread each adaptive adversary reaches when it chooses its moves from
// the double engine's positions (verification/certified.h, ChosenInDoubles)
// against the same adversary on the exact engine (AttackRun), on the
// attacks of bench/adversaries/attack_bench.sh and the other adaptive
// strategies: the Fig. 1 example with agent 1 malicious (f = 1) and the
// complete graph of 7 agents with agents 1 and 2 (f = 2), 100 steps. The
// spread is V = x-bar - x-under at k = 100 (window 2) of the exact run of
// each attack. Prints one JSON line per case: both spreads, their relative
// difference and both wall times.
#include <chrono>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "adversaries/attack_run.h"
#include "adversaries/attack_setup.h"
#include "adversaries/measures.h"
#include "reference/exact_engine.h"
#include "robustness/constructions.h"
#include "test_support/examples.h"
#include "verification/certified.h"

namespace dpmsr {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// V at the last step of an exact run of `s` (scripted or adaptive).
Rational FinalSpread(const Scenario& s) {
  AttackRun run(s);
  ExtremesWindow window(2);
  window.Push(NormalPositions(run.engine()));
  while (run.engine().k() < s.steps) {
    run.Step();
    window.Push(NormalPositions(run.engine()));
  }
  return window.V();
}

MaliciousAgent Strategy(MaliciousAgent::Strategy kind, int side, int horizon) {
  MaliciousAgent a;
  a.strategy = kind;
  a.side = side;
  a.objective = AttackObjective::kSpread;
  a.horizon = horizon;
  return a;
}

void Case(const std::string& name, Scenario s, const std::vector<int>& malicious,
          const MaliciousAgent& strategy) {
  s.steps = 100;
  SetMalicious(s, malicious, strategy);
  auto start = Clock::now();
  const Rational exact = FinalSpread(s);
  const double exact_seconds = Seconds(start);
  start = Clock::now();
  const Scenario chosen = ChosenInDoubles(s, s.steps);
  const double chosen_seconds = Seconds(start);
  const Rational doubles = FinalSpread(chosen);
  const double e = ToDouble(exact), d = ToDouble(doubles);
  fmt::print(
      "{{\"case\":\"{}\",\"steps\":{},\"exact_spread\":{:.9g},\"doubles_spread\":{:.9g},"
      "\"relative_difference\":{:.3g},\"exact_seconds\":{:.3f},\"doubles_seconds\":{:.3f}}}\n",
      name, chosen.steps, e, d, e == 0 ? 0.0 : (d - e) / e, exact_seconds, chosen_seconds);
}

void Main() {
  using S = MaliciousAgent::Strategy;
  const Scenario fig1 = test::LoadExample("paper-sync-dpmsr");
  const Scenario k7 = AttackScenario(CompleteGraph(7), 2, MaliciousModel::kFTotal, 100, 1);
  Case("fig1-f1 worst-case h2", fig1, {0}, Strategy(S::kWorstCase, 1, 2));
  Case("fig1-f1 worst-case h1", fig1, {0}, Strategy(S::kWorstCase, 1, 1));
  Case("fig1-f1 inside-trim up", fig1, {0}, Strategy(S::kInsideTrim, 1, 1));
  Case("fig1-f1 inside-trim down", fig1, {0}, Strategy(S::kInsideTrim, -1, 1));
  Case("fig1-f1 two-faced", fig1, {0}, Strategy(S::kTwoFaced, 1, 1));
  Case("k7-f2 worst-case h2", k7, {0, 1}, Strategy(S::kWorstCase, 1, 2));
  Case("k7-f2 worst-case h1", k7, {0, 1}, Strategy(S::kWorstCase, 1, 1));
  Case("k7-f2 inside-trim up", k7, {0, 1}, Strategy(S::kInsideTrim, 1, 1));
  Case("k7-f2 two-faced", k7, {0, 1}, Strategy(S::kTwoFaced, 1, 1));
}

}  // namespace
}  // namespace dpmsr

int main() {
  dpmsr::Main();
  return 0;
}
