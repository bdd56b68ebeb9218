// The theorems of the paper as properties, checked under the omniscient
// adversaries of adversaries/ on graphs whose robustness the exact
// robustness library decided. Each property is named after its claim; a
// failing one saves its scenario (with the strategy, rerunnable with
// `dpmsr simulate`) as counterexample-<property>.json.
//
//  * Theorem `NecSufSynch`, sufficiency: on (f+1,f+1)-robust graphs, under
//    every adversary, the normal agents stay in S and x-bar / x-under of
//    `eqn: SecondOrderVariables` never increase / decrease.
//  * Corollary `cor:Synch`, from time 1: V contracts by 1 - beta^{n_N} eta
//    every n_N steps.
//  * Theorem `NecSufSynch`, necessity: on graphs that are not
//    (f+1,f+1)-robust (many just below: one edge short of robust), the
//    attack of the proof keeps S1 at a and S2 at b exactly.
//  * Theorem `Theorem: DelaySuf`, sufficiency: on (2f+1)-robust graphs with
//    staggered updates (tau up to 3), under every adversary, the normal
//    agents stay in S_tau and the windowed x-bar_tau / x-under_tau of
//    `eqn: DelayVarDefine` never increase / decrease.
//  * Corollary `Corollory: f-localAsycnronousSecond-Order` and the omissive
//    faults of the further results: the same with maximal f-local sets and
//    omissions.
//  * Corollary `Cor: Time-varying`: the same with jointly robust edge sets.
//  * The exact-versus-double differential check on frozen attacks of every
//    strategy.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>

#include <fmt/format.h>

#include "adversaries/attack_run.h"
#include "adversaries/measures.h"
#include "adversaries/necessity.h"
#include "crosscheck/differential.h"
#include "properties/attack_generators.h"
#include "properties/generators.h"
#include "reference/safety_interval.h"
#include "robustness/constructions.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

constexpr int kMaxAgents = 7;

// Runs the attack; at every step the normal agents are in `safe`, and the
// extremes over the last `window` times are monotone (x-bar nonincreasing,
// x-under nondecreasing) for k >= 1, as the proofs show: x-bar[k] <=
// x-bar[k-1] for k >= 2 (at k = 1 the velocity term of S may carry an agent
// beyond the initial range, which S allows).
void CheckSafeAndMonotone(const Scenario& s, const Interval& safe, int window,
                          const std::string& property) {
  AttackRun run(s);
  ExtremesWindow extremes(window);
  // Times before 0 are z[0] (x0 repeated here: no history).
  for (int w = 1; w < window; ++w) extremes.Push(NormalPositions(run.engine()));
  extremes.Push(NormalPositions(run.engine()));
  Rational upper, lower;
  while (run.engine().k() < s.steps) {
    run.Step();
    const ExactEngine& e = run.engine();
    for (int i = 0; i < s.num_agents(); ++i) {
      if (s.IsMalicious(i)) continue;
      const bool inside = safe.Contains(e.position_hat(i, e.k()));
      if (!inside) RC_LOG() << "agent " << i + 1 << " leaves the safety interval at k = " << e.k();
      DPMSR_RC_ASSERT_SCENARIO(inside, s, property);
    }
    extremes.Push(NormalPositions(e));
    const bool monotone = e.k() == 1 || (extremes.upper() <= upper && extremes.lower() >= lower);
    if (!monotone) RC_LOG() << "x-bar or x-under moves outward at k = " << e.k();
    DPMSR_RC_ASSERT_SCENARIO(monotone, s, property);
    upper = extremes.upper();
    lower = extremes.lower();
  }
  RC_TAG(StrategyName(s.malicious.empty() ? MaliciousAgent::Strategy::kPositions
                                          : s.malicious[0].strategy));
}

RC_GTEST_PROP(NecSufSynch, SufficiencyUnderEveryAdversary, ()) {
  const int f = *rc::gen::inRange(1, 3);
  const Digraph g = *genRobustDigraph(f, f + 1, f + 1, kMaxAgents);
  const Scenario s = *genAttackScenario(g, {.f = f, .max_steps = 25});
  CheckSafeAndMonotone(s, SafetyInterval(s), 2, "NecSufSynch-sufficiency");
}

// Corollary `cor:Synch` counted from time 1 (as printed, from time 0, it
// fails when the initial velocities are not zero: docs/findings.md, finding
// 7): V(1 + j n_N) <= (1 - beta^{n_N} eta)^j V(1) with eta = 1/2 and the
// lower bound of beta over every trimmed graph (adversaries/measures.h).
RC_GTEST_PROP(CorSynch, ExponentialRateFromTimeOneUnderEveryAdversary, ()) {
  const int f = *rc::gen::inRange(1, 3);
  const Digraph g = *genRobustDigraph(f, f + 1, f + 1, kMaxAgents);
  const Scenario s = *genAttackScenario(g, {.f = f, .max_steps = 25});
  const int n_normal = s.num_agents() - static_cast<int>(s.malicious.size());
  Rational beta_power = 1;
  for (int q = 0; q < n_normal; ++q) beta_power *= BetaLowerBound(s);
  const Rational factor = 1 - beta_power / 2;
  AttackRun run(s);
  ExtremesWindow window(2);
  window.Push(NormalPositions(run.engine()));
  Rational v1, bound = 1;
  while (run.engine().k() < s.steps) {
    run.Step();
    window.Push(NormalPositions(run.engine()));
    const int64_t k = run.engine().k();
    if (k == 1) v1 = window.V();
    if (k > 1 && (k - 1) % n_normal == 0) {
      bound *= factor;
      const bool holds = window.V() <= bound * v1;
      if (!holds) RC_LOG() << "V(" << k << ") exceeds the bound";
      DPMSR_RC_ASSERT_SCENARIO(holds, s, "CorSynch-rate");
    }
  }
}

RC_GTEST_PROP(NecSufSynch, NecessityAttackFreezesTheGroups, ()) {
  const int f = *rc::gen::inRange(1, 3);
  const Digraph g = *genJustBelowDigraph(f, kMaxAgents);
  const int64_t steps = *rc::gen::inRange(1, 40);
  const NecessityAttack attack = BuildNecessityAttack(g, f, Rational(1, 2), Rational(5, 2), steps);
  AttackRun run(attack.scenario);
  const RobustnessPair& c = attack.certificate;
  while (run.engine().k() < steps) {
    run.Step();
    for (const auto& [set, value] : {std::pair{&c.s1, &attack.a}, std::pair{&c.s2, &attack.b}}) {
      for (int i : *set) {
        if (run.scenario().IsMalicious(i)) continue;
        const bool frozen = run.engine().position(i) == *value;
        if (!frozen) RC_LOG() << "agent " << i + 1 << " moved at k = " << run.engine().k();
        DPMSR_RC_ASSERT_SCENARIO(frozen, run.scenario(), "NecSufSynch-necessity");
      }
    }
  }
  RC_TAG(c.cost() == 0 ? "no malicious agent needed" : "malicious X sets");
}

RC_GTEST_PROP(DelaySuf, SufficiencyUnderEveryAdversaryWithAsynchrony, ()) {
  const int f = 1;
  const Digraph g = *genRobustDigraph(f, 2 * f + 1, 1, kMaxAgents);
  const bool omissions = *rc::gen::arbitrary<bool>();
  const Scenario s = *genAttackScenario(
      g, {.f = f, .max_steps = 25, .asynchronous = true, .omissions = omissions});
  CheckSafeAndMonotone(s, DelaySafetyInterval(s), static_cast<int>(s.tau) + 2,
                       "DelaySuf-sufficiency");
  RC_TAG(omissions ? "with omissions" : "no omissions");
}

// Corollary `Corollory: f-localAsycnronousSecond-Order`: the same with a
// maximal f-local malicious set (at most f in every normal agent's
// neighbourhood), with and without omissions, on the circulants C(14, 3) and
// C(16, 3) (each agent receives i +- 1..3; 3-robust, decided exactly), where
// agents 7 apart share no out-neighbour, so an f-local set holds more than f.
RC_GTEST_PROP(FLocalAsynchronous, SufficiencyUnderEveryAdversary, ()) {
  const int f = 1;
  const Digraph g = CirculantGraph(*rc::gen::element(14, 16), 3);
  RC_ASSERT(DecideRobustness(g, 2 * f + 1, 1).verdict == Verdict::kRobust);
  const Scenario s = *genAttackScenario(g, {.f = f,
                                            .max_steps = 25,
                                            .asynchronous = true,
                                            .model = MaliciousModel::kFLocal,
                                            .omissions = *rc::gen::arbitrary<bool>()});
  // The worst-case search of more than two colluders is too slow for the
  // budget (candidates^agents combinations per step).
  RC_PRE(s.malicious[0].strategy != MaliciousAgent::Strategy::kWorstCase ||
         s.malicious.size() <= 2);
  CheckSafeAndMonotone(s, DelaySafetyInterval(s), static_cast<int>(s.tau) + 2,
                       "f-local-asynchronous");
  RC_TAG(s.malicious.size() > static_cast<size_t>(f) ? "more than f in all" : "at most f in all");
}

// Corollary `Cor: Time-varying`: G0[k] cycles through h = 2 or 3 random
// pieces of a 3-robust graph (jointly 3-robust with horizon h), tau = h:
// S_tau and the windowed monotone quantities under every adversary.
RC_GTEST_PROP(TimeVarying, SufficiencyUnderEveryAdversary, ()) {
  const int f = 1;
  const Digraph g = *genRobustDigraph(f, 2 * f + 1, 1, kMaxAgents);
  const Scenario s = *genAttackScenario(g, {.f = f, .max_steps = 25, .time_varying = true});
  CheckSafeAndMonotone(s, DelaySafetyInterval(s), static_cast<int>(s.tau) + 2, "time-varying");
  RC_TAG(fmt::format("h = {}", s.edge_set_period));
}

// The frozen attack is an ordinary scenario: the fast engine must agree with
// the exact one on it under the rule of crosscheck/differential.h.
RC_GTEST_PROP(FrozenAttackDifferential, EveryStrategyAgreesAcrossEngines, ()) {
  const int f = *rc::gen::inRange(1, 3);
  const bool asynchronous = *rc::gen::arbitrary<bool>();
  const Digraph g = *genDigraph(*rc::gen::inRange(2 * f + 1, kMaxAgents + 1));
  const Scenario s = *genAttackScenario(g, {.f = f, .max_steps = 20, .asynchronous = asynchronous});
  AttackRun run(s);
  run.Run();
  const Scenario frozen = run.Frozen();
  const DifferentialResult r = RunDifferential(frozen);
  RC_CLASSIFY(r.outcome == DifferentialResult::Outcome::kNearTie, "near tie");
  RC_LOG() << r.message << "\n";
  DPMSR_RC_ASSERT_SCENARIO(r.outcome != DifferentialResult::Outcome::kMismatch, frozen,
                           "frozen-attack-differential");
  RC_TAG(StrategyName(s.malicious[0].strategy));
}

}  // namespace
}  // namespace dpmsr
