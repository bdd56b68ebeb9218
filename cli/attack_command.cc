#include "cli/attack_command.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "adversaries/attack_run.h"
#include "adversaries/attack_setup.h"
#include "adversaries/measures.h"
#include "adversaries/necessity.h"
#include "cli/graph_input.h"
#include "cli/options.h"
#include "model/input_error.h"
#include "model/interrupt.h"
#include "model/names.h"
#include "model/out_of_memory.h"
#include "model/resource_limits.h"
#include "model/scenario_json.h"
#include "model/text_file.h"
#include "model/validation.h"
#include "reference/safety_interval.h"
#include "robustness/graph_io.h"
#include "trajectory/selection.h"

namespace dpmsr {
namespace {

using S = MaliciousAgent::Strategy;

struct AttackCommandOptions {
  std::string path;
  GraphInputOptions input;
  std::optional<int> f;
  std::string model{NameOf(kMaliciousModelNames, MaliciousModel::kFTotal)};
  std::string strategy;
  std::string malicious;
  bool async = false;
  std::optional<int64_t> tau;
  std::string objective{NameOf(kObjectiveNames, AttackObjective::kSpread)};
  int horizon = 1;
  std::string timing{NameOf(kTimingNames, false)};
  std::string side{NameOf(kSideNames, 1)};
  std::optional<int64_t> steps;
  uint64_t seed = 1;
  std::string out;
  bool json = false;
  CommandMode mode = CommandMode::kRun;
};

// Steps of the runs that rate candidate malicious sets.
constexpr int64_t kRatingSteps = 20;
// Steps of an attack on a bare graph without --steps.
constexpr int64_t kDefaultSteps = 100;

// The strategies of --strategy: the scenario format's, but the scripted
// "positions".
constexpr NameTable<S, kStrategyNames.size() - 1> AttackStrategyNames() {
  NameTable<S, kStrategyNames.size() - 1> out{};
  size_t at = 0;
  for (const NamedValue<S>& entry : kStrategyNames) {
    if (entry.value != S::kPositions) out[at++] = entry;
  }
  return out;
}
constexpr auto kAttackStrategyNames = AttackStrategyNames();

// The strategy template: every malicious agent of the attack is a copy.
MaliciousAgent StrategyOf(const AttackCommandOptions& o) {
  MaliciousAgent a;
  a.strategy = ParseChoice("--strategy", o.strategy, kAttackStrategyNames);
  a.objective = ParseChoice("--objective", o.objective, kObjectiveNames);
  a.side = ParseChoice("--side", o.side, kSideNames);
  a.horizon = o.horizon;
  a.adversarial_timing = ParseChoice("--timing", o.timing, kTimingNames);
  if (a.adversarial_timing && a.strategy != S::kWorstCase) {
    throw InputError("--timing", "adversarial timing is an option of --strategy worst-case");
  }
  // The random attacker moves within the initial range of the bare-graph
  // scenario, [0, 10], seeded by --seed.
  a.lo = 0;
  a.hi = 10;
  a.seed = o.seed;
  return a;
}

// The graph, and the whole scenario when the input is one.
struct Input {
  Digraph graph;
  std::optional<Scenario> scenario;
};

Input ReadInput(const AttackCommandOptions& o) {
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

struct Outcome {
  Rational initial_spread, final_spread, max_speed;
  bool inside = true;
  bool groups_frozen = true;
};

// Runs the attack to the end, watching the safety interval and (for the
// necessity attack) whether S1 and S2 stay exactly at a and b. On SIGINT or
// SIGTERM it stops at the next step boundary and throws Interrupted saying
// where; nothing has been written then (`out`, the --out file, is written
// only after the run).
Outcome Watch(AttackRun& run, const std::optional<NecessityAttack>& necessity,
              const std::string& strategy, const std::string& out_path) {
  const Scenario& s = run.scenario();
  const bool asynchronous = s.IsAsynchronous() || s.tau > 0;
  const Interval safe = asynchronous ? DelaySafetyInterval(s) : SafetyInterval(s);
  Outcome out;
  const std::vector<Rational> x0 = NormalPositions(run.engine());
  out.initial_spread = MaxOf(x0) - MinOf(x0);
  auto observe = [&] {
    const ExactEngine& e = run.engine();
    for (int i = 0; i < s.num_agents(); ++i) {
      if (s.IsMalicious(i)) continue;
      const Rational x = e.position_hat(i, e.k());
      if (!safe.Contains(x)) out.inside = false;
      if (necessity) {
        const RobustnessPair& c = necessity->certificate;
        if (std::count(c.s1.begin(), c.s1.end(), i) && x != necessity->a) out.groups_frozen = false;
        if (std::count(c.s2.begin(), c.s2.end(), i) && x != necessity->b) out.groups_frozen = false;
      }
    }
  };
  // The activity an out-of-memory error names.
  const std::string doing = strategy == "worst-case"
                                ? std::string("running the worst-case search")
                                : fmt::format("running the {} attack", strategy);
  Activity activity(doing + " at k = 0");
  observe();
  while (run.engine().k() < s.steps) {
    StopIfInterrupted([&] {
      return fmt::format(
          "stopped at k = {} of {} of the attack; no report{}", run.engine().k(), s.steps,
          out_path.empty() ? std::string() : fmt::format(", \"{}\" not written", out_path));
    });
    activity.Update(fmt::format("{} at k = {}", doing, run.engine().k() + 1));
    run.Step();
    observe();
  }
  const std::vector<Rational> x = NormalPositions(run.engine());
  out.final_spread = MaxOf(x) - MinOf(x);
  out.max_speed = MaxNormalSpeed(run.engine());
  return out;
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

void Report(const AttackCommandOptions& o, const Scenario& s, const std::vector<int>& malicious,
            const std::string& chosen_by, const Outcome& r,
            const std::optional<NecessityAttack>& necessity) {
  // Agreement as `dpmsr simulate` judges it: the final spread at most 1/1000
  // of the initial one.
  const bool agreed =
      r.initial_spread > 0 ? r.final_spread * 1000 <= r.initial_spread : r.final_spread == 0;
  const std::string model(NameOf(kMaliciousModelNames, s.model));
  if (o.json) {
    nlohmann::ordered_json j;
    j["strategy"] = o.strategy;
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
    j["timing"] = o.timing;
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
    j["out"] = o.out.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(o.out);
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("attack: {} on {} agents, f = {} ({}), malicious {} ({})\n", o.strategy,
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
  if (!o.out.empty()) fmt::print("frozen scenario written to {}\n", o.out);
}

void RunAttackCommand(const AttackCommandOptions& o) {
  if (SameFile(o.out, o.path)) {
    throw InputError("--out", fmt::format("\"{}\" is also the input file \"{}\"", o.out, o.path));
  }
  if (!o.f) throw InputError("--f", "missing (required)");
  if (o.strategy.empty()) throw InputError("--strategy", "missing (required)");
  const MaliciousAgent strategy = StrategyOf(o);
  const MaliciousModel model = ParseChoice("--model", o.model, kMaliciousModelNames);
  if (o.tau && !o.async) throw InputError("--tau", "needs --async");
  if (o.async && !o.tau) throw InputError("--tau", "--async needs --tau TAU (>= 1)");
  if (strategy.adversarial_timing && !o.async) {
    throw InputError("--timing",
                     "adversarial timing chooses delays within tau: needs --async --tau");
  }
  // --async: the staggered schedule, or only the bound tau when the
  // adversary chooses the timing.
  auto make_asynchronous = [&](Scenario& s) {
    if (!o.async) return;
    if (strategy.adversarial_timing) {
      s.tau = *o.tau;
    } else {
      StaggerUpdates(s, *o.tau);
    }
  };
  Input input = ReadInput(o);
  const int n = input.graph.num_agents();
  CheckBounds("--f", *o.f, 0, n - 1, "below the graph's agents");
  int64_t steps = o.steps.value_or(kDefaultSteps);
  if (!o.steps && input.scenario && input.scenario->steps != kStepsNotGiven) {
    steps = input.scenario->steps;
  }

  if (strategy.strategy == S::kNecessity && !o.malicious.empty()) {
    throw InputError("--malicious", "the necessity attack takes X_S1 and X_S2 of its certificate");
  }
  const std::vector<int> given =
      o.malicious.empty() ? std::vector<int>{} : ParseAgentList(o.malicious, n, "--malicious");
  CheckBounds("--steps", steps, 0, kMaxAgentSteps / n,
              fmt::format("2^62 agent-steps over {} agents", n));
  const int64_t tau = o.tau.value_or(input.scenario ? input.scenario->tau : 0);
  RequireMemory(o.tau ? "--tau" : "GRAPH",
                fmt::format("{} agents, {} edges and tau = {} on the exact engine", n,
                            input.graph.num_edges(), tau),
                EstimatedRunBytes(n, input.graph.num_edges(), tau, EngineKind::kExact));
  // The frozen attack holds every malicious agent's position at every step
  // (a GMP rational of about 48 bytes; steps * n <= 2^62 checked above).
  constexpr int64_t kBytesPerPosition = 48;
  const int64_t agent_steps = steps * n;
  RequireMemory(
      "--steps", fmt::format("the positions of {} steps of up to {} malicious agents", steps, n),
      agent_steps > INT64_MAX / kBytesPerPosition ? INT64_MAX : agent_steps * kBytesPerPosition);
  BeginWork(o.mode);

  Scenario s;
  std::optional<NecessityAttack> necessity;
  std::vector<int> malicious;
  std::string chosen_by;
  if (strategy.strategy == S::kNecessity) {
    const Rational T = input.scenario ? input.scenario->T : Rational(3, 10);
    const Rational alpha = input.scenario ? input.scenario->alpha : Rational(367, 100);
    const Activity activity(
        fmt::format("deciding ({0},{0})-robustness for the necessity attack", *o.f + 1));
    necessity = BuildNecessityAttack(input.graph, *o.f, T, alpha, steps);
    s = necessity->scenario;
    s.model = model;
    make_asynchronous(s);
    for (const MaliciousAgent& m : s.malicious) malicious.push_back(m.agent);
    chosen_by = "X_S1 and X_S2 of the certificate";
  } else {
    if (input.scenario) {
      s = std::move(*input.scenario);
      s.f = *o.f;
      s.model = model;
      s.steps = steps;
      s.malicious.clear();
    } else {
      s = AttackScenario(input.graph, *o.f, model, steps, o.seed);
    }
    make_asynchronous(s);
    if (!given.empty()) {
      malicious = given;
      chosen_by = "given";
    } else {
      const RatedSet worst = WorstMaliciousSet(s, strategy, kRatingSteps, "--malicious");
      malicious = worst.agents;
      chosen_by = fmt::format("rated worst of {} sets ({} agents each) by V after {} steps",
                              worst.sets_rated, s.f, std::min(steps, kRatingSteps));
    }
    SetMalicious(s, malicious, strategy);
    CheckMaliciousModel(s, "--malicious");
  }
  std::optional<AttackRun> run;
  {
    const Activity activity(fmt::format("setting up the {} attack", o.strategy));
    run.emplace(s);
  }
  const Outcome outcome = Watch(*run, necessity, o.strategy, o.out);
  if (!o.out.empty()) {
    const Activity activity(fmt::format("freezing the attack into \"{}\"", o.out));
    WriteTextFile(o.out, ToJson(run->Frozen()) + "\n", "--out");
  }
  Report(o, run->scenario(), malicious, chosen_by, outcome, necessity);
}

}  // namespace

void AddAttackCommand(CLI::App& app, CommandMode mode) {
  auto o = std::make_shared<AttackCommandOptions>();
  o->mode = mode;
  CLI::App* cmd = app.add_subcommand(
      "attack", "Run an omniscient adversary on a graph or scenario and freeze the attack");
  cmd->add_option("GRAPH", o->path, "graph or scenario file, or - for standard input");
  AddGraphInputOptions(cmd, &o->input, "scenario, edgelist, graph6 or digraph6");
  cmd->add_option("--f", o->f, "trimming parameter f (0..n - 1, n the graph's agents; required)");
  cmd->add_option("--model", o->model,
                  fmt::format("{} (default {})", NamesList(kMaliciousModelNames, " or "),
                              kMaliciousModelNames[0].name));
  cmd->add_option("--strategy", o->strategy,
                  fmt::format("{} (required)", NamesList(kAttackStrategyNames, ", ")));
  cmd->add_option("--malicious", o->malicious,
                  "malicious agents: 1-based numbers and ranges, e.g. 1,4-5 (default: the "
                  "necessity certificate's X sets, or the f agents the attack rates worst)");
  cmd->add_flag("--async", o->async,
                "staggered periodic updates with period TAU + 1, samples held in between");
  AddBoundedOption(cmd, "--tau", &o->tau, 1, kMaxTau, "with --async: the delay bound tau ({range})",
                   "the history ring holds tau + 1 steps");
  cmd->add_option("--objective", o->objective,
                  fmt::format("worst-case: {} (default {})", NamesList(kObjectiveNames, ", "),
                              kObjectiveNames[0].name));
  AddBoundedOption(cmd, "--horizon", &o->horizon, 1, kMaxAttackHorizon,
                   "worst-case: look-ahead steps, {range} (default 1)");
  cmd->add_option("--timing", o->timing,
                  "worst-case with --async: scenario (default: staggered updates) or adversarial "
                  "(the search also chooses update times and delays within tau)");
  cmd->add_option("--side", o->side, "inside-trim: pull the targets up (default) or down");
  cmd->add_option(
      "--steps", o->steps,
      fmt::format("steps K, 0..2^62 / n (default: the scenario's, else {})", kDefaultSteps));
  AddSeedOption(cmd, "--seed", &o->seed,
                "seed of the initial positions of a bare graph and of the random attacker, "
                "{range} (default 1)");
  cmd->add_option("--out", o->out, "write the frozen scenario (explicit positions) to FILE");
  cmd->add_flag("--json", o->json, "one JSON line");
  cmd->callback([o] { RunAttackCommand(*o); });
}

}  // namespace dpmsr
