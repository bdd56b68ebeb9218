// The HDF5 writer of a build without HDF5, in every build: this test
// compiles trajectory/hdf5_absent.cc itself (tests/trajectory/CMakeLists.txt),
// so its OpenHdf5Trajectory is the one a build without libhdf5-dev has,
// whatever this build's configuration.
#include <gtest/gtest.h>

#include "model/input_error.h"
#include "trajectory/hdf5_writer.h"

namespace dpmsr {
namespace {

TEST(Hdf5AbsentTest, Hdf5IsRefusedSayingHowToGetIt) {
  EXPECT_FALSE(Hdf5Available());
  TrajectorySelection selection;
  selection.agents = {0};
  try {
    OpenHdf5Trajectory(testing::TempDir() + "x.h5", "--hdf5", selection);
    FAIL() << "a writer without HDF5";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--hdf5");
    EXPECT_EQ(std::string(e.what()),
              "--hdf5: this dpmsr was built without HDF5 (install libhdf5-dev and reconfigure)");
  }
}

}  // namespace
}  // namespace dpmsr
