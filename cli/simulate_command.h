// `dpmsr simulate`: runs a scenario, writes the trajectory as CSV and a
// summary (safety interval, whether the normal agents stayed inside it,
// final spread, max |v|) on stderr.
#ifndef DPMSR_CLI_SIMULATE_COMMAND_H_
#define DPMSR_CLI_SIMULATE_COMMAND_H_

#include <CLI/CLI.hpp>

#include "cli/command_mode.h"

namespace dpmsr {

// Adds the command to `app`; `mode` says whether it works or only checks its
// input (cli/command_mode.h).
void AddSimulateCommand(CLI::App& app, CommandMode mode = CommandMode::kRun);

}  // namespace dpmsr

#endif  // DPMSR_CLI_SIMULATE_COMMAND_H_
