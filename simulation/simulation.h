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
#include <string>

#include "model/resource_limits.h"
#include "model/scenario.h"
#include "trajectory/csv_writer.h"
#include "trajectory/hdf5_writer.h"
#include "trajectory/selection.h"

namespace dpmsr {

// The trajectory outputs of a run, opened by the caller before any work
// (so that an unwritable path is refused before a long run); either may
// be absent.
struct SimulationOutputs {
  TrajectorySelection selection;
  std::unique_ptr<CsvWriter> csv;
  std::unique_ptr<Hdf5TrajectoryWriter> hdf5;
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
};

// Runs `scenario`, which Validate accepted and whose memory was checked,
// from `source`, into `outputs`, and prints the summary on stderr. A
// scenario with adaptive malicious strategies runs on the exact engine
// first, and the chosen engine reruns the attack frozen into positions. On
// SIGINT or SIGTERM the run stops at the next step boundary, keeps each
// output as PATH.incomplete (the CSV ending with a comment line, the HDF5
// file cut to the written steps with an `incomplete` attribute) and throws
// Interrupted saying where it stopped and what it kept. A failed write
// throws as the writers do (trajectory/csv_writer.h, hdf5_writer.h).
void Simulate(Scenario scenario, const ScenarioSource& source, const SimulationOptions& options,
              SimulationOutputs& outputs);

}  // namespace dpmsr

#endif  // DPMSR_SIMULATION_SIMULATION_H_
