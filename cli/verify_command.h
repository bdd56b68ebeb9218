// `dpmsr verify GRAPHS --theorem sync --f F [--format graph6|digraph6|edgelist] [--undirected]
//  [--steps K] [--shard I/N] [--counterexamples DIR] [--json]` and
// `dpmsr verify --summarize FILE...`: Theorem `NecSufSynch` checked on every
// graph of a file or of standard input ("-"; graph6 / digraph6: one graph
// per line, as nauty writes them), each graph's class decided exactly and
// the checks its class implies run against the adversary library
// (verification/verify.h, docs/verification.md).
//
// With --json one line per graph, {"graph", "line", "agents", "class",
// "checked", "runs", "holds", "violation", "counterexample", "seconds"},
// then one summary line {"summary": {"graphs", "classes", "runs",
// "violations", "seconds"}}; without, a line per violation and the summary
// as text. A violation's frozen attack is written to
// DIR/verify-LINE.json (default DIR: the current directory). --shard I/N
// takes the graphs with index = I mod N (0-based, in input order), so that
// a family splits over processes; --summarize reads the per-graph lines of
// any number of shard outputs and prints the summary of one run over them.
// A progress line on a terminal. Bad input (a malformed graph line, named
// by its number; --shard outside 0 <= I < N <= 2^31 - 1; f too large for a
// graph; an option outside its bounds, docs/scenario-format.md; an unknown
// theorem) throws InputError: exit 2.
#ifndef DPMSR_CLI_VERIFY_COMMAND_H_
#define DPMSR_CLI_VERIFY_COMMAND_H_

#include <CLI/CLI.hpp>

#include "cli/command_mode.h"

namespace dpmsr {

// Adds the command to `app`; `mode` says whether it works or only checks its
// input (cli/command_mode.h).
void AddVerifyCommand(CLI::App& app, CommandMode mode = CommandMode::kRun);

}  // namespace dpmsr

#endif  // DPMSR_CLI_VERIFY_COMMAND_H_
