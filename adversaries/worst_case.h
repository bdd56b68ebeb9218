// The worst-case search: the malicious agents with strategy "worst-case"
// collude; before each step they try every combination of their candidate
// positions x_m[k+1], look L steps ahead on a copy of the exact engine
// (holding the combination), and take the combination that maximises the
// objective at the end of the look-ahead. The look-ahead counts from the
// first step the choice acts on the normal positions: x_m[k+1] is sampled
// at k+1 and moves x-hat^N[k+2], so the copy runs to k + L + 1. Exact, in
// the reference engine.
//
// Candidates of each agent m: the kept-range ends (both sides) of every
// sampling of x_m[k+1] by a normal agent (adversaries/sampling.h) and the
// midpoint of each such pair, the ends of the safety interval (S, or S_tau
// when the scenario is asynchronous), the current extremes of the normal
// positions, and x_m[k] itself.
//
// Objectives, at the end t = k + L + 1 of the look-ahead (normal agents):
//   spread  V[t] = x-bar - x-under of `eqn: SecondOrderVariables`
//           (windowed over tau + 2 times as `eqn: DelayVarDefine`), over
//           the positions of the look-ahead (times k .. t);
//   bias    |mean of x-hat^N[t] - mean of x-hat^N[0]|: how far the attack
//           moves the normal agents from where they started;
//   rate    min over l = k+1..t of V[l] / V[l-1] (1 when V[l-1] = 0): the
//           fastest contraction of V in the look-ahead, which the attack
//           keeps as slow as it can.
// A tie of the objective goes to the larger spread of x-hat^N[t] alone (the
// windowed V is often set by the oldest times of its window, which the
// choice cannot move: then the last positions still tell the combinations
// apart), and a tie of both to the first combination in ascending candidate
// order.
//
// With "timing": "adversarial" the search also tries every timing rule of
// adversaries/timing.h for each combination (the rule applied again at
// every step of the look-ahead) and the run takes the best pair: the
// update times and delays become the adversary's, within tau. The
// candidates stay those of the scenario's timing (fresh samples at every
// step).
//
// Needs to know: everything (it simulates the normal agents exactly).
#ifndef DPMSR_ADVERSARIES_WORST_CASE_H_
#define DPMSR_ADVERSARIES_WORST_CASE_H_

#include <optional>
#include <utility>
#include <vector>

#include "adversaries/adversary.h"
#include "adversaries/timing.h"
#include "model/scenario.h"

namespace dpmsr {

// At most this many combinations are tried per step (candidates^agents);
// beyond it the constructor throws InputError("malicious"): with more
// colluding agents, give some another strategy.
inline constexpr long kMaxWorstCaseCombinations = 1'000'000;

class WorstCaseAdversary : public Adversary {
 public:
  // Moves the malicious indices `indices` of `scenario` together (every one
  // of strategy kWorstCase with the same objective, horizon and timing, else
  // InputError naming the agent). Adversarial timing needs tau >= 1 and a
  // scenario without update schedules or delays (InputError otherwise).
  WorstCaseAdversary(const Scenario& scenario, std::vector<int> indices);
  void Choose(const ExactEngine& engine, std::vector<Rational>& next) override;
  // The same search in doubles: candidates and look-ahead on copies of the
  // double engine, each operation rounded. Requires the scenario's timing
  // (std::invalid_argument for "timing": "adversarial", which chooses on
  // the exact engine alone).
  bool ChooseInDoubles(const NaiveEngine& engine, std::vector<double>& next) override;
  const StepTiming* timing() const override { return timing_ ? &*timing_ : nullptr; }

 private:
  template <typename Engine>
  std::vector<std::vector<EngineNumber<Engine>>> Candidates(const Engine& engine) const;
  // The objective after the look-ahead, under `rule` (nullopt: the
  // scenario's timing; a rule only on the exact engine), and the spread of
  // x-hat^N at its end, which breaks ties of the objective.
  template <typename Engine>
  std::pair<EngineNumber<Engine>, EngineNumber<Engine>> Score(
      const Engine& engine, const std::vector<EngineNumber<Engine>>& next,
      std::optional<TimingRule> rule) const;
  // The combination search of Choose on either engine; the best timing
  // rule, nullopt for the scenario's.
  template <typename Engine>
  std::optional<TimingRule> Search(const Engine& engine,
                                   std::vector<EngineNumber<Engine>>& next) const;

  std::vector<int> indices_;
  AttackObjective objective_;
  int horizon_;
  Rational safe_lo_, safe_hi_;
  Rational initial_mean_;
  int window_;
  bool adversarial_timing_;
  std::optional<StepTiming> timing_;  // chosen by the last Choose
};

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_WORST_CASE_H_
