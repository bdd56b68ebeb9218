#include "cli/simulate_command.h"

#include <unistd.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "claims/embedded_data.h"
#include "cli/options.h"
#include "model/input_error.h"
#include "model/out_of_memory.h"
#include "model/resource_limits.h"
#include "model/scenario_json.h"
#include "model/text_file.h"
#include "model/validation.h"
#include "simulation/simulation.h"
#include "trajectory/csv_writer.h"
#include "trajectory/hdf5_writer.h"
#include "trajectory/selection.h"

namespace dpmsr {
namespace {

struct SimulateCommandOptions {
  std::string scenario_path;
  std::string example;
  std::string engine = "exact";
  std::optional<int64_t> steps;
  std::string csv;
  std::string hdf5;
  std::optional<int64_t> every;
  std::optional<std::string> agents;
  std::optional<int> decimal;
  bool allow_alpha_t_violation = false;
  bool verify_matrices = false;
  bool timing = false;
  CommandMode mode = CommandMode::kRun;
};

ScenarioSource ReadScenarioSource(const SimulateCommandOptions& o) {
  if (!o.example.empty()) {
    for (const EmbeddedExample& e : EmbeddedExamples()) {
      if (e.name == o.example) return {std::string(e.json), std::string(e.name)};
    }
    std::string names;
    for (const EmbeddedExample& e : EmbeddedExamples()) names += " " + std::string(e.name);
    throw InputError("--example",
                     fmt::format("unknown example \"{}\" (known:{})", o.example, names));
  }
  const Activity activity("reading the scenario");
  return {ReadTextFile(o.scenario_path), o.scenario_path};
}

void RunSimulateCommand(const SimulateCommandOptions& o) {
  const EngineKind engine = ParseChoice("--engine", o.engine, kEngineNames);
  if (o.csv.empty() && o.hdf5.empty()) {
    if (o.every) throw InputError("--every", "needs --csv or --hdf5");
    if (o.agents) throw InputError("--agents", "needs --csv or --hdf5");
  }
  // An output onto the input, or both outputs onto one file, would
  // destroy what the run reads or writes.
  if (SameFile(o.hdf5, o.csv)) {
    throw InputError("--hdf5", fmt::format("\"{}\" is also the --csv file \"{}\"", o.hdf5, o.csv));
  }
  for (const auto& [option, path] : {std::pair("--csv", &o.csv), std::pair("--hdf5", &o.hdf5)}) {
    if (o.example.empty() && SameFile(*path, o.scenario_path)) {
      throw InputError(
          option, fmt::format("\"{}\" is also the scenario file \"{}\"", *path, o.scenario_path));
    }
  }
  const ScenarioSource source = ReadScenarioSource(o);
  Scenario scenario = ParseScenario(source.text, source.name);
  if (o.steps) scenario.steps = *o.steps;
  if (o.allow_alpha_t_violation) scenario.allow_alpha_T_violation = true;
  Validate(scenario);
  RequireSimulationMemory(scenario, engine);
  for (const std::string& w : ModelWarnings(scenario)) fmt::print(std::cerr, "warning: {}\n", w);
  for (const std::string& w : UselessValueWarnings(scenario)) {
    fmt::print(std::cerr, "warning: {}\n", w);
  }
  if (o.verify_matrices && engine != EngineKind::kExact) {
    throw InputError("--verify-matrices", "needs --engine exact");
  }
  SimulationOutputs out;
  out.selection.steps = scenario.steps;
  out.selection.every = o.every.value_or(1);
  // Without an output there is nothing to select (and a list of every
  // agent would cost 4 bytes per agent).
  if (!o.csv.empty() || !o.hdf5.empty()) {
    out.selection.agents = o.agents ? ParseAgentList(*o.agents, scenario.num_agents(), "--agents")
                                    : AllAgents(scenario.num_agents());
  }
  // The outputs are opened before any work, so that an unwritable path is
  // refused before a long run rather than after it.
  if (!o.csv.empty()) out.csv = std::make_unique<CsvWriter>(o.csv, "--csv");
  if (!o.hdf5.empty()) out.hdf5 = OpenHdf5Trajectory(o.hdf5, "--hdf5", out.selection);
  BeginWork(o.mode);
  SimulationOptions run;
  run.engine = engine;
  run.decimal = o.decimal;
  run.verify_matrices = o.verify_matrices;
  run.timing = o.timing;
  run.progress = isatty(STDERR_FILENO) == 1;
  Simulate(std::move(scenario), source, run, out);
}

}  // namespace

void AddSimulateCommand(CLI::App& app, CommandMode mode) {
  auto o = std::make_shared<SimulateCommandOptions>();
  o->mode = mode;
  CLI::App* cmd =
      app.add_subcommand("simulate", "Run a scenario with the exact or the fast engine");
  auto* path = cmd->add_option("scenario", o->scenario_path, "Scenario JSON file, or - for stdin");
  auto* example = cmd->add_option("--example", o->example,
                                  "Run an embedded example (examples/NAME.json) instead of a file");
  path->excludes(example);
  cmd->add_option("--engine", o->engine, "Engine: exact (rationals) or fast (double)");
  cmd->add_option("--steps", o->steps,
                  "Number of steps K (overrides the scenario's; K * agents at most 2^62)");
  cmd->add_option("--csv", o->csv, "Write k,agent,x,v rows to FILE, or - for stdout");
  cmd->add_option("--hdf5", o->hdf5,
                  "Write the trajectory to FILE as HDF5 (datasets x, v, k, agent)");
  AddBoundedOption(cmd, "--every", &o->every, 1, kMaxAgentSteps,
                   "Write every Nth step (k = 0, N, 2N, ...) and the last one, N in {range} "
                   "(2^62, the most steps of a run)",
                   "the most steps of a run");
  cmd->add_option("--agents", o->agents,
                  "Write only these agents: 1-based numbers and ranges, e.g. 1,5-9");
  AddBoundedOption(cmd, "--decimal", &o->decimal, 1, kMaxDecimalDigits,
                   "Print N significant digits ({range}) instead of exact fractions",
                   "digits per value; exact fractions are the default");
  cmd->add_flag("--allow-alpha-T-violation", o->allow_alpha_t_violation,
                "Run even though condition eqn:alpha_T fails");
  cmd->add_flag("--verify-matrices", o->verify_matrices,
                "Check the matrix forms of the lemmas at every step (exact)");
  cmd->add_flag("--timing", o->timing,
                "Print the run loop's wall time and rates (agent-steps/s, rows/s)");
  cmd->callback([o, path, example] {
    if (path->count() == 0 && example->count() == 0) {
      throw InputError("scenario", "give a scenario file (or - for stdin) or --example NAME");
    }
    RunSimulateCommand(*o);
  });
}

}  // namespace dpmsr
