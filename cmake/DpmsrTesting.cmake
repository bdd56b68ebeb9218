# dpmsr_add_test(NAME <name> SOURCES <files...> LABEL <unit|property|reproduce>
#                [LIBS <targets...>] [RC_PARAMS <params>] [TIMEOUT <s>])
#
# The one helper that registers a test binary with ctest. Property tests run
# with RC_PARAMS taken from the environment when set, else from the given
# RC_PARAMS, else from DPMSR_RC_PARAMS, so a seed printed by a failing run
# replays with RC_PARAMS="seed=..." ctest -R <name>.
function(dpmsr_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;RC_PARAMS;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  if(T_LABEL STREQUAL "property")
    target_link_libraries(${T_NAME} PRIVATE rapidcheck rapidcheck_gtest)
    if(NOT T_RC_PARAMS)
      set(T_RC_PARAMS "${DPMSR_RC_PARAMS}")
    endif()
    add_test(NAME ${T_NAME}
             COMMAND sh -c "RC_PARAMS=\"\${RC_PARAMS:-${T_RC_PARAMS}}\" exec \"$0\""
                     $<TARGET_FILE:${T_NAME}>
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  else()
    add_test(NAME ${T_NAME} COMMAND ${T_NAME}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 900)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABEL}" TIMEOUT ${T_TIMEOUT})
endfunction()
