#include "cli/run_dpmsr.h"

#include <iostream>
#include <sstream>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <CLI/CLI.hpp>

#include "cli/attack_command.h"
#include "cli/graph_command.h"
#include "cli/reproduce_command.h"
#include "cli/robustness_command.h"
#include "cli/simulate_command.h"
#include "cli/verify_command.h"
#include "cli/version.h"
#include "distributed/distribution.h"
#include "model/input_error.h"
#include "model/interrupt.h"
#include "model/out_of_memory.h"
#include "model/text_file.h"

namespace dpmsr {

namespace {

// The status of help or --version, whose text is printed to standard
// output unflushed (CLI11 ends it with std::endl, whose failed flush would
// drop the reason FlushStandardOutput reports).
int PrintHelp(CLI::App& app, const CLI::Error& e) {
  std::ostringstream out;
  const int status = app.exit(e, out);
  fmt::print("{}", out.str());
  return status;
}

// Parses the command line and runs the command; help and --version print
// and give their status (0).
int Parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return PrintHelp(app, e);
  } catch (const CLI::CallForAllHelp& e) {
    return PrintHelp(app, e);
  } catch (const CLI::CallForVersion& e) {
    return PrintHelp(app, e);
  }
  return 0;
}

// Under MPI ranks, only the commands that distribute their work run:
// any other would run once on every rank. Throws InputError("mpirun")
// for the others.
void RequireDistributable(int argc, char** argv) {
  if (CurrentDistribution().size() == 1) return;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.empty() || arg[0] == '-') continue;
    if (arg == "verify" || arg == "robustness") return;
    throw InputError("mpirun", fmt::format("{} runs in one process: only verify and robustness "
                                           "run on MPI ranks",
                                           Excerpt(arg)));
  }
}

}  // namespace

int RunDpmsr(int argc, char** argv, CommandMode mode) {
  CLI::App app{"dpmsr: exact reference and property checks for resilient consensus (DP-MSR)"};
  app.set_version_flag("--version", fmt::format("dpmsr {} (git {})", kVersion, kRevision),
                       "Print the version and the git revision it was built from");
  app.require_subcommand(1);
  AddSimulateCommand(app, mode);
  AddRobustnessCommand(app, mode);
  AddGraphCommand(app, mode);
  AddAttackCommand(app, mode);
  AddVerifyCommand(app, mode);
  AddReproduceCommand(app, mode);
  try {
    RequireDistributable(argc, argv);
    const int status = Parse(app, argc, argv);
    // What the command printed must all reach standard output: a failed
    // write (a full disk, /dev/full) is an error, never a silent loss.
    FlushStandardOutput();
    return status;
  } catch (const CLI::ParseError& e) {
    // Options CLI11 itself refuses (not a number, not a choice, unknown,
    // missing): bad input like any other, exit 2. Its message names the
    // option ("Could not convert: --steps = abc").
    fmt::print(std::cerr, "error: {}\n", e.what());
    return 2;
  } catch (const InputError& e) {
    fmt::print(std::cerr, "error: {}\n", e.what());
    return 2;
  } catch (const InputChecked&) {
    return 0;
  } catch (const QuietExit& e) {
    // A rank other than 0, ended by rank 0, which printed the error.
    return e.status();
  } catch (const RankFailed& e) {
    fmt::print(std::cerr, "error: {}\n", e.what());
    return e.status();
  } catch (const Interrupted& e) {
    fmt::print(std::cerr, "error: {}\n", e.what());
    return 128 + e.signal();
  } catch (const std::bad_alloc&) {
    // The sizes that exhaust memory come from the input: exit 2, as for
    // other bad input.
    fmt::print(std::cerr, "{}\n", OutOfMemoryMessage(ActivityAtFailure()));
    return 2;
  } catch (const std::exception& e) {
    fmt::print(std::cerr, "error: {}\n", e.what());
    return 1;
  }
}

}  // namespace dpmsr
