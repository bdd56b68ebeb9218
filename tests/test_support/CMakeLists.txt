# Support for tests, properties and benchmarks: a child-process runner, the
# example files, the algorithm variants of the robustness agreement checks,
# the profile checks they share, and the external solvers.
dpmsr_add_library(NAME test_support LAYER testing
  SOURCES child_process.cc examples.cc robustness_checks.cc solvers.cc
  PUBLIC dpmsr::model dpmsr::robustness
  PRIVATE fmt::fmt)
target_compile_definitions(dpmsr_test_support PRIVATE DPMSR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
