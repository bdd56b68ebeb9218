#include "cli/run_dpmsr.h"

#include <iostream>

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
#include "model/input_error.h"

namespace dpmsr {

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
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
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
  } catch (const std::exception& e) {
    fmt::print(std::cerr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace dpmsr
