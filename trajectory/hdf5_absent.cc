// The HDF5 writer of a build without HDF5 (DPMSR_HDF5=OFF, or AUTO without
// libhdf5-dev): --hdf5 is refused, saying how to get it.
#include "model/input_error.h"
#include "trajectory/hdf5_writer.h"

namespace dpmsr {

bool Hdf5Available() { return false; }

std::unique_ptr<Hdf5TrajectoryWriter> OpenHdf5Trajectory(const std::string&,
                                                         const std::string& option,
                                                         const TrajectorySelection&) {
  throw InputError(option,
                   "this dpmsr was built without HDF5 (install libhdf5-dev and reconfigure)");
}

}  // namespace dpmsr
