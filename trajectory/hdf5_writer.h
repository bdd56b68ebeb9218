// The HDF5 trajectory of `dpmsr simulate --hdf5 FILE`, readable by NumPy
// (h5py), MATLAB (h5read) and Julia (HDF5.jl) without custom code:
//
//   /x, /v    double, shape (written steps) x (selected agents), row-major:
//             x[s][a] is the position of agent[a] at step k[s]
//   /k        int64, the written steps (TrajectorySelection)
//   /agent    int32, the selected agents' 1-based numbers
//   attributes of the root group, strings: `scenario` (the scenario JSON
//   as run), `engine` ("exact" or "fast double") and `values` (how the
//   doubles relate to the engine's values); in a file kept incomplete,
//   also `incomplete` (where the run stopped)
//
// Steps are written as they come, in groups of rows of at most about
// kGroupBytes per dataset, so the trajectory is never held in memory. The
// file is written under a temporary name beside its path (OutputFile,
// model/text_file.h) and appears as PATH only when Finish succeeds; a run
// that stops early keeps it as PATH.incomplete with x, v and k cut to the
// steps written, so every row it holds is a written step.
#ifndef DPMSR_TRAJECTORY_HDF5_WRITER_H_
#define DPMSR_TRAJECTORY_HDF5_WRITER_H_

#include <memory>
#include <span>
#include <string>

#include "trajectory/selection.h"

namespace dpmsr {

// The root group's string attributes.
struct Hdf5Attributes {
  std::string scenario;
  std::string engine;
  std::string values;
};

class Hdf5TrajectoryWriter {
 public:
  // The rows buffered per dataset before a write, in bytes (at least one row).
  static constexpr size_t kGroupBytes = size_t{1} << 22;

  virtual ~Hdf5TrajectoryWriter() = default;
  // Writes the root group's attributes; call once, before Finish (the
  // scenario as run may be known only after the file had to be opened).
  virtual void WriteAttributes(const Hdf5Attributes& attributes) = 0;
  // Appends the next written step: x[a], v[a] of the selected agents, in
  // the selection's order (both sized like it). Throws
  // std::invalid_argument for a size mismatch or a step beyond the last.
  virtual void WriteStep(std::span<const double> x, std::span<const double> v) = 0;
  // Writes what is buffered and closes the file. Throws std::runtime_error
  // naming the file when HDF5 fails, std::logic_error unless every step of
  // the selection was written.
  virtual void Finish() = 0;
  // Writes what is buffered, cuts x, v and k to the steps written so far,
  // adds the string attribute `incomplete` = `note` and keeps the file as
  // PATH.incomplete; returns that name. Throws std::runtime_error naming
  // the file when HDF5 fails.
  virtual std::string FinishIncomplete(const std::string& note) = 0;
};

// Whether this build writes HDF5 (DPMSR_HDF5, trajectory/CMakeLists.txt).
bool Hdf5Available();

// Creates the temporary file of `path` with the datasets for `selection`: k and
// agent written, x and v to be filled by WriteStep. Throws InputError(option, ...) when the file
// cannot be created, when `path` is "-" (HDF5 needs a file) or a target that cannot seek (a pipe
// or socket, also as /dev/stdout, refused before it is opened; a terminal), and in a build without
// HDF5: "this dpmsr was built without HDF5 (install libhdf5-dev and reconfigure)".
std::unique_ptr<Hdf5TrajectoryWriter> OpenHdf5Trajectory(const std::string& path,
                                                         const std::string& option,
                                                         const TrajectorySelection& selection);

}  // namespace dpmsr

#endif  // DPMSR_TRAJECTORY_HDF5_WRITER_H_
