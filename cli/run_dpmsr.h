// The dpmsr command line, callable in-process: main() and the argument
// fuzz target share it.
#ifndef DPMSR_CLI_RUN_DPMSR_H_
#define DPMSR_CLI_RUN_DPMSR_H_

#include "cli/command_mode.h"

namespace dpmsr {

// Runs `dpmsr argv[1..argc)` and returns its exit status: 0 done (or, in
// kCheckOnly mode, the input checked), 2 bad input (an InputError or an
// option CLI11 refuses; "error: FIELD: what is wrong" on stderr), 1 any
// other failure ("error: ..." on stderr), among them a failed write of a
// file or of standard output ("error: PATH: REASON", "error: standard
// output: REASON"; standard output is flushed and checked before 0 is
// returned). Help and --version print and return 0.
int RunDpmsr(int argc, char** argv, CommandMode mode = CommandMode::kRun);

}  // namespace dpmsr

#endif  // DPMSR_CLI_RUN_DPMSR_H_
