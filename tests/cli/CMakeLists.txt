# Runs the built dpmsr binary on bad inputs (non-zero exit, a message naming
# the field) and checks the CSV trajectory format of `dpmsr simulate`.
add_test(NAME cli_test
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:dpmsr>
                 ${PROJECT_SOURCE_DIR}/examples
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_test PROPERTIES LABELS unit TIMEOUT 300)
