# The fuzz script's command line (fuzz/run_fuzz.py): bad input exits 2
# naming the option, in every build (no fuzz build is needed to refuse it).
add_test(NAME fuzz_script_bad_input
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_test.py
                 ${PROJECT_SOURCE_DIR}/fuzz/run_fuzz.py)
set_tests_properties(fuzz_script_bad_input PROPERTIES LABELS unit TIMEOUT 60)
