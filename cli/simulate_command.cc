#include "cli/simulate_command.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <unistd.h>

#include "cli/embedded_examples.h"
#include "model/scenario_json.h"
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
};

Scenario LoadScenario(const SimulateOptions& o) {
  if (!o.example.empty()) {
    for (const EmbeddedExample& e : EmbeddedExamples()) {
      if (e.name == o.example) return ParseScenario(e.json, e.name);
    }
    std::string names;
    for (const EmbeddedExample& e : EmbeddedExamples()) names += " " + std::string(e.name);
    throw InputError("--example", fmt::format("unknown example \"{}\" (known:{})", o.example, names));
  }
  return LoadScenarioFile(o.scenario_path);
}

class Formatter {
 public:
  explicit Formatter(std::optional<int> digits) : digits_(digits) {}
  std::string operator()(const Rational& value) const {
    return digits_ ? FormatSignificant(value, *digits_) : FormatExact(value);
  }

 private:
  std::optional<int> digits_;
};

std::string Approx(const Rational& value) { return FormatSignificant(value, 10); }

// --engine fast: the double engine (optimized/fast_engine.h). CSV values
// carry 17 significant digits (--decimal N: N), formatted as the exact
// engine's --decimal so that the two CSVs can be compared line by line; the
// safety check compares in double. When stderr is a terminal, a progress
// line (steps done, rate, ETA) is refreshed about once a second.
int RunFast(const SimulateOptions& o, const Scenario& scenario, std::ostream* csv, const Interval& safe,
            bool asynchronous) {
  if (o.verify_matrices) throw InputError("--verify-matrices", "needs --engine exact");
  const int digits = o.decimal.value_or(17);
  const int n = scenario.num_agents();
  FastEngine engine(scenario);
  const double safe_lo = ToDouble(safe.lo), safe_hi = ToDouble(safe.hi);
  bool inside = true;
  int64_t first_exit = -1;
  int first_exit_agent = -1;
  auto observe = [&] {
    for (int i = 0; i < n && inside; ++i) {
      const double x = engine.position_hat(i, engine.k());
      if (!scenario.IsMalicious(i) && !(safe_lo <= x && x <= safe_hi)) {
        inside = false;
        first_exit = engine.k();
        first_exit_agent = i;
      }
    }
    if (csv) {
      for (int i = 0; i < n; ++i) {
        fmt::print(*csv, "{},{},{},{}\n", engine.k(), i + 1, FormatSignificant(FromDouble(engine.position(i)), digits),
                   FormatSignificant(FromDouble(engine.velocity(i)), digits));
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
      fmt::print(std::cerr, "\rstep {}/{}  {:.3g} agent-steps/s  ETA {:.0f} s   ", engine.k(), scenario.steps,
                 rate * n, (scenario.steps - engine.k()) / rate);
    }
  }
  if (progress && last_report != start) fmt::print(std::cerr, "\n");
  if (csv) csv->flush();

  double lo = INFINITY, hi = -INFINITY, max_speed = 0;
  for (int i = 0; i < n; ++i) {
    if (scenario.IsMalicious(i)) continue;
    lo = std::min(lo, engine.position_hat(i, engine.k()));
    hi = std::max(hi, engine.position_hat(i, engine.k()));
    max_speed = std::max(max_speed, std::abs(engine.velocity(i)));
  }
  fmt::print(std::cerr, "scenario: {} agents, {} edges, f = {}, {}, {} malicious, {} steps, fast double engine\n", n,
             scenario.graph.num_edges(), scenario.f,
             asynchronous ? fmt::format("asynchronous, tau = {}", scenario.tau) : "synchronous",
             scenario.malicious.size(), scenario.steps);
  fmt::print(std::cerr, "safety interval {} = [{}, {}]  (approx. [{}, {}])\n",
             asynchronous ? "S_tau (eqn: DelaySafetyInterval)" : "S (eqn: SafetyInterval)",
             FormatExact(safe.lo), FormatExact(safe.hi), Approx(safe.lo), Approx(safe.hi));
  if (inside) {
    fmt::print(std::cerr, "normal agents inside the safety interval (in double) at every step k = 0..{}: yes\n",
               scenario.steps);
  } else {
    fmt::print(std::cerr, "normal agents inside the safety interval (in double) at every step: NO (agent {} left it at k = {})\n",
               first_exit_agent + 1, first_exit);
  }
  fmt::print(std::cerr, "final spread of normal positions at k = {}: {:.10g}\n", scenario.steps, hi - lo);
  fmt::print(std::cerr, "final normal positions in [{:.10g}, {:.10g}]\n", lo, hi);
  fmt::print(std::cerr, "max |v| of normal agents at k = {}: {:.10g}\n", scenario.steps, max_speed);
  return 0;
}

int RunSimulate(const SimulateOptions& o) {
  Scenario scenario = LoadScenario(o);
  if (o.steps) scenario.steps = *o.steps;
  if (o.allow_alpha_t_violation) scenario.allow_alpha_T_violation = true;
  if (o.decimal && *o.decimal < 1) {
    throw InputError("--decimal", fmt::format("must be >= 1, got {}", *o.decimal));
  }
  Validate(scenario);
  for (const std::string& w : ModelWarnings(scenario)) fmt::print(std::cerr, "warning: {}\n", w);

  std::ostream* csv = nullptr;
  std::ofstream csv_file;
  if (o.csv == "-") {
    csv = &std::cout;
  } else if (!o.csv.empty()) {
    csv_file.open(o.csv);
    if (!csv_file) throw InputError("--csv", fmt::format("cannot write \"{}\"", o.csv));
    csv = &csv_file;
  }
  const Formatter format(o.decimal);
  const bool asynchronous = scenario.IsAsynchronous() || scenario.tau > 0;
  const Interval safe = asynchronous ? DelaySafetyInterval(scenario) : SafetyInterval(scenario);
  if (o.engine == "fast") return RunFast(o, scenario, csv, safe, asynchronous);
  const int n = scenario.num_agents();

  ExactEngine engine(scenario);
  std::optional<MatrixFormVerifier> verifier;
  if (o.verify_matrices) verifier.emplace(scenario);
  bool inside = true;
  int64_t first_exit = -1;
  int first_exit_agent = -1;
  auto observe = [&] {
    if (verifier) verifier->Observe(engine);
    for (int i = 0; i < n; ++i) {
      if (!scenario.IsMalicious(i) && !safe.Contains(engine.position_hat(i, engine.k())) && inside) {
        inside = false;
        first_exit = engine.k();
        first_exit_agent = i;
      }
    }
    if (csv) {
      for (int i = 0; i < n; ++i) {
        fmt::print(*csv, "{},{},{},{}\n", engine.k(), i + 1, format(engine.position(i)),
                   format(engine.velocity(i)));
      }
    }
  };
  if (csv) fmt::print(*csv, "k,agent,x,v\n");
  observe();
  while (engine.k() < scenario.steps) {
    engine.Step();
    observe();
  }
  if (csv) csv->flush();

  std::optional<Rational> lo, hi, max_speed;
  for (int i = 0; i < n; ++i) {
    if (scenario.IsMalicious(i)) continue;
    const Rational x = engine.position_hat(i, engine.k());
    const Rational v = engine.velocity(i);
    const Rational speed = v < 0 ? Rational(-v) : v;
    if (!lo || x < *lo) lo = x;
    if (!hi || x > *hi) hi = x;
    if (!max_speed || speed > *max_speed) max_speed = speed;
  }
  const Rational spread = *hi - *lo;
  fmt::print(std::cerr, "scenario: {} agents, {} edges, f = {} ({}), {}, {}, {} malicious, {} steps\n",
             n, scenario.graph.num_edges(), scenario.f,
             scenario.model == MaliciousModel::kFTotal ? "f-total" : "f-local",
             scenario.algorithm == Algorithm::kDpMsr ? "DP-MSR" : "conventional law eq3",
             asynchronous ? fmt::format("asynchronous, tau = {}", scenario.tau) : "synchronous",
             scenario.malicious.size(), scenario.steps);
  fmt::print(std::cerr, "safety interval {} = [{}, {}]  (approx. [{}, {}])\n",
             asynchronous ? "S_tau (eqn: DelaySafetyInterval)" : "S (eqn: SafetyInterval)",
             FormatExact(safe.lo), FormatExact(safe.hi), Approx(safe.lo), Approx(safe.hi));
  if (inside) {
    fmt::print(std::cerr, "normal agents inside the safety interval at every step k = 0..{}: yes\n",
               scenario.steps);
  } else {
    fmt::print(std::cerr, "normal agents inside the safety interval at every step: NO (agent {} left it at k = {})\n",
               first_exit_agent + 1, first_exit);
  }
  fmt::print(std::cerr, "final spread of normal positions at k = {}: {}  ({} bits exact)\n",
             scenario.steps, Approx(spread), BitLength(spread));
  fmt::print(std::cerr, "final normal positions in [{}, {}]\n", Approx(*lo), Approx(*hi));
  fmt::print(std::cerr, "max |v| of normal agents at k = {}: {}\n", scenario.steps, Approx(*max_speed));
  if (verifier) fmt::print(std::cerr, "{}", verifier->Summary());
  return 0;
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run a scenario with the exact engine");
  auto* path = cmd->add_option("scenario", options->scenario_path, "Scenario JSON file, or - for stdin");
  auto* example = cmd->add_option("--example", options->example,
                                  "Run an embedded example (examples/NAME.json) instead of a file");
  path->excludes(example);
  cmd->add_option("--engine", options->engine, "Engine: exact (rationals) or fast (double)")
      ->check(CLI::IsMember({"exact", "fast"}));
  cmd->add_option("--steps", options->steps, "Number of steps K (overrides the scenario's)");
  cmd->add_option("--csv", options->csv, "Write k,agent,x,v rows to FILE, or - for stdout");
  cmd->add_option("--decimal", options->decimal, "Print N significant digits instead of exact fractions");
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
