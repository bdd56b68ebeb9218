# The mutation harness (label mutation). mutation_subset: the mutants of
# mutants.json marked ci, each patched into its own copy of the tree and
# built under <build>/mutants/, run against its ci_tests; fails when one
# survives or when any mutant's patch no longer applies. Measured on the
# idle 2-core machine: 86 s from empty trees, 2 s when they are up to date.
add_test(NAME mutation_subset
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_mutants.py --ci
                 --no-baseline --jobs 2 --build-root ${PROJECT_BINARY_DIR}/mutants)
set_tests_properties(mutation_subset PROPERTIES LABELS mutation TIMEOUT 1200)

# Every mutant's patch applies to the current sources (no build; 1 s).
add_test(NAME mutation_patches_apply
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_mutants.py --check)
set_tests_properties(mutation_patches_apply PROPERTIES LABELS mutation TIMEOUT 60)

# The harness refuses a stale patch: a refactored line, a hunk matching
# twice, a removed file, a patch no mutant names (a temporary copy; 2 s).
add_test(NAME mutation_stale_patch_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stale_patch_test.py)
set_tests_properties(mutation_stale_patch_test PROPERTIES LABELS mutation TIMEOUT 60)
