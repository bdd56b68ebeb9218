# The mutation harness (label mutation). mutation_subset: the mutants of
# mutants.json marked ci, each patched into its own copy of the tree and
# built under <build>/mutants/, run against its ci_tests; fails when one
# survives or when any mutant's patch no longer applies. Measured on the
# 2-core machine at load average 15 from other builds (2026-12-23): 502 s
# and 155 s of CPU from empty trees, 14 s (2 s of CPU) when up to date.
add_test(NAME mutation_subset
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_mutants.py --ci
                 --no-baseline --jobs 2 --build-root ${PROJECT_BINARY_DIR}/mutants)
set_tests_properties(mutation_subset PROPERTIES LABELS mutation TIMEOUT 1200)

# Every mutant's patch applies to the current sources (no build; 0.2 s of CPU).
add_test(NAME mutation_patches_apply
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_mutants.py --check)
set_tests_properties(mutation_patches_apply PROPERTIES LABELS mutation TIMEOUT 60)

# The harness refuses a stale patch: a refactored line, a hunk matching
# twice, a removed file, a patch no mutant names (a temporary copy; 1 s of CPU).
add_test(NAME mutation_stale_patch_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stale_patch_test.py)
set_tests_properties(mutation_stale_patch_test PROPERTIES LABELS mutation TIMEOUT 60)
