// Runs a scenario whose malicious agents follow any strategy, on the exact
// engine, and freezes the run into an ordinary scripted scenario: the
// frozen file reruns with `dpmsr simulate` on both engines, and the
// differential checks apply to it unchanged.
//
// Set-up cost is one engine and one adversary object per strategy (nothing
// per graph beyond the scenario itself), so a caller can run attacks on
// thousands of graphs in a loop.
#ifndef DPMSR_ADVERSARIES_ATTACK_RUN_H_
#define DPMSR_ADVERSARIES_ATTACK_RUN_H_

#include <memory>
#include <string>
#include <vector>

#include "adversaries/adversary.h"
#include "model/scenario.h"
#include "reference/exact_engine.h"

namespace dpmsr {

// "positions", "constant", ..., the names of the scenario format.
std::string StrategyName(MaliciousAgent::Strategy strategy);

// The scenario an engine of an attack runs: every malicious agent scripted
// at its x0 (never used: the adversaries give every position), with its
// omissions.
Scenario Scripted(Scenario scenario);

// The adversaries of `scenario`, in the order AttackRun calls them: one per
// malicious agent, except that every "worst-case" agent is moved by one
// colluding search (adversaries/worst_case.h), which comes last so that it
// sees the others' choices.
std::vector<std::unique_ptr<Adversary>> MakeAdversaries(const Scenario& scenario);

class AttackRun {
 public:
  // Validates the scenario (InputError naming the field) and builds its
  // adversaries: one per malicious agent, except that every "worst-case"
  // agent is moved by one colluding search (adversaries/worst_case.h).
  explicit AttackRun(Scenario scenario);

  // Advances the engine from k to k + 1, the adversaries choosing x_m[k+1].
  void Step();
  // Steps until k = scenario().steps. Between two steps, once SIGINT or
  // SIGTERM has been received, it throws Interrupted (model/interrupt.h):
  // "stopped at k = K of N of the malicious strategies' run on the exact
  // engine, before any trajectory was written". Each step is the current
  // Activity (model/out_of_memory.h) "running the malicious strategies on
  // the exact engine at k = K".
  void Run();

  // The scenario as given (with its strategies).
  const Scenario& scenario() const { return scenario_; }
  // The exact engine; its scenario has every malicious agent scripted.
  const ExactEngine& engine() const { return engine_; }
  // x_m[1..k] of malicious index m, as chosen so far.
  const std::vector<Rational>& trajectory(int m) const { return trajectory_[m]; }

  // The run so far as a scripted scenario: each malicious agent's positions
  // are x_m[1..k] (x_m[0] when k = 0), steps = k, and when the adversary
  // chose the timing, each normal agent's update times (a list) and each
  // edge's delays (one per step, 0 where its receiver held); everything
  // else as given. Rerunning it reproduces the run exactly for k steps.
  Scenario Frozen() const;

 private:
  Scenario scenario_;
  ExactEngine engine_;
  std::vector<std::unique_ptr<Adversary>> adversaries_;
  std::vector<std::vector<Rational>> trajectory_;
  std::vector<StepTiming> timings_;  // per step, when an adversary chose them
};

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_ATTACK_RUN_H_
