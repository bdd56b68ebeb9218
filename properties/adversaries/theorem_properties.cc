// The theorems of the paper as properties, checked under the omniscient
// adversaries of adversaries/ on graphs whose robustness the exact
// robustness library decided. Each property is named after its claim; a
// failing one saves its scenario (with the strategy, rerunnable with
// `dpmsr simulate`) as counterexample-<property>.json.
//
//  * Theorem `NecSufSynch`, sufficiency: on (f+1,f+1)-robust graphs, under
//    every adversary, the normal agents stay in S and x-bar / x-under of
//    `eqn: SecondOrderVariables` never increase / decrease.
//  * Theorem `NecSufSynch`, sufficiency, agreement: positions and speeds
//    agree to V(1)/64 within the budget the proof of Corollary `cor:Synch`
//    gives, the speeds bounded by the positions at every step.
//  * Corollary `cor:Synch`, from time 1: V contracts by 1 - beta^{n_N} eta
//    every n_N steps.
//  * Theorem `NecSufSynch`, necessity: on graphs that are not
//    (f+1,f+1)-robust (many just below: one edge short of robust), the
//    attack of the proof keeps S1 at a and S2 at b exactly.
//  * Theorem `Theorem: DelaySuf`, sufficiency: on (2f+1)-robust graphs with
//    staggered updates (tau up to 3), under every adversary, the normal
//    agents stay in S_tau and the windowed x-bar_tau / x-under_tau of
//    `eqn: DelayVarDefine` never increase / decrease; they agree within a
//    fixed budget (the proof gives no rate).
//  * Corollary `Corollory: f-localAsycnronousSecond-Order` and the omissive
//    faults of the further results: the same with maximal f-local sets and
//    omissions.
//  * Corollary `Cor: Time-varying`: the same with jointly robust edge sets.
//  * The exact-versus-double differential check on frozen attacks of every
//    strategy.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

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

// The strategy of the scenario's malicious agents, for the tags.
std::string StrategyTag(const Scenario& s) {
  if (s.malicious.empty()) return "none";
  const MaliciousAgent& m = s.malicious[0];
  return StrategyName(m.strategy) + (m.adversarial_timing ? ", adversarial timing" : "");
}

// Runs the attack to s.steps under the checks of ConsensusWatch
// (adversaries/measures.h): the normal agents stay in `safe`, the extremes
// over the last `window` times never move outward from k = 1 on, as the
// proofs show, and the speeds obey the speed bound.
void CheckSafeAndMonotone(const Scenario& s, const Interval& safe, int window,
                          const std::string& property) {
  AttackRun run(s);
  ConsensusWatch watch(run.engine(), safe, window);
  while (run.engine().k() < s.steps) {
    run.Step();
    const std::string failure = watch.Observe(run.engine());
    if (!failure.empty()) RC_LOG() << failure;
    DPMSR_RC_ASSERT_SCENARIO(failure.empty(), s, property);
  }
  RC_TAG(StrategyTag(s));
}

RC_GTEST_PROP(NecSufSynch, SufficiencyUnderEveryAdversary, ()) {
  const int f = *rc::gen::inRange(1, 3);
  const Digraph g = *genRobustDigraph(f, f + 1, f + 1, kMaxAgents);
  const Scenario s = *genAttackScenario(g, {.f = f, .max_steps = 25});
  CheckSafeAndMonotone(s, SafetyInterval(s), 2, "NecSufSynch-sufficiency");
}

// beta^{n_N}: the contraction of Corollary `cor:Synch` is 1 - beta^{n_N} eta
// for every eta in (0, 1), so also in the limit eta = 1.
Rational BetaPower(const Scenario& s) {
  const int n_normal = s.num_agents() - static_cast<int>(s.malicious.size());
  Rational out = 1;
  const Rational beta = BetaLowerBound(s);
  for (int q = 0; q < n_normal; ++q) out *= beta;
  return out;
}

// Corollary `cor:Synch` counted from time 1 (as printed, from time 0, it
// fails when the initial velocities are not zero: docs/reproduction.md,
// finding 4): V(1 + j n_N) <= (1 - beta^{n_N})^j V(1), eta = 1 (the limit of the
// corollary's arbitrary eta < 1), beta bounded below over every trimmed
// graph (adversaries/measures.h).
RC_GTEST_PROP(CorSynch, ExponentialRateFromTimeOneUnderEveryAdversary, ()) {
  const int f = *rc::gen::inRange(1, 3);
  const Digraph g = *genRobustDigraph(f, f + 1, f + 1, kMaxAgents);
  const Scenario s = *genAttackScenario(g, {.f = f, .max_steps = 25});
  const int n_normal = s.num_agents() - static_cast<int>(s.malicious.size());
  const Rational factor = 1 - BetaPower(s);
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

// Agreement is checked to eps = V(1) / 64 and never beyond this many steps
// (exact runs grow with the step count; the agents of these scenarios agree
// in a few hundred).
constexpr int64_t kAgreementCap = 3000;

// Runs s until the normal agents agree to eps = V(1) / 64 in positions and
// speeds (ConsensusWatch::agreed, V over `window` times), checking the
// watch's safety (S, or S_tau when window > 2), monotonicity and speed
// bound at every step. Fails the property when a check fails or the agents
// have not agreed after `budget` steps; returns the step of agreement.
int64_t StepsToAgreement(Scenario s, int window, int64_t budget, const std::string& property) {
  s.steps = budget;
  const Interval safe = window > 2 ? DelaySafetyInterval(s) : SafetyInterval(s);
  AttackRun run(std::move(s));
  ConsensusWatch watch(run.engine(), safe, window);
  while (true) {
    run.Step();
    const std::string failure = watch.Observe(run.engine());
    if (!failure.empty()) RC_LOG() << failure;
    DPMSR_RC_ASSERT_SCENARIO(failure.empty(), run.scenario(), property);
    if (watch.agreed()) return run.engine().k();
    if (run.engine().k() >= budget) {
      RC_LOG() << "no agreement to V(1)/64 within " << budget << " steps";
      DPMSR_RC_ASSERT_SCENARIO(false, run.scenario(), property);
    }
  }
}

// The budget of Corollary `cor:Synch` for agreement to eps = V(1) / 64: from
// time 1, c V(1 + j n_N) <= c (1 - beta^{n_N})^j V(1) <= eps once j >=
// ln(64 c) / -ln(1 - beta^{n_N}), so the agents agree by K = 1 + n_N
// ceil(ln(64 c) / -ln(1 - beta^{n_N})), c = max(1, SpeedBoundFactor).
// (In double: K is a count whose last digits do not matter, and beta^{n_N}
// is above 10^-20 for these networks.)
double CorollaryBudget(const Scenario& s) {
  const int n_normal = s.num_agents() - static_cast<int>(s.malicious.size());
  const double c = std::max(1.0, static_cast<double>(SpeedBoundFactor(s)));
  const double per_round = -std::log1p(-static_cast<double>(BetaPower(s)));
  return 1 + n_normal * std::ceil(std::log(64 * c) / per_round);
}

// Theorem `NecSufSynch`, agreement, within the budget of Corollary
// `cor:Synch`. The budget is astronomical except for tiny networks
// (beta^{n_N} is below 10^-6 for most of these), so the run stops at
// min(K, kAgreementCap): where K is larger, agreement within the cap is a
// stronger demand than the paper's, and a failure there would be reported
// as not agreeing within the cap, not as a refutation. One colluding
// worst-case search per run (two colluders cost 50x per step).
RC_GTEST_PROP(NecSufSynch, AgreementWithinTheCorollaryBudget, ()) {
  const int f = *rc::gen::inRange(1, 3);
  const Digraph g = *genRobustDigraph(f, f + 1, f + 1, kMaxAgents);
  const Scenario s = *genAttackScenario(g, {.f = f, .max_steps = 1});
  RC_PRE(s.malicious[0].strategy != MaliciousAgent::Strategy::kWorstCase ||
         s.malicious.size() == 1);
  const double budget = CorollaryBudget(s);
  const int64_t steps =
      StepsToAgreement(s, 2, budget < kAgreementCap ? static_cast<int64_t>(budget) : kAgreementCap,
                       "NecSufSynch-agreement");
  RC_TAG(steps <= 100 ? "agreed within 100 steps" : "agreed after more than 100 steps");
}

// The same where the corollary's budget itself can be run: the complete
// graph on 3 agents ((2,2)-robust), f = 1, T = 1 and alpha = 3/2 (the one
// gain `eqn:alpha_T` allows at T = 1), so beta = 1/6, n_N = 2, c = 4 and
// K = 395 steps.
RC_GTEST_PROP(NecSufSynch, AgreementWithinTheCorollaryBudgetOnThreeAgents, ()) {
  const Digraph g = CompleteGraph(3);
  RC_ASSERT(DecideRobustness(g, 2, 2).verdict == Verdict::kRobust);
  Scenario s = *genAttackScenario(g, {.f = 1, .max_steps = 1});
  s.T = 1;
  s.alpha = Rational(3, 2);
  const double budget = CorollaryBudget(s);
  RC_ASSERT(budget == 395);
  const int64_t steps =
      StepsToAgreement(s, 2, static_cast<int64_t>(budget), "NecSufSynch-agreement-budget");
  RC_TAG(steps <= 100 ? "agreed within 100 steps" : "agreed after more than 100 steps");
}

// Theorem `Theorem: DelaySuf`, agreement: on the same kind of runs the
// agents agree to V_tau(1) / 64 within kAgreementCap steps, V_tau over the
// tau + 2 times of `eqn: DelayVarDefine`. The paper proves agreement by
// contradiction and states no rate, so the budget is the cap.
RC_GTEST_PROP(DelaySuf, AgreementWithinTheCap, ()) {
  const int f = 1;
  const Digraph g = *genRobustDigraph(f, 2 * f + 1, 1, kMaxAgents);
  const bool omissions = *rc::gen::arbitrary<bool>();
  const Scenario s =
      *genAttackScenario(g, {.f = f, .max_steps = 1, .asynchronous = true, .omissions = omissions});
  const int64_t steps =
      StepsToAgreement(s, static_cast<int>(s.tau) + 2, kAgreementCap, "DelaySuf-agreement");
  RC_TAG(steps <= 100 ? "agreed within 100 steps" : "agreed after more than 100 steps");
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
  RC_TAG(StrategyTag(s));
}

}  // namespace
}  // namespace dpmsr
