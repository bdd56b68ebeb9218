// The attack of `dpmsr attack` (and the Python module's attack()): an
// omniscient adversary set up on a graph or scenario, run on the exact
// engine under watch, and frozen into an ordinary scenario that `dpmsr
// simulate` reruns (docs/adversaries.md).
//
// The options carry the CLI's names, and every error names the option at
// fault as the CLI spells it ("--f: must be in [0, 4], got 7"), whoever
// calls.
#ifndef DPMSR_ADVERSARIES_ATTACK_H_
#define DPMSR_ADVERSARIES_ATTACK_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "adversaries/necessity.h"
#include "model/digraph.h"
#include "model/names.h"
#include "model/rational.h"
#include "model/scenario.h"

namespace dpmsr {

// The strategies of --strategy: the scenario format's, but the scripted
// "positions".
constexpr NameTable<MaliciousAgent::Strategy, kStrategyNames.size() - 1> AttackStrategyNames() {
  NameTable<MaliciousAgent::Strategy, kStrategyNames.size() - 1> out{};
  size_t at = 0;
  for (const NamedValue<MaliciousAgent::Strategy>& entry : kStrategyNames) {
    if (entry.value != MaliciousAgent::Strategy::kPositions) out[at++] = entry;
  }
  return out;
}
inline constexpr auto kAttackStrategyNames = AttackStrategyNames();

// Steps of an attack on a bare graph without --steps.
inline constexpr int64_t kDefaultAttackSteps = 100;

struct AttackOptions {
  std::optional<int> f;  // --f (required)
  // --model: f-total or f-local.
  std::string model{NameOf(kMaliciousModelNames, MaliciousModel::kFTotal)};
  std::string strategy;  // --strategy (required): a strategy name but "positions"
  // --objective (worst-case).
  std::string objective{NameOf(kObjectiveNames, AttackObjective::kSpread)};
  int horizon = 1;  // --horizon (worst-case)
  // --timing (worst-case): scenario or adversarial.
  std::string timing{NameOf(kTimingNames, false)};
  std::string side{NameOf(kSideNames, 1)};  // --side (inside-trim): up or down
  std::string malicious;                    // --malicious: 1-based agents and ranges; empty: chosen
  bool async = false;                       // --async
  std::optional<int64_t> tau;               // --tau, with --async
  std::optional<int64_t> steps;             // --steps; else the scenario's, else 100
  uint64_t seed = 1;                        // --seed
  // The --out file, named only by the message of an interrupted run.
  std::string out;
  // Freeze the attack into AttackOutcome::frozen after the run.
  bool freeze = true;
};

// The malicious template the options give (every malicious agent of the
// attack is a copy, its agent set later), with the options' checks that
// need no input. Throws InputError naming the option.
MaliciousAgent AttackStrategy(const AttackOptions& options);

// The input of an attack: a graph, and the whole scenario when the input
// is one.
struct AttackInput {
  Digraph graph;
  std::optional<Scenario> scenario;
};

// An attack checked against its input, ready to run.
struct AttackPlan {
  AttackOptions options;
  MaliciousAgent strategy;
  AttackInput input;
  int64_t steps = 0;
  std::vector<int> given;  // 0-based, from --malicious
};

// Checks the options against the input (f below the agents, the malicious
// list, the steps, the memory of the exact run and of the frozen positions)
// and returns the plan. Throws InputError naming the option.
AttackPlan PlanAttack(const AttackOptions& options, AttackInput input);

// What an attack showed.
struct AttackOutcome {
  Scenario scenario;           // as run (malicious agents adaptive)
  Scenario frozen;             // the run frozen into positions (when options.freeze)
  std::vector<int> malicious;  // 0-based, ascending
  std::string chosen_by;       // how the malicious set was chosen
  std::optional<NecessityAttack> necessity;
  Rational initial_spread, final_spread, max_speed;  // of the normal positions
  bool inside = true;  // every normal agent inside the safety interval at every step
  // The necessity attack: the normal agents of S1 and S2 stayed exactly at
  // a and b.
  bool groups_frozen = true;
  // As `dpmsr simulate` judges it: the final spread at most 1/1000 of the
  // initial one.
  bool agreed() const;
};

// Builds the attack (the necessity construction from a certificate, or the
// malicious set given or rated worst), runs it to the end watching the
// safety interval (and S1, S2 of the necessity attack) and freezes it. On
// SIGINT or SIGTERM it stops at the next step boundary (or between rated
// sets) and throws Interrupted saying where; nothing is written.
AttackOutcome RunAttack(const AttackPlan& plan);

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_ATTACK_H_
