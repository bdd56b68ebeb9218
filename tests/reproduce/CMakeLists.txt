# `dpmsr reproduce --budget quick` end to end (label reproduce): the report
# is complete, every registry entry has a status, the statuses match the
# committed report of the full budget (docs/reproduction.md), and bad input
# is refused with the option named. Measured: 50 s in Release on the
# 2-core machine; the sanitizer preset leaves it out (label unit only).
add_test(NAME reproduce_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_test.py
                 $<TARGET_FILE:dpmsr> ${PROJECT_SOURCE_DIR}/claims/registry.json
                 ${PROJECT_SOURCE_DIR}/docs/reproduction.md
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
math(EXPR DPMSR_REPRODUCE_TIMEOUT "600 * ${DPMSR_TIMEOUT_SCALE}")
set_tests_properties(reproduce_test PROPERTIES LABELS reproduce TIMEOUT ${DPMSR_REPRODUCE_TIMEOUT}
                     SKIP_RETURN_CODE 77)
