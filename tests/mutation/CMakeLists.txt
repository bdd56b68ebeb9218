# The mutation harness (label mutation). mutation_subset: the mutants of
# mutants.json marked ci, each patched into its own copy of the tree and
# built under <build>/mutants/, run against its ci_tests; fails when one
# survives or when any mutant's patch no longer applies. Measured on the
# idle 2-core machine: 86 s from empty trees, 2 s when they are up to date.
add_test(NAME mutation_subset
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_mutants.py --ci
                 --no-baseline --jobs 2 --build-root ${PROJECT_BINARY_DIR}/mutants)
set_tests_properties(mutation_subset PROPERTIES LABELS mutation TIMEOUT 1200)

