// `dpmsr reproduce [--out DIR] [--budget quick|full] [--claim LABEL]`: runs
// every claim of the registry (claims/registry.json), or the one labelled,
// and writes DIR/report.md, DIR/report.json, the figures (DIR/figures/) and
// the counterexamples and scenarios (DIR/evidence/), each a file that
// reruns (docs/reproduction.md). A progress line per claim goes to stderr.
// The exit status says whether the run completed (0), not whether the
// paper is right: 1 when a check could not complete (for example gnuplot
// missing), 2 for bad input (an unknown --claim label, an unwritable
// --out, an unknown budget), which names the option.
#ifndef DPMSR_CLI_REPRODUCE_COMMAND_H_
#define DPMSR_CLI_REPRODUCE_COMMAND_H_

#include <CLI/CLI.hpp>

#include "cli/command_mode.h"

namespace dpmsr {

// Adds the command to `app`; `mode` says whether it works or only checks its
// input (cli/command_mode.h).
void AddReproduceCommand(CLI::App& app, CommandMode mode = CommandMode::kRun);

}  // namespace dpmsr

#endif  // DPMSR_CLI_REPRODUCE_COMMAND_H_
