// Child processes for tests and benchmarks: runs a program or a shell
// command line, feeds it standard input, and returns its exit status with
// everything it wrote to standard output and standard error.
#ifndef DPMSR_TEST_SUPPORT_CHILD_PROCESS_H_
#define DPMSR_TEST_SUPPORT_CHILD_PROCESS_H_

#include <string>
#include <string_view>
#include <vector>

namespace dpmsr::test {

struct ProcessResult {
  // The exit status; 128 + the signal number when a signal ended the child,
  // 127 when the program could not be started (as a shell reports both).
  int exit_code = -1;
  std::string out;  // standard output
  std::string err;  // standard error

  // The first line of `err` that starts with "error: " (how the CLI reports
  // bad input, after any note or warning lines), without its newline; empty
  // when there is none.
  std::string ErrorLine() const;
};

// Runs argv[0] (looked up on PATH) with the arguments argv[1..], writing
// `input` to its standard input and then closing it. Throws
// std::runtime_error when no process can be created (not when the program
// is missing: that is exit code 127).
ProcessResult RunProgram(const std::vector<std::string>& argv, std::string_view input = {});

// Runs `command` with /bin/sh -c, as RunProgram does.
ProcessResult RunShell(const std::string& command, std::string_view input = {});

// Whether an executable file named `program` is in a folder of PATH.
bool OnPath(const std::string& program);

// Whether the tests run in CI: the environment variable CI is set and
// neither empty nor "false" (CI runs .ci/run with CI=true).
bool InContinuousIntegration();

}  // namespace dpmsr::test

#endif  // DPMSR_TEST_SUPPORT_CHILD_PROCESS_H_
