// `dpmsr attack GRAPH|SCENARIO [--format scenario|edgelist|graph6|digraph6] [--undirected]
//  --f F [--model f-total|f-local] --strategy NAME [--malicious LIST]
//  [--async --tau TAU] [--objective spread|bias|rate] [--horizon L]
//  [--timing scenario|adversarial] [--side up|down] [--steps K] [--seed S]
//  [--out FILE] [--json]`:
// builds an attack (docs/adversaries.md), runs it on the exact engine,
// writes the frozen scenario (explicit positions, rerunnable with
// `dpmsr simulate` on both engines) to FILE, and prints what happened; with
// --json one line {"strategy", "agents", "f", "model", "malicious",
// "chosen_by", "steps", "initial_spread", "final_spread", "final_max_speed",
// "agreed", "timing", "inside_safety_interval", "out"} plus, for the necessity attack,
// "certificate" and "groups_frozen_exactly".
//
// A scenario input keeps its gains, states, schedules and delays; a graph
// input gets the scenario of AttackScenario (adversaries/attack_setup.h).
// Without --malicious the necessity attack takes X_S1 and X_S2 of the
// certificate, the others the set of f agents their attack rates worst.
// Bad input (unknown strategy or objective, an agent not in the graph, more
// malicious agents than the model allows, a horizon beyond its limit, a
// necessity attack on a robust graph) throws InputError: exit 2.
#ifndef DPMSR_CLI_ATTACK_COMMAND_H_
#define DPMSR_CLI_ATTACK_COMMAND_H_

#include <CLI/CLI.hpp>

#include "cli/command_mode.h"

namespace dpmsr {

// Adds the command to `app`; `mode` says whether it works or only checks its
// input (cli/command_mode.h).
void AddAttackCommand(CLI::App& app, CommandMode mode = CommandMode::kRun);

}  // namespace dpmsr

#endif  // DPMSR_CLI_ATTACK_COMMAND_H_
