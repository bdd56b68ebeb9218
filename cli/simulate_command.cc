#include "cli/simulate_command.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <type_traits>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <unistd.h>

#include "adversaries/attack_run.h"
#include "claims/embedded_data.h"
#include "model/scenario_json.h"
#include "model/validation.h"
#include "optimized/fast_engine.h"
#include "reference/exact_engine.h"
#include "reference/matrix_forms.h"
#include "reference/safety_interval.h"

namespace dpmsr {
namespace {

struct SimulateOptions {
  std::string scenario_path;
  std::string example;
  std::string engine = "exact";
  std::optional<int64_t> steps;
  std::string csv;
  std::optional<int> decimal;
  bool allow_alpha_t_violation = false;
  bool verify_matrices = false;
  CommandMode mode = CommandMode::kRun;
};

Scenario LoadScenario(const SimulateOptions& o) {
  if (!o.example.empty()) {
    for (const EmbeddedExample& e : EmbeddedExamples()) {
      if (e.name == o.example) return ParseScenario(e.json, e.name);
    }
    std::string names;
    for (const EmbeddedExample& e : EmbeddedExamples()) names += " " + std::string(e.name);
    throw InputError("--example",
                     fmt::format("unknown example \"{}\" (known:{})", o.example, names));
  }
  return LoadScenarioFile(o.scenario_path);
}

std::string Approx(const Rational& value) { return FormatSignificant(value, 10); }

// The value types of the two engines, seen by the one run loop below: the
// exact engine's rationals are printed exactly (or with --decimal N digits)
// and compared exactly; the fast engine's doubles are printed with 17
// significant digits in the same format as the exact engine's --decimal
// (so the two CSVs compare line by line) and compared in double.
std::string Format(const Rational& value, std::optional<int> digits) {
  return digits ? FormatSignificant(value, *digits) : FormatExact(value);
}
std::string Format(double value, std::optional<int> digits) {
  return FormatSignificant(FromDouble(value), digits.value_or(17));
}
bool Inside(const Interval& safe, const Rational& x) { return safe.Contains(x); }
bool Inside(const Interval& safe, double x) {
  return ToDouble(safe.lo) <= x && x <= ToDouble(safe.hi);
}
Rational Exact(const Rational& x) { return x; }
Rational Exact(double x) { return FromDouble(x); }

// Whether every normal agent stayed inside the safety interval, and if not,
// the first agent and time at which one left it.
struct SafetyWatch {
  bool inside = true;
  int64_t first_exit = -1;
  int first_exit_agent = -1;
};

// The normal agents at the end of a run, in exact arithmetic on the
// engine's final values: the range of their positions x-hat, their initial
// range, their largest |v|, and a short list of who they are.
struct FinalState {
  Rational lo, hi, lo0, hi0, max_speed;
  std::string normal;
};

template <typename Engine>
FinalState Summarize(const Engine& engine) {
  const Scenario& scenario = engine.scenario();
  std::optional<Rational> lo, hi, max_speed, lo0, hi0;
  std::string normal;
  int normal_count = 0;
  for (int i = 0; i < scenario.num_agents(); ++i) {
    if (scenario.IsMalicious(i)) continue;
    const Rational x = Exact(engine.position_hat(i, engine.k()));
    const Rational v = Exact(engine.velocity(i));
    const Rational speed = v < 0 ? Rational(-v) : v;
    const Rational x0 = scenario.x0[i] - scenario.delta[i];
    if (!lo || x < *lo) lo = x;
    if (!hi || x > *hi) hi = x;
    if (!lo0 || x0 < *lo0) lo0 = x0;
    if (!hi0 || x0 > *hi0) hi0 = x0;
    if (!max_speed || speed > *max_speed) max_speed = speed;
    ++normal_count;
    if (normal_count <= 8) normal += fmt::format("{}{}", normal.empty() ? "" : ", ", i + 1);
  }
  if (normal_count > 8) normal += fmt::format(", ... ({} normal agents)", normal_count);
  return {*lo, *hi, *lo0, *hi0, *max_speed, normal};
}

// The summary on stderr: the scenario, the safety interval and whether the
// normal agents stayed inside it, the final spread and speeds, the outcome.
void PrintSummary(const Scenario& scenario, bool exact, bool asynchronous, const Interval& safe,
                  const SafetyWatch& watch, const FinalState& end) {
  const Rational spread = end.hi - end.lo;
  const Rational initial_spread = end.hi0 - end.lo0;
  fmt::print(
      std::cerr,
      "scenario: {} agents, {} edges, f = {} ({}), {}, {}, {} malicious, {} steps, {} engine\n",
      scenario.num_agents(), scenario.graph.num_edges(), scenario.f,
      scenario.model == MaliciousModel::kFTotal ? "f-total" : "f-local",
      scenario.algorithm == Algorithm::kDpMsr ? "DP-MSR" : "conventional law eq3",
      asynchronous ? fmt::format("asynchronous, tau = {}", scenario.tau) : "synchronous",
      scenario.malicious.size(), scenario.steps, exact ? "exact" : "fast double");
  fmt::print(std::cerr, "safety interval {} = [{}, {}]  (approx. [{}, {}])\n",
             asynchronous ? "S_tau (eqn: DelaySafetyInterval)" : "S (eqn: SafetyInterval)",
             FormatExact(safe.lo), FormatExact(safe.hi), Approx(safe.lo), Approx(safe.hi));
  const char* compared = exact ? "" : " (compared in double)";
  if (watch.inside) {
    fmt::print(std::cerr,
               "normal agents inside the safety interval{} at every step k = 0..{}: yes\n",
               compared, scenario.steps);
  } else {
    fmt::print(std::cerr,
               "normal agents inside the safety interval{} at every step: NO (agent {} left it at "
               "k = {})\n",
               compared, watch.first_exit_agent + 1, watch.first_exit);
  }
  fmt::print(std::cerr, "final spread of normal positions at k = {}: {}{}\n", scenario.steps,
             Approx(spread), exact ? fmt::format("  ({} bits exact)", BitLength(spread)) : "");
  fmt::print(std::cerr, "final normal positions in [{}, {}]\n", Approx(end.lo), Approx(end.hi));
  fmt::print(std::cerr, "max |v| of normal agents at k = {}: {}\n", scenario.steps,
             Approx(end.max_speed));
  // Agreement is judged as a final spread below 1/1000 of the initial one;
  // the theorems promise only the limit, so this reports what the run
  // shows, not a proof.
  const bool agreed = initial_spread > 0 ? spread * 1000 <= initial_spread : spread == 0;
  fmt::print(
      std::cerr, "outcome: normal agents {} {} at k = {} (spread {}, initial {}){}\n", end.normal,
      agreed ? "agree to 1/1000 of their initial spread" : "do not agree", scenario.steps,
      Approx(spread), Approx(initial_spread),
      agreed ? (watch.inside ? ", inside the safety interval" : ", but left the safety interval")
             : "");
}

// Runs `scenario` on Engine (ExactEngine or FastEngine), writes the CSV and
// the summary. When stderr is a terminal, a progress line (steps done, rate,
// ETA) is refreshed about once a second.
template <typename Engine>
void Run(const SimulateOptions& o, Scenario moved_scenario, std::ostream* csv) {
  constexpr bool kExact = std::is_same_v<Engine, ExactEngine>;
  // The engine takes the scenario over, so a large generated network is not
  // held twice; everything below reads the engine's copy.
  Engine engine(std::move(moved_scenario));
  const Scenario& scenario = engine.scenario();
  const bool asynchronous = scenario.IsAsynchronous() || scenario.tau > 0;
  const Interval safe = asynchronous ? DelaySafetyInterval(scenario) : SafetyInterval(scenario);
  const int n = scenario.num_agents();

  // --verify-matrices comes with --engine exact (RunSimulate checks it).
  std::optional<MatrixFormVerifier> verifier;
  if constexpr (kExact) {
    if (o.verify_matrices) verifier.emplace(scenario);
  }
  SafetyWatch watch;
  auto observe = [&] {
    if constexpr (kExact) {
      if (verifier) verifier->Observe(engine);
    }
    for (int i = 0; i < n && watch.inside; ++i) {
      if (!scenario.IsMalicious(i) && !Inside(safe, engine.position_hat(i, engine.k()))) {
        watch = {false, engine.k(), i};
      }
    }
    if (csv) {
      for (int i = 0; i < n; ++i) {
        fmt::print(*csv, "{},{},{},{}\n", engine.k(), i + 1, Format(engine.position(i), o.decimal),
                   Format(engine.velocity(i), o.decimal));
      }
    }
  };
  const bool progress = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto last_report = start;
  if (csv) fmt::print(*csv, "k,agent,x,v\n");
  observe();
  while (engine.k() < scenario.steps) {
    engine.Step();
    observe();
    const auto now = std::chrono::steady_clock::now();
    if (progress && now - last_report >= std::chrono::seconds(1)) {
      last_report = now;
      const double seconds = std::chrono::duration<double>(now - start).count();
      const double rate = engine.k() / seconds;
      fmt::print(std::cerr, "\rstep {}/{}  {:.3g} agent-steps/s  ETA {:.0f} s   ", engine.k(),
                 scenario.steps, rate * n, (scenario.steps - engine.k()) / rate);
    }
  }
  if (progress && last_report != start) fmt::print(std::cerr, "\n");
  if (csv) csv->flush();
  PrintSummary(scenario, kExact, asynchronous, safe, watch, Summarize(engine));
  if constexpr (kExact) {
    if (verifier) fmt::print(std::cerr, "{}", verifier->Summary());
  }
}

void RunSimulate(const SimulateOptions& o) {
  Scenario scenario = LoadScenario(o);
  if (o.steps) scenario.steps = *o.steps;
  if (o.allow_alpha_t_violation) scenario.allow_alpha_T_violation = true;
  if (o.decimal && *o.decimal < 1) {
    throw InputError("--decimal", fmt::format("must be >= 1, got {}", *o.decimal));
  }
  Validate(scenario);
  for (const std::string& w : ModelWarnings(scenario)) fmt::print(std::cerr, "warning: {}\n", w);
  if (o.verify_matrices && o.engine != "exact") {
    throw InputError("--verify-matrices", "needs --engine exact");
  }
  // The output is opened before any work, so that an unwritable path is
  // refused before a long run rather than after it.
  std::ostream* csv = nullptr;
  std::ofstream csv_file;
  if (o.csv == "-") {
    csv = &std::cout;
  } else if (!o.csv.empty()) {
    csv_file.open(o.csv);
    if (!csv_file) throw InputError("--csv", fmt::format("cannot write \"{}\"", o.csv));
    csv = &csv_file;
  }
  BeginWork(o.mode);
  if (!scenario.IsScripted()) {
    // Adaptive adversaries read the exact state: they run on the exact
    // engine, and the chosen engine reruns the frozen attack.
    AttackRun attack(std::move(scenario));
    attack.Run();
    scenario = attack.Frozen();
    fmt::print(std::cerr,
               "malicious strategies ran on the exact engine and were frozen into positions\n");
  }

  if (o.engine == "fast") {
    Run<FastEngine>(o, std::move(scenario), csv);
  } else {
    Run<ExactEngine>(o, std::move(scenario), csv);
  }
}

}  // namespace

void AddSimulateCommand(CLI::App& app, CommandMode mode) {
  auto options = std::make_shared<SimulateOptions>();
  options->mode = mode;
  CLI::App* cmd =
      app.add_subcommand("simulate", "Run a scenario with the exact or the fast engine");
  auto* path =
      cmd->add_option("scenario", options->scenario_path, "Scenario JSON file, or - for stdin");
  auto* example = cmd->add_option("--example", options->example,
                                  "Run an embedded example (examples/NAME.json) instead of a file");
  path->excludes(example);
  cmd->add_option("--engine", options->engine, "Engine: exact (rationals) or fast (double)")
      ->check(CLI::IsMember({"exact", "fast"}));
  cmd->add_option("--steps", options->steps, "Number of steps K (overrides the scenario's)");
  cmd->add_option("--csv", options->csv, "Write k,agent,x,v rows to FILE, or - for stdout");
  cmd->add_option("--decimal", options->decimal,
                  "Print N significant digits instead of exact fractions");
  cmd->add_flag("--allow-alpha-T-violation", options->allow_alpha_t_violation,
                "Run even though condition eqn:alpha_T fails");
  cmd->add_flag("--verify-matrices", options->verify_matrices,
                "Check the matrix forms of the lemmas at every step (exact)");
  cmd->callback([options, path, example] {
    if (path->count() == 0 && example->count() == 0) {
      throw InputError("scenario", "give a scenario file (or - for stdin) or --example NAME");
    }
    RunSimulate(*options);
  });
}

}  // namespace dpmsr
