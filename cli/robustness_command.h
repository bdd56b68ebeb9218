// `dpmsr robustness FILE|- [--r R [--s S] | --profile] [--format F] [--undirected]
//  [--certificate] [--algorithm portfolio|bnb|sat|exhaustive]
//  [--time-limit SEC] [--json] [--export-lp PATH | --export-opb PATH]`:
// exact (r,s)-robustness of one or many graphs, or the export of one graph's
// MILP (robustness/milp.h) or closed-pair formula (robustness/opb.h).
//
// Without --r it prints the profile (largest s for each r = 1..ceil(n/2),
// and the largest r). With --json each graph gives one JSON line
// {"agents", "edges", "max_r", "profile": {"1": s_1, ...}, "seconds"} (plus
// "certificates" with --certificate); a graph not finished within the time
// limit gives "status": "undecided within N s" with the proven bounds
// "max_r_bounds" and "profile_bounds" instead of "max_r" and "profile".
// Bad input throws InputError naming the option or the format and line.
#ifndef DPMSR_CLI_ROBUSTNESS_COMMAND_H_
#define DPMSR_CLI_ROBUSTNESS_COMMAND_H_

#include <CLI/CLI.hpp>

#include "cli/command_mode.h"

namespace dpmsr {

// Adds the command to `app`; `mode` says whether it works or only checks its
// input (cli/command_mode.h).
void AddRobustnessCommand(CLI::App& app, CommandMode mode = CommandMode::kRun);

}  // namespace dpmsr

#endif  // DPMSR_CLI_ROBUSTNESS_COMMAND_H_
