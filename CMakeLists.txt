cmake_minimum_required(VERSION 3.25)
project(dpmsr LANGUAGES CXX VERSION 0.1.0)

# Verified reference and property-checking suite for the DP-MSR algorithms
# of Dibaji & Ishii (2017). The libraries, by layer (each links only lower
# layers; cmake/check_layering.py checks it under ctest):
#   model      model/       rationals, digraphs, scenarios, their formats
#   distribution distributed/ work streams over processes (MPI), resumable outputs
#   engines    reference/   exact engine, matrix forms, safety intervals
#              optimized/   double engine
#              robustness/  (r,s)-robustness, graph formats, constructions
#              trajectory/  trajectory outputs (CSV, HDF5), doubles judged exactly
#   analyses   crosscheck/  the exact-versus-double differential check
#              proofs/      symbolic proofs of the matrix lemmas (Z3)
#              adversaries/ omniscient malicious strategies, frozen attacks
#   studies    verification/ the theorems checked over whole graph families
#   claims     claims/      every claim of the paper, its check, the report
#   testing    tests/test_support/, properties/ (generators): for tests and benches
#   cli        cli/         the dpmsr command
# Tests: tests/ (unit; tests/mutation/: the mutation harness, its mutants.json,
# patches/ and run_mutants.py; tests/consumer/: a project built against the
# installed package), properties/ (RapidCheck), tests/fuzz/ (libFuzzer
# targets for every input reader, their corpus and replay); benchmarks:
# bench/; docs/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DPMSR_BUILD_TESTS "Build unit tests and properties" ON)
option(DPMSR_BUILD_PROPERTIES "Build the RapidCheck property suites" ON)
option(DPMSR_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(DPMSR_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(DPMSR_FUZZ "Build the libFuzzer targets (tests/fuzz/; needs clang)" OFF)
option(DPMSR_WERROR "Treat compiler warnings as errors (CI builds)" OFF)
# MPI ranks for verify and stream robustness (distributed/,
# docs/scale-out.md): AUTO builds them when an MPI C library is found.
set(DPMSR_MPI AUTO CACHE STRING "Build the MPI distribution (AUTO, ON or OFF)")
set_property(CACHE DPMSR_MPI PROPERTY STRINGS AUTO ON OFF)
option(DPMSR_DCHECKS "Check internal invariants (DPMSR_DCHECK, model/debug_check.h)" OFF)
# The Python module dpmsr (python/, docs/python.md).
set(DPMSR_PYTHON AUTO CACHE STRING
    "Build the Python module: AUTO (when pybind11 and the Python headers are found), ON or OFF")
set_property(CACHE DPMSR_PYTHON PROPERTY STRINGS AUTO ON OFF)
# The seeded property budget used by ctest; override per run with the
# RC_PARAMS environment variable (see README).
set(DPMSR_RC_PARAMS "seed=20261212 max_success=100" CACHE STRING
    "Default RC_PARAMS for property tests under ctest")

if(DPMSR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer's coverage instrumentation in every library, so that a fuzz
# target is guided through the code it calls; the targets link libFuzzer
# itself (tests/fuzz/CMakeLists.txt).
if(DPMSR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DPMSR_FUZZ needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: "
                        "use the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# Global, not per target: every translation unit must see the same inline
# functions.
if(DPMSR_DCHECKS)
  add_compile_definitions(DPMSR_DCHECKS=1)
endif()

# The project's warnings, linked by every project target (never global
# flags, which would also apply to code the project does not own).
add_library(dpmsr_warnings INTERFACE)
add_library(dpmsr::warnings ALIAS dpmsr_warnings)
target_compile_options(dpmsr_warnings INTERFACE -Wall -Wextra $<$<BOOL:${DPMSR_WERROR}>:-Werror>)
# GCC 12 reports a false -Wrestrict inside std::string (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(dpmsr_warnings INTERFACE -Wno-restrict)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# (FindMPI's C component needs the C language.)
if(DPMSR_MPI STREQUAL "ON")
  enable_language(C)
  find_package(MPI REQUIRED COMPONENTS C)
elseif(DPMSR_MPI STREQUAL "AUTO")
  enable_language(C)
  find_package(MPI COMPONENTS C)
elseif(NOT DPMSR_MPI STREQUAL "OFF")
  message(FATAL_ERROR "DPMSR_MPI must be AUTO, ON or OFF, got '${DPMSR_MPI}'")
endif()
set(DPMSR_HAVE_MPI OFF)
if(NOT DPMSR_MPI STREQUAL "OFF" AND MPI_C_FOUND)
  set(DPMSR_HAVE_MPI ON)
  find_program(DPMSR_MPIEXEC NAMES mpirun mpiexec)
endif()
message(STATUS "dpmsr: MPI distribution ${DPMSR_HAVE_MPI}")

# The find modules of dependencies without a package of their own
# (FindCaDiCaL.cmake, installed with the package too).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(cmake/DpmsrLibrary.cmake)
include(cmake/DpmsrTesting.cmake)

# ctest (before the folders that add tests): the tests, and the fuzz
# targets' replays and CI runs (tests/fuzz/).
enable_testing()

add_subdirectory(model)
add_subdirectory(distributed)
add_subdirectory(reference)
add_subdirectory(optimized)
add_subdirectory(robustness)
add_subdirectory(trajectory)
add_subdirectory(crosscheck)
add_subdirectory(proofs)
add_subdirectory(adversaries)
add_subdirectory(verification)
add_subdirectory(simulation)
add_subdirectory(claims)
add_subdirectory(cli)
add_subdirectory(python)
# The fuzz targets and their replays, in every build (the fuzz preset builds
# them alone, without the tests).
add_subdirectory(tests/fuzz)
if(DPMSR_BUILD_TESTS OR DPMSR_BUILD_BENCHMARKS)
  add_subdirectory(tests/test_support)
endif()
if(DPMSR_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  if(DPMSR_BUILD_PROPERTIES)
    find_package(rapidcheck REQUIRED)
    add_subdirectory(properties)
  endif()
endif()
if(DPMSR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

dpmsr_write_layering_manifest()
# `cmake --install`: the libraries, their headers and the dpmsr binary, and
# the CMake package (find_package(dpmsr); docs/library.md).
dpmsr_install_package()
if(DPMSR_BUILD_TESTS)
  add_test(NAME layering_check
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/check_layering.py
                   ${PROJECT_BINARY_DIR}/layering.json)
  set_tests_properties(layering_check PROPERTIES LABELS unit TIMEOUT 60)
  # Every heading of the documents renders and every link in them resolves
  # (docs/check_links.py).
  add_test(NAME doc_links_check
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/check_links.py
                   ${PROJECT_SOURCE_DIR} README.md docs bench/results)
  set_tests_properties(doc_links_check PROPERTIES LABELS unit TIMEOUT 60)
endif()
