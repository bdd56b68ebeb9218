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
