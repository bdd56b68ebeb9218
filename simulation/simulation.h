// The run of `dpmsr simulate`: a checked scenario stepped to its last step
// on the exact or the fast engine, each step's positions watched against
// the safety interval (S of eqn: SafetyInterval, or S_tau of eqn:
// DelaySafetyInterval for asynchronous or delayed runs), the selected steps
// written to the trajectory outputs, and a summary on stderr (the
// scenario, the interval and whether every normal agent stayed inside it,
// the final spread and speeds, the outcome). docs/fast-engine.md describes
// the run loop and its outputs.
#ifndef DPMSR_SIMULATION_SIMULATION_H_
#define DPMSR_SIMULATION_SIMULATION_H_

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "model/rational.h"
#include "model/resource_limits.h"
#include "model/scenario.h"
#include "trajectory/csv_writer.h"
#include "trajectory/hdf5_writer.h"
#include "trajectory/selection.h"

namespace dpmsr {

// The trajectory outputs of a run, opened by the caller before any work
// (so that an unwritable path is refused before a long run); any may be
// absent.
struct SimulationOutputs {
  TrajectorySelection selection;
  std::unique_ptr<CsvWriter> csv;
  std::unique_ptr<Hdf5TrajectoryWriter> hdf5;
  // The trajectory in memory, when both are non-empty: the positions and
  // velocities of the selection, the w-th written step's a-th selected agent
  // at [w * selection.agents.size() + a], each of NumWrittenSteps() *
  // agents.size() entries, owned by the caller (the Python module's NumPy
  // arrays); the exact engine's rationals rounded to nearest.
  std::span<double> x, v;
  // The exact engine's values exactly, in the same order, when set (the
  // fast engine leaves them empty).
  std::vector<Rational>* exact_x = nullptr;
  std::vector<Rational>* exact_v = nullptr;
};

// The scenario's JSON text as read and where it came from: the HDF5
// output records the scenario as run from it.
struct ScenarioSource {
  std::string text;
  std::string name;
};

struct SimulationOptions {
  EngineKind engine = EngineKind::kExact;
  // Significant digits of the CSV values (1..kMaxDecimalDigits), else the
  // exact fractions (exact engine) or shortest round-trip doubles (fast).
  std::optional<int> decimal;
  // Check the lemmas' matrix forms at every step; the exact engine only.
  bool verify_matrices = false;
  // Print the run loop's wall time and rates.
  bool timing = false;
  // Redraw a progress line on stderr (steps done, rate, ETA) about once a
  // second.
  bool progress = false;
  // Print the summary (and the notes and the timing line) on stderr.
  bool report = true;
};

// What a run showed, exact: the safety interval (S, or S_tau for
// asynchronous or delayed runs), whether every normal agent stayed inside it
// (else the first exit), and the normal agents' final state.
struct SimulationSummary {
  bool asynchronous = false;
  // Adaptive malicious strategies ran on the exact engine and were frozen
  // into positions before the chosen engine ran.
  bool frozen = false;
  Rational safe_lo, safe_hi;
  bool inside = true;
  // When !inside: the first step and 0-based agent found outside.
  int64_t first_exit_k = -1;
  int first_exit_agent = -1;
  // The normal agents' positions x-hat at the last step and at k = 0.
  Rational final_lo, final_hi, initial_lo, initial_hi;
  // Their largest |v| at the last step.
  Rational max_speed;
  // The run loop's wall time, as --timing prints it: steps, checks and
  // outputs from k = 0 to the outputs' last byte.
  double loop_seconds = 0;
  Rational final_spread() const { return final_hi - final_lo; }
  Rational initial_spread() const { return initial_hi - initial_lo; }
  // The final spread at most 1/1000 of the initial one (0 when that is 0):
  // what the run shows, not a proof of the limit.
  bool agreed() const;
};

// Throws InputError ("agents", or "tau" for a delayed run) when the exact
// engine's run of `scenario` would not fit in memory (model/resource_limits.h),
// for the runs that take the exact engine: `engine` exact, or adaptive
// malicious strategies (which run on it first). Call after Validate.
void RequireSimulationMemory(const Scenario& scenario, EngineKind engine);

// Runs `scenario`, which Validate accepted and whose memory was checked,
// from `source`, into `outputs`, prints the summary on stderr (unless
// !options.report) and returns it. A
// scenario with adaptive malicious strategies runs on the exact engine
// first, and the chosen engine reruns the attack frozen into positions. On
// SIGINT or SIGTERM the run stops at the next step boundary, keeps each
// output as PATH.incomplete (the CSV ending with a comment line, the HDF5
// file cut to the written steps with an `incomplete` attribute) and throws
// Interrupted saying where it stopped and what it kept. A failed write
// throws as the writers do (trajectory/csv_writer.h, hdf5_writer.h).
SimulationSummary Simulate(Scenario scenario, const ScenarioSource& source,
                           const SimulationOptions& options, SimulationOutputs& outputs);

}  // namespace dpmsr

#endif  // DPMSR_SIMULATION_SIMULATION_H_
