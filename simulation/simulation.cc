#include "simulation/simulation.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "adversaries/attack_run.h"
#include "model/exact_json.h"
#include "model/interrupt.h"
#include "model/names.h"
#include "model/out_of_memory.h"
#include "model/rational.h"
#include "model/scenario_json.h"
#include "optimized/fast_engine.h"
#include "reference/exact_engine.h"
#include "reference/matrix_forms.h"
#include "reference/safety_interval.h"
#include "simulation/progress_line.h"
#include "trajectory/exact_doubles.h"

namespace dpmsr {
namespace {

// The scenario as run, as JSON that ParseScenario reads back to it. A
// scripted scenario is its input's JSON (numbers kept as their text) with
// the steps run and allow_alpha_T_violation as run, so that generated
// graphs and values stay generator specs: ToJson would list a 10^6-agent
// k-in graph's 10^7 edges (190 MB, 10 s). A frozen attack is ToJson of the
// frozen scenario.
std::string ScenarioAsRun(const ScenarioSource& source, const Scenario& scenario, bool frozen) {
  if (frozen) return ToJson(scenario);
  nlohmann::json root = internal::ParseExactJson(source.text, source.name);
  root["steps"] = scenario.steps;
  if (scenario.allow_alpha_T_violation) root["allow_alpha_T_violation"] = true;
  return root.dump();
}

std::string Approx(const Rational& value) { return FormatSignificant(value, 10); }

// Whether every normal agent stayed inside the safety interval, and if not,
// the first agent and time at which one left it.
struct SafetyWatch {
  bool inside = true;
  int64_t first_exit = -1;
  int first_exit_agent = -1;
  // How far outside that agent was then, exact, and on which side.
  Rational distance;
  bool below = false;
};

// The watch of the first exit: normal agent i at the engine's k, at
// x-hat_i[k] = x (exact) outside `safe`.
SafetyWatch Exit(int64_t k, int i, const Rational& x, const Interval& safe) {
  const bool below = x < safe.lo;
  return {false, k, i, below ? Rational(safe.lo - x) : Rational(x - safe.hi), below};
}

// The normal agents at the end of a run, exact: the range of their
// positions x-hat, their initial range, their largest |v|, and a short
// list of who they are.
struct FinalState {
  Rational lo, hi, lo0, hi0, max_speed;
  std::string normal;
};

// The initial range [lo0, hi0] of the normal agents' x-hat_i[0] = x0_i -
// delta_i and the short list of who they are, into `end`.
void SummarizeStart(const Scenario& scenario, const std::vector<uint8_t>& malicious,
                    FinalState& end) {
  std::optional<Rational> lo0, hi0;
  int normal_count = 0;
  for (int i = 0; i < scenario.num_agents(); ++i) {
    if (malicious[i]) continue;
    // Without an offset x-hat_i[0] is x0_i itself: compared in place, not
    // copied (a subtraction allocates), so a large run's summary stays cheap.
    std::optional<Rational> shifted;
    if (scenario.delta[i] != 0) shifted = scenario.x0[i] - scenario.delta[i];
    const Rational& hat0 = shifted ? *shifted : scenario.x0[i];
    if (!lo0 || hat0 < *lo0) lo0 = hat0;
    if (!hi0 || hat0 > *hi0) hi0 = hat0;
    ++normal_count;
    if (normal_count <= 8) end.normal += fmt::format("{}{}", end.normal.empty() ? "" : ", ", i + 1);
  }
  if (normal_count > 8) end.normal += fmt::format(", ... ({} normal agents)", normal_count);
  end.lo0 = *lo0;
  end.hi0 = *hi0;
}

// The final state of an exact run: its rationals compared.
FinalState Summarize(const ExactEngine& engine, const std::vector<uint8_t>& malicious) {
  FinalState end;
  SummarizeStart(engine.scenario(), malicious, end);
  std::optional<Rational> lo, hi, max_speed;
  for (int i = 0; i < engine.scenario().num_agents(); ++i) {
    if (malicious[i]) continue;
    const Rational x = engine.position_hat(i, engine.k());
    const Rational v = engine.velocity(i);
    const Rational speed = v < 0 ? Rational(-v) : v;
    if (!lo || x < *lo) lo = x;
    if (!hi || x > *hi) hi = x;
    if (!max_speed || speed > *max_speed) max_speed = speed;
  }
  end.lo = *lo;
  end.hi = *hi;
  end.max_speed = *max_speed;
  return end;
}

// The final state of a double run, still exact: the extreme agents are
// found by double comparisons, which are exact, and only the three extreme
// doubles become rationals (trajectory/exact_doubles.h).
FinalState Summarize(const FastEngine& engine, const std::vector<uint8_t>& malicious) {
  FinalState end;
  SummarizeStart(engine.scenario(), malicious, end);
  DoubleRange x, speed;
  for (int i = 0; i < engine.scenario().num_agents(); ++i) {
    if (malicious[i]) continue;
    x.Add(engine.position_hat(i, engine.k()));
    speed.Add(std::fabs(engine.velocity(i)));
  }
  end.lo = x.lo();
  end.hi = x.hi();
  end.max_speed = speed.hi();
  return end;
}

// The summary of a run from its safety watch and final state.
SimulationSummary MakeSummary(bool asynchronous, const Interval& safe, const SafetyWatch& watch,
                              const FinalState& end) {
  SimulationSummary s;
  s.asynchronous = asynchronous;
  s.safe_lo = safe.lo;
  s.safe_hi = safe.hi;
  s.inside = watch.inside;
  s.first_exit_k = watch.first_exit;
  s.first_exit_agent = watch.first_exit_agent;
  s.final_lo = end.lo;
  s.final_hi = end.hi;
  s.initial_lo = end.lo0;
  s.initial_hi = end.hi0;
  s.max_speed = end.max_speed;
  return s;
}

// The summary on stderr: the scenario, the safety interval and whether the
// normal agents stayed inside it, the final spread and speeds, the outcome.
void PrintSummary(const Scenario& scenario, bool exact, bool asynchronous, const Interval& safe,
                  const SafetyWatch& watch, const FinalState& end, bool agreed) {
  const Rational spread = end.hi - end.lo;
  const Rational initial_spread = end.hi0 - end.lo0;
  fmt::print(
      std::cerr,
      "scenario: {} agents, {} edges, f = {} ({}), {}, {}, {} malicious, {} steps, {} engine\n",
      scenario.num_agents(), scenario.graph.num_edges(), scenario.f,
      NameOf(kMaliciousModelNames, scenario.model),
      scenario.algorithm == Algorithm::kDpMsr ? "DP-MSR" : "conventional law eq3",
      asynchronous ? fmt::format("asynchronous, tau = {}", scenario.tau) : "synchronous",
      scenario.malicious.size(), scenario.steps, exact ? "exact" : "fast double");
  fmt::print(std::cerr, "safety interval {} = [{}, {}]  (approx. [{}, {}])\n",
             asynchronous ? "S_tau (eqn: DelaySafetyInterval)" : "S (eqn: SafetyInterval)",
             FormatExact(safe.lo), FormatExact(safe.hi), Approx(safe.lo), Approx(safe.hi));
  // The double comparison is exact (trajectory/exact_doubles.h), so the
  // verdict is the exact one on the engine's doubles.
  const char* compared = exact ? "" : " (the doubles compared exactly)";
  if (watch.inside) {
    fmt::print(std::cerr,
               "normal agents inside the safety interval{} at every step k = 0..{}: yes\n",
               compared, scenario.steps);
  } else {
    // The distance tells an exit by a double's rounding (an input such as
    // 0.1 rounded at the start, a step's roundings) from a real one.
    fmt::print(std::cerr,
               "normal agents inside the safety interval{} at every step: NO (agent {} left it at "
               "k = {}, {} {} it)\n",
               compared, watch.first_exit_agent + 1, watch.first_exit, Approx(watch.distance),
               watch.below ? "below" : "above");
  }
  fmt::print(std::cerr, "final spread of normal positions at k = {}: {}{}\n", scenario.steps,
             Approx(spread), exact ? fmt::format("  ({} bits exact)", BitLength(spread)) : "");
  fmt::print(std::cerr, "final normal positions in [{}, {}]\n", Approx(end.lo), Approx(end.hi));
  fmt::print(std::cerr, "max |v| of normal agents at k = {}: {}\n", scenario.steps,
             Approx(end.max_speed));
  fmt::print(
      std::cerr, "outcome: normal agents {} {} at k = {} (spread {}, initial {}){}\n", end.normal,
      agreed ? "agree to 1/1000 of their initial spread" : "do not agree", scenario.steps,
      Approx(spread), Approx(initial_spread),
      agreed ? (watch.inside ? ", inside the safety interval" : ", but left the safety interval")
             : "");
}

// The --timing line: the run loop's wall time (steps, checks and outputs,
// from k = 0 to the outputs' last byte; not the reading, the setup or the
// summary) and its rates.
void PrintTiming(const SimulationOutputs& out, int n, int64_t steps,
                 std::chrono::steady_clock::duration elapsed) {
  const double seconds = std::chrono::duration<double>(elapsed).count();
  std::string rows;
  if (out.csv || out.hdf5) {
    const double written =
        static_cast<double>(out.selection.NumWrittenSteps()) * out.selection.agents.size();
    rows = fmt::format(", {} rows written: {:.4g} rows/s", written, written / seconds);
  }
  fmt::print(std::cerr, "run loop: {} steps of {} agents in {:.3f} s: {:.4g} agent-steps/s{}\n",
             steps, n, seconds, static_cast<double>(steps) * n / seconds, rows);
}

// The per-step safety check: whether the normal agents' x-hat_i[k] are all
// inside the safety interval. The exact engine's rationals are compared
// exactly; the fast engine's doubles against the interval's ends rounded
// once outwards to doubles, which is the same exact comparison at the cost
// of two double comparisons (trajectory/exact_doubles.h).
class SafetyCheck {
 public:
  SafetyCheck(const Interval& safe, const std::vector<uint8_t>& malicious)
      : safe_(safe), bounds_(safe.lo, safe.hi), malicious_(malicious) {}

  // The first normal agent outside at the engine's k, or -1.
  int FirstOutside(const ExactEngine& engine) const {
    for (int i = 0; i < static_cast<int>(malicious_.size()); ++i) {
      if (!malicious_[i] && !safe_.Contains(engine.position_hat(i, engine.k()))) return i;
    }
    return -1;
  }
  int FirstOutside(const FastEngine& engine) const {
    const int n = static_cast<int>(malicious_.size());
    const double* const x = engine.positions_hat().data();
    // One pass without a branch per agent, across the engine's threads
    // for a large network (the pass costs about an eighth of a step); the
    // agent is looked for only when some agent is outside.
    bool inside = true;
#pragma omp parallel for schedule(static) reduction(&& : inside) if (n > 65536)
    for (int i = 0; i < n; ++i) {
      inside = inside && (bounds_.Contains(x[i]) || malicious_[i] != 0);
    }
    if (inside) return -1;
    for (int i = 0; i < n; ++i) {
      if (!malicious_[i] && !bounds_.Contains(x[i])) return i;
    }
    return -1;
  }

 private:
  const Interval& safe_;
  ExactDoubleInterval bounds_;
  const std::vector<uint8_t>& malicious_;
};

// Writes the engine's step k to the outputs. The exact engine's rationals
// go to the CSV exactly (or with --decimal N digits) and to HDF5 rounded to
// nearest; the fast engine's doubles go to both as they are (the CSV in
// shortest round-trip form, or with --decimal N digits as the exact
// engine prints them).
class StepWriter {
 public:
  StepWriter(SimulationOutputs& out, std::optional<int> decimal) : out_(out), decimal_(decimal) {
    if (out_.hdf5) {
      x_.resize(out_.selection.agents.size());
      v_.resize(out_.selection.agents.size());
    }
  }

  void Write(const ExactEngine& engine) {
    double* const x_row = MemoryRow(out_.x);
    double* const v_row = MemoryRow(out_.v);
    for (size_t a = 0; a < out_.selection.agents.size(); ++a) {
      const int i = out_.selection.agents[a];
      const Rational x = engine.position(i);
      const Rational v = engine.velocity(i);
      if (out_.csv) out_.csv->Row(engine.k(), i + 1, Text(x), Text(v));
      if (out_.hdf5) {
        x_[a] = ToDouble(x);
        v_[a] = ToDouble(v);
      }
      if (x_row) {
        x_row[a] = ToDouble(x);
        v_row[a] = ToDouble(v);
      }
      if (out_.exact_x) out_.exact_x->push_back(x);
      if (out_.exact_v) out_.exact_v->push_back(v);
    }
    if (out_.hdf5) out_.hdf5->WriteStep(x_, v_);
    ++written_;
  }
  void Write(const FastEngine& engine) {
    double* const x_row = MemoryRow(out_.x);
    double* const v_row = MemoryRow(out_.v);
    for (size_t a = 0; a < out_.selection.agents.size(); ++a) {
      const int i = out_.selection.agents[a];
      const double x = engine.position(i);
      const double v = engine.velocity(i);
      if (out_.csv) {
        if (decimal_) {
          out_.csv->Row(engine.k(), i + 1, Text(FromDouble(x)), Text(FromDouble(v)));
        } else {
          out_.csv->Row(engine.k(), i + 1, x, v);
        }
      }
      if (out_.hdf5) {
        x_[a] = x;
        v_[a] = v;
      }
      if (x_row) {
        x_row[a] = x;
        v_row[a] = v;
      }
    }
    if (out_.hdf5) out_.hdf5->WriteStep(x_, v_);
    ++written_;
  }

 private:
  std::string Text(const Rational& value) const {
    return decimal_ ? FormatSignificant(value, *decimal_) : FormatExact(value);
  }
  // The start of the next written step's row of a memory output, or null
  // when the run keeps none.
  double* MemoryRow(std::span<double> memory) const {
    if (out_.x.empty() || out_.v.empty()) return nullptr;
    return memory.data() + written_ * out_.selection.agents.size();
  }

  SimulationOutputs& out_;
  std::optional<int> decimal_;
  std::vector<double> x_, v_;  // a step's HDF5 row
  size_t written_ = 0;         // steps written so far
};

// Ends the outputs of a run stopped at step k of `steps`, whose last
// written step was `last_written`: each file is kept as PATH.incomplete
// (the CSV ending with a comment line, the HDF5 file cut to the written
// steps with an `incomplete` attribute) and the CSV on standard output ends
// with the comment line. Returns where the run stopped and what was kept,
// for the error message.
std::string KeepIncomplete(SimulationOutputs& out, int64_t k, int64_t steps, int64_t last_written) {
  const std::string stopped = fmt::format("stopped at k = {} of {}", k, steps);
  if (!out.csv && !out.hdf5) return stopped;
  const std::string note =
      fmt::format("{}; the rows hold the written steps k = 0..{}", stopped, last_written);
  std::vector<std::string> kept;
  if (out.csv) {
    const std::string name = out.csv->FinishIncomplete(note);
    kept.push_back(name == "standard output" ? "the CSV on standard output is incomplete"
                                             : fmt::format("the CSV kept as {}", name));
  }
  if (out.hdf5)
    kept.push_back(fmt::format("the HDF5 file kept as {}", out.hdf5->FinishIncomplete(note)));
  return fmt::format("{}; {} (written steps k = 0..{})", stopped, fmt::join(kept, " and "),
                     last_written);
}

// Runs `scenario` on Engine (ExactEngine or FastEngine), writes the
// outputs and the summary. With o.progress, a progress line
// (steps done, rate, ETA) is refreshed about once a second. On SIGINT or
// SIGTERM the run stops at the next step boundary, keeps its outputs
// incomplete (KeepIncomplete) and throws Interrupted.
template <typename Engine>
SimulationSummary Run(const SimulationOptions& o, Scenario moved_scenario, SimulationOutputs& out) {
  constexpr bool kExact = std::is_same_v<Engine, ExactEngine>;
  // The engine takes the scenario over, so a large generated network is not
  // held twice; everything below reads the engine's copy.
  Engine engine(std::move(moved_scenario));
  const Scenario& scenario = engine.scenario();
  const bool asynchronous = scenario.IsAsynchronous() || scenario.tau > 0;
  const Interval safe = asynchronous ? DelaySafetyInterval(scenario) : SafetyInterval(scenario);
  const int n = scenario.num_agents();
  std::vector<uint8_t> malicious(n, 0);
  for (const MaliciousAgent& m : scenario.malicious) malicious[m.agent] = 1;
  const SafetyCheck check(safe, malicious);
  StepWriter writer(out, o.decimal);
  const bool writes =
      out.csv || out.hdf5 || (!out.x.empty() && !out.v.empty()) || out.exact_x || out.exact_v;

  // --verify-matrices comes with --engine exact (RunSimulate checks it).
  std::optional<MatrixFormVerifier> verifier;
  if constexpr (kExact) {
    if (o.verify_matrices) verifier.emplace(scenario);
  }
  SafetyWatch watch;
  int64_t last_written = -1;
  auto observe = [&] {
    if constexpr (kExact) {
      if (verifier) verifier->Observe(engine);
    }
    if (watch.inside) {
      const int outside = check.FirstOutside(engine);
      if (outside >= 0) {
        if constexpr (kExact) {
          watch = Exit(engine.k(), outside, engine.position_hat(outside, engine.k()), safe);
        } else {
          watch =
              Exit(engine.k(), outside, FromDouble(engine.position_hat(outside, engine.k())), safe);
        }
      }
    }
    if (writes && out.selection.Writes(engine.k())) {
      writer.Write(engine);
      last_written = engine.k();
    }
  };
  // The clock is read only for the progress line, and then once per at
  // least 2^16 agent-steps, so that a small network's fast steps are not
  // slowed by it.
  const int64_t steps_per_clock_read = std::max<int64_t>(1, (int64_t{1} << 16) / n);
  const auto start = std::chrono::steady_clock::now();
  ProgressLine progress(o.progress);
  Activity activity(kExact ? "running the exact engine at k = 0"
                           : "running the fast engine at k = 0");
  observe();
  while (engine.k() < scenario.steps) {
    StopIfInterrupted(
        [&] { return KeepIncomplete(out, engine.k(), scenario.steps, last_written); });
    // The activity an out-of-memory error names: every step of the exact
    // engine; the fast engine's steps are too short to format one each, so
    // it is renewed as often as the clock is read.
    if (kExact || engine.k() % steps_per_clock_read == 0) {
      std::array<char, 80> doing{};
      fmt::format_to_n(doing.data(), doing.size() - 1, "running the {} engine {} k = {}",
                       kExact ? "exact" : "fast", kExact ? "at" : "from", engine.k() + 1);
      activity.Update(doing.data());
    }
    engine.Step();
    observe();
    if (progress.enabled() && engine.k() % steps_per_clock_read == 0 && progress.Due()) {
      const double rate = engine.k() / progress.seconds();
      progress.Draw(fmt::format("step {}/{}  {:.3g} agent-steps/s  ETA {:.0f} s", engine.k(),
                                scenario.steps, rate * n, (scenario.steps - engine.k()) / rate));
    }
  }
  progress.Finish();
  if (out.csv) out.csv->Finish();
  if (out.hdf5) out.hdf5->Finish();
  const auto elapsed = std::chrono::steady_clock::now() - start;
  if (o.timing) PrintTiming(out, n, scenario.steps, elapsed);
  const FinalState end = Summarize(engine, malicious);
  SimulationSummary summary = MakeSummary(asynchronous, safe, watch, end);
  summary.loop_seconds = std::chrono::duration<double>(elapsed).count();
  if (o.report) {
    PrintSummary(scenario, kExact, asynchronous, safe, watch, end, summary.agreed());
    if constexpr (kExact) {
      if (verifier) fmt::print(std::cerr, "{}", verifier->Summary());
    }
  }
  return summary;
}

}  // namespace

void RequireSimulationMemory(const Scenario& scenario, EngineKind engine) {
  if (engine == EngineKind::kExact || !scenario.IsScripted()) {
    // The exact engine runs the scenario, or its adaptive adversaries.
    RequireMemory(scenario.tau > 0 ? "tau" : "agents",
                  fmt::format("{} agents, {} edges and tau = {} on the exact engine",
                              scenario.num_agents(), scenario.graph.num_edges(), scenario.tau),
                  EstimatedRunBytes(scenario.num_agents(), scenario.graph.num_edges(), scenario.tau,
                                    EngineKind::kExact));
  }
}

bool SimulationSummary::agreed() const {
  // Agreement is judged as a final spread below 1/1000 of the initial one;
  // the theorems promise only the limit, so this reports what the run
  // shows, not a proof.
  const Rational spread = final_spread();
  const Rational initial = initial_spread();
  return initial > 0 ? spread * 1000 <= initial : spread == 0;
}

SimulationSummary Simulate(Scenario scenario, const ScenarioSource& source,
                           const SimulationOptions& o, SimulationOutputs& out) {
  const bool frozen = !scenario.IsScripted();
  if (frozen) {
    // Adaptive adversaries read the exact state: they run on the exact
    // engine, and the chosen engine reruns the frozen attack.
    const Activity activity("setting up the malicious strategies on the exact engine");
    AttackRun attack(std::move(scenario));
    attack.Run();
    scenario = attack.Frozen();
    if (o.report) {
      fmt::print(std::cerr,
                 "malicious strategies ran on the exact engine and were frozen into positions\n");
    }
  }
  const bool fast = o.engine == EngineKind::kFast;
  if (out.hdf5) {
    out.hdf5->WriteAttributes(
        {ScenarioAsRun(source, scenario, frozen), fast ? "fast double" : "exact",
         fast ? "the fast engine's doubles, as computed"
              : "the exact engine's rationals, each rounded to the nearest double"});
  }
  SimulationSummary summary = fast ? Run<FastEngine>(o, std::move(scenario), out)
                                   : Run<ExactEngine>(o, std::move(scenario), out);
  summary.frozen = frozen;
  return summary;
}

}  // namespace dpmsr
