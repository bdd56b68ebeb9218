# The mutation harness's CI subset (label mutation): the mutants of
# tests/mutation/mutants.json marked ci, each built in its own tree under
# <build>/mutants/ and run against its ci_tests; fails when one survives.
# Measured on the idle 2-core machine: 86 s from empty trees, 2 s when
# they are up to date.
add_test(NAME mutation_subset
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_mutants.py --ci
                 --no-baseline --jobs 2 --build-root ${PROJECT_BINARY_DIR}/mutants)
set_tests_properties(mutation_subset PROPERTIES LABELS mutation TIMEOUT 1200)
