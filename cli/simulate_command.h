// `dpmsr simulate`: runs a scenario, writes the trajectory as CSV and a
// summary (safety interval, whether the normal agents stayed inside it,
// final spread, max |v|) on stderr.
#ifndef DPMSR_CLI_SIMULATE_COMMAND_H_
#define DPMSR_CLI_SIMULATE_COMMAND_H_

#include <CLI/CLI.hpp>

namespace dpmsr {

void AddSimulateCommand(CLI::App& app);

}  // namespace dpmsr

#endif  // DPMSR_CLI_SIMULATE_COMMAND_H_
