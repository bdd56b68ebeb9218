# Trajectory tests: directed rounding and exact double checks, the
# selection of steps and agents, the CSV writer, the writer of a build
# without HDF5, and `dpmsr simulate`'s outputs through the built binary
# (HDF5 read back with the C API when this build has HDF5).
dpmsr_add_test(NAME trajectory_exact_doubles_test SOURCES exact_doubles_test.cc
               LABEL unit LIBS dpmsr::trajectory)
dpmsr_add_test(NAME trajectory_selection_test SOURCES selection_test.cc
               LABEL unit LIBS dpmsr::trajectory)
dpmsr_add_test(NAME trajectory_csv_writer_test SOURCES csv_writer_test.cc
               LABEL unit LIBS dpmsr::trajectory)
# Compiles the writer of a build without HDF5 itself: its definitions of
# OpenHdf5Trajectory and Hdf5Available come before the library's, so the
# library's HDF5 writer (in an HDF5 build) is not linked in.
dpmsr_add_test(NAME trajectory_hdf5_absent_test
               SOURCES hdf5_absent_test.cc ${PROJECT_SOURCE_DIR}/trajectory/hdf5_absent.cc
               LABEL unit LIBS dpmsr::trajectory)
dpmsr_add_test(NAME simulate_output_test SOURCES simulate_output_test.cc
               LABEL unit LIBS dpmsr::trajectory dpmsr::optimized dpmsr::reference dpmsr::test_support
                    fmt::fmt
                    $<$<BOOL:${DPMSR_HAVE_HDF5}>:HDF5::HDF5>)
target_compile_definitions(simulate_output_test PRIVATE DPMSR_BINARY="$<TARGET_FILE:dpmsr>"
                           DPMSR_TEST_HAVE_HDF5=$<BOOL:${DPMSR_HAVE_HDF5}>)
add_dependencies(simulate_output_test dpmsr)
