#include "cli/attack_command.h"

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "adversaries/attack.h"
#include "adversaries/necessity.h"
#include "cli/graph_input.h"
#include "cli/options.h"
#include "model/input_error.h"
#include "model/names.h"
#include "model/out_of_memory.h"
#include "model/scenario_json.h"
#include "model/text_file.h"
#include "robustness/graph_io.h"

namespace dpmsr {
namespace {

struct AttackCommandOptions {
  std::string path;
  GraphInputOptions input;
  AttackOptions attack;
  bool json = false;
  CommandMode mode = CommandMode::kRun;
};

AttackInput ReadInput(const AttackCommandOptions& o) {
  if (o.path.empty()) throw InputError("GRAPH", "give a graph or scenario file, or - for stdin");
  const std::string text = ReadTextFile(o.path);
  const GraphFormat format = ResolveGraphFormat(o.input, text, o.path);
  if (format == GraphFormat::kScenario) {
    Scenario s = ParseScenario(text, o.path);
    Digraph g = s.graph;
    return {std::move(g), std::move(s)};
  }
  std::vector<Digraph> graphs = ReadGraphText(o.input, text, format, o.path);
  if (graphs.size() != 1) {
    throw InputError(o.path, fmt::format("holds {} graphs; attack takes one", graphs.size()));
  }
  return {std::move(graphs[0]), std::nullopt};
}

std::string AgentsText(const std::vector<int>& agents) {
  std::string out;
  for (int a : agents) out += fmt::format("{}{}", out.empty() ? "" : ", ", a + 1);
  return "{" + out + "}";
}

nlohmann::json AgentsJson(const std::vector<int>& agents) {
  nlohmann::json out = nlohmann::json::array();
  for (int a : agents) out.push_back(a + 1);
  return out;
}

void Report(const AttackCommandOptions& o, const AttackOutcome& r) {
  const Scenario& s = r.scenario;
  const std::vector<int>& malicious = r.malicious;
  const std::string& chosen_by = r.chosen_by;
  const std::optional<NecessityAttack>& necessity = r.necessity;
  const AttackOptions& a = o.attack;
  const bool agreed = r.agreed();
  const std::string model(NameOf(kMaliciousModelNames, s.model));
  if (o.json) {
    nlohmann::ordered_json j;
    j["strategy"] = a.strategy;
    j["agents"] = s.num_agents();
    j["f"] = s.f;
    j["model"] = model;
    j["malicious"] = AgentsJson(malicious);
    j["chosen_by"] = chosen_by;
    j["steps"] = s.steps;
    j["initial_spread"] = ToDouble(r.initial_spread);
    j["final_spread"] = ToDouble(r.final_spread);
    j["final_max_speed"] = ToDouble(r.max_speed);
    j["agreed"] = agreed;
    j["timing"] = a.timing;
    j["inside_safety_interval"] = r.inside;
    if (necessity) {
      const RobustnessPair& c = necessity->certificate;
      j["certificate"] = {{"r", c.r},
                          {"s1", AgentsJson(c.s1)},
                          {"s2", AgentsJson(c.s2)},
                          {"x1", AgentsJson(c.x1)},
                          {"x2", AgentsJson(c.x2)}};
      j["groups_frozen_exactly"] = r.groups_frozen;
    }
    j["out"] = a.out.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(a.out);
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("attack: {} on {} agents, f = {} ({}), malicious {} ({})\n", a.strategy,
             s.num_agents(), s.f, model, AgentsText(malicious), chosen_by);
  if (necessity) {
    const RobustnessPair& c = necessity->certificate;
    fmt::print(
        "certificate: not ({0},{0})-robust: S1 = {1}, S2 = {2}, X_S1 = {3}, X_S2 = {4}; "
        "S1 starts at {5}, S2 at {6}\n",
        c.r, AgentsText(c.s1), AgentsText(c.s2), AgentsText(c.x1), AgentsText(c.x2),
        FormatExact(necessity->a), FormatExact(necessity->b));
    fmt::print("normal agents of S1 and S2 stayed exactly at {} and {} for k = 0..{}: {}\n",
               FormatExact(necessity->a), FormatExact(necessity->b), s.steps,
               r.groups_frozen ? "yes" : "NO");
  }
  fmt::print("normal agents inside the safety interval at every step: {}\n",
             r.inside ? "yes" : "NO");
  fmt::print("after {} steps: spread {} (initial {}), max |v| {}\n", s.steps,
             FormatSignificant(r.final_spread, 10), FormatSignificant(r.initial_spread, 10),
             FormatSignificant(r.max_speed, 10));
  fmt::print("outcome: normal agents {}\n",
             agreed ? "agree to 1/1000 of their initial spread" : "do not agree");
  if (!a.out.empty()) fmt::print("frozen scenario written to {}\n", a.out);
}

void RunAttackCommand(const AttackCommandOptions& o) {
  AttackOptions a = o.attack;
  a.freeze = !a.out.empty();
  if (SameFile(a.out, o.path)) {
    throw InputError("--out", fmt::format("\"{}\" is also the input file \"{}\"", a.out, o.path));
  }
  AttackStrategy(a);
  const AttackPlan plan = PlanAttack(a, ReadInput(o));
  BeginWork(o.mode);
  const AttackOutcome outcome = RunAttack(plan);
  if (!a.out.empty()) {
    const Activity activity(fmt::format("freezing the attack into \"{}\"", a.out));
    WriteTextFile(a.out, ToJson(outcome.frozen) + "\n", "--out");
  }
  Report(o, outcome);
}

}  // namespace

void AddAttackCommand(CLI::App& app, CommandMode mode) {
  auto o = std::make_shared<AttackCommandOptions>();
  o->mode = mode;
  CLI::App* cmd = app.add_subcommand(
      "attack", "Run an omniscient adversary on a graph or scenario and freeze the attack");
  cmd->add_option("GRAPH", o->path, "graph or scenario file, or - for standard input");
  AddGraphInputOptions(cmd, &o->input, "scenario, edgelist, graph6 or digraph6");
  cmd->add_option("--f", o->attack.f,
                  "trimming parameter f (0..n - 1, n the graph's agents; required)");
  cmd->add_option("--model", o->attack.model,
                  fmt::format("{} (default {})", NamesList(kMaliciousModelNames, " or "),
                              kMaliciousModelNames[0].name));
  cmd->add_option("--strategy", o->attack.strategy,
                  fmt::format("{} (required)", NamesList(kAttackStrategyNames, ", ")));
  cmd->add_option("--malicious", o->attack.malicious,
                  "malicious agents: 1-based numbers and ranges, e.g. 1,4-5 (default: the "
                  "necessity certificate's X sets, or the f agents the attack rates worst)");
  cmd->add_flag("--async", o->attack.async,
                "staggered periodic updates with period TAU + 1, samples held in between");
  AddBoundedOption(cmd, "--tau", &o->attack.tau, 1, kMaxTau,
                   "with --async: the delay bound tau ({range})",
                   "the history ring holds tau + 1 steps");
  cmd->add_option("--objective", o->attack.objective,
                  fmt::format("worst-case: {} (default {})", NamesList(kObjectiveNames, ", "),
                              kObjectiveNames[0].name));
  AddBoundedOption(cmd, "--horizon", &o->attack.horizon, 1, kMaxAttackHorizon,
                   "worst-case: look-ahead steps, {range} (default 1)");
  cmd->add_option("--timing", o->attack.timing,
                  "worst-case with --async: scenario (default: staggered updates) or adversarial "
                  "(the search also chooses update times and delays within tau)");
  cmd->add_option("--side", o->attack.side, "inside-trim: pull the targets up (default) or down");
  cmd->add_option(
      "--steps", o->attack.steps,
      fmt::format("steps K, 0..2^62 / n (default: the scenario's, else {})", kDefaultAttackSteps));
  AddSeedOption(cmd, "--seed", &o->attack.seed,
                "seed of the initial positions of a bare graph and of the random attacker, "
                "{range} (default 1)");
  cmd->add_option("--out", o->attack.out, "write the frozen scenario (explicit positions) to FILE");
  cmd->add_flag("--json", o->json, "one JSON line");
  cmd->callback([o] { RunAttackCommand(*o); });
}

}  // namespace dpmsr
