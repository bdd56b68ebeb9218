# dpmsr_add_test(NAME <name> SOURCES <files...> LABEL <labels...>
#                [LIBS <targets...>] [RC_PARAMS <params>] [ARGS <args...>]
#                [TIMEOUT <s>])
#
# The one helper that builds a test binary and registers it with ctest under
# its name (dpmsr_add_test_run registers further runs of the same binary).
# LABEL is unit, property or reproduce, plus `full` for runs that only the
# Release stage makes (the sanitizer preset excludes them). ARGS go to the
# binary (e.g. a --gtest_filter). Property tests run with RC_PARAMS taken
# from the environment when set, else from the given RC_PARAMS, else from
# DPMSR_RC_PARAMS, so a seed printed by a failing run replays with
# RC_PARAMS="seed=..." ctest -R <name>. TIMEOUT (seconds, default 300) is at
# least 3x the run's time on an idle machine under the slowest preset that
# runs it, times DPMSR_TIMEOUT_SCALE (default 1): an enlarged property
# budget needs it raised by the same factor (ctest --timeout does not
# override a test's own TIMEOUT).
set(DPMSR_TIMEOUT_SCALE 1 CACHE STRING
    "Multiplies every test's timeout (for enlarged property budgets)")
if(NOT DPMSR_TIMEOUT_SCALE MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "DPMSR_TIMEOUT_SCALE: need a positive integer, got '${DPMSR_TIMEOUT_SCALE}'")
endif()
function(dpmsr_add_test)
  cmake_parse_arguments(T "" "NAME;RC_PARAMS;TIMEOUT" "SOURCES;LIBS;LABEL;ARGS" ${ARGN})
  dpmsr_add_executable(NAME ${T_NAME} SOURCES ${T_SOURCES}
                       LIBS ${T_LIBS} GTest::gtest GTest::gtest_main)
  if("property" IN_LIST T_LABEL)
    target_link_libraries(${T_NAME} PRIVATE rapidcheck rapidcheck_gtest)
  endif()
  dpmsr_add_test_run(NAME ${T_NAME} BINARY ${T_NAME} LABEL ${T_LABEL} ARGS ${T_ARGS}
                     RC_PARAMS "${T_RC_PARAMS}" TIMEOUT "${T_TIMEOUT}")
endfunction()

# dpmsr_add_test_run(NAME <ctest name> BINARY <target> LABEL <labels...>
#                    [ARGS <args...>] [RC_PARAMS <params>] [TIMEOUT <s>])
function(dpmsr_add_test_run)
  cmake_parse_arguments(T "" "NAME;BINARY;RC_PARAMS;TIMEOUT" "LABEL;ARGS" ${ARGN})
  if("property" IN_LIST T_LABEL)
    if(NOT T_RC_PARAMS)
      set(T_RC_PARAMS "${DPMSR_RC_PARAMS}")
    endif()
    add_test(NAME ${T_NAME}
             COMMAND sh -c "RC_PARAMS=\"\${RC_PARAMS:-${T_RC_PARAMS}}\" exec \"$0\" \"$@\""
                     $<TARGET_FILE:${T_BINARY}> ${T_ARGS}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  else()
    add_test(NAME ${T_NAME} COMMAND ${T_BINARY} ${T_ARGS}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${DPMSR_TIMEOUT_SCALE}")
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABEL}" TIMEOUT ${T_TIMEOUT})
endfunction()
