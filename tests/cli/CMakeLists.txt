# Runs the built dpmsr binary on bad inputs (non-zero exit, a message naming
# the field) and checks the CSV trajectory format of `dpmsr simulate`.
add_test(NAME cli_test
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:dpmsr>
                 ${PROJECT_SOURCE_DIR}/examples
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_test PROPERTIES LABELS unit TIMEOUT 300)

# Fault injection: every output of every command sent to /dev/full or
# under a 0-byte file-size limit must fail with "error: PATH: REASON",
# no success message and no file left (label faults: the release stage,
# which runs every label, runs it). Measured: 2.7 s in Release on the
# 2-core machine (9 s while it compiled).
add_test(NAME faults_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/faults_test.py
                 $<TARGET_FILE:dpmsr> ${PROJECT_SOURCE_DIR}/examples
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(faults_test PROPERTIES LABELS faults TIMEOUT 120)

# Interrupts: SIGINT and SIGTERM sent at seeded random moments to long
# simulate (both engines, --csv and --hdf5), attack, verify and reproduce
# runs must exit 128 + the signal saying where they stopped, leave no
# target file (only PATH.incomplete, marked) and rerun complete. The seed is printed;
# replay with it as the third argument. Measured: 70 s in Release on the
# 2-core machine while other builds ran.
add_test(NAME interrupts_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/interrupts_test.py
                 $<TARGET_FILE:dpmsr> ${PROJECT_SOURCE_DIR}/tests/verification/digraphs5.d6
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(interrupts_test PROPERTIES LABELS faults TIMEOUT 300)

# Deep and huge inputs and out of memory: values nested 10^6 deep, 100 MB
# tokens and an address-space limit (simulate, attack, verify, graph) must
# each end with one short line "error: ..." and exit status 2, never a
# crash (label faults). Measured:
# 103 s in Release on the 2-core machine while others compiled; it writes
# files of up to 100 MB to the temporary folder.
add_test(NAME huge_inputs_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/huge_inputs_test.py
                 $<TARGET_FILE:dpmsr>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(huge_inputs_test PROPERTIES LABELS faults TIMEOUT 600)

# The upper bounds of the numeric inputs: each bad value refused within a
# second under a 1 GiB address-space limit, before anything is allocated
# (label faults, with the other fault injection).
add_test(NAME limits_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/limits_test.py
                 $<TARGET_FILE:dpmsr>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(limits_test PROPERTIES LABELS faults TIMEOUT 120)

# A profile search of minutes sent SIGINT or SIGTERM: it ends within 2 s
# with the bounds proven so far as an undecided answer (text, --json, a
# stream), exit 128 + the signal; --progress shows the bounds (label faults).
add_test(NAME robustness_interrupt_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/robustness_interrupt_test.py
                 $<TARGET_FILE:dpmsr>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(robustness_interrupt_test PROPERTIES LABELS faults TIMEOUT 180)
