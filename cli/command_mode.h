// Whether a command does its work or only checks its input.
//
// In CommandMode::kCheckOnly every command parses its options, reads and
// checks its input files and refuses what is wrong exactly as in kRun, then
// stops where its work would begin (a simulation step, a robustness search,
// an attack, a report, a graph construction) by throwing InputChecked. The
// argument fuzz target (tests/fuzz/) runs the commands so: the whole argument
// layer, with no input able to start a long run.
#ifndef DPMSR_CLI_COMMAND_MODE_H_
#define DPMSR_CLI_COMMAND_MODE_H_

namespace dpmsr {

enum class CommandMode { kRun, kCheckOnly };

// Thrown at the start of a command's work in kCheckOnly mode; RunDpmsr
// (cli/run_dpmsr.h) turns it into exit status 0.
struct InputChecked {};

// Call where the work begins: throws InputChecked in kCheckOnly mode.
inline void BeginWork(CommandMode mode) {
  if (mode == CommandMode::kCheckOnly) throw InputChecked{};
}

}  // namespace dpmsr

#endif  // DPMSR_CLI_COMMAND_MODE_H_
