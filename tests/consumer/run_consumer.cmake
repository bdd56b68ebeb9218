# The ctest test package_consumer (cmake -P): installs the build BUILD_DIR
# into the fresh prefix WORK_DIR/prefix (`cmake --install`), checks that
# the installed dpmsr binary runs and reports VERSION, then configures,
# builds and runs the consumer project CONSUMER_DIR (tests/consumer/)
# against that prefix alone with the compiler CXX_COMPILER (and LAUNCHER,
# when given). Fails, naming the stage, when any of them does.
foreach(var BUILD_DIR WORK_DIR CONSUMER_DIR CXX_COMPILER VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()

# run(STAGE COMMAND...): runs the command, failing the test with its output.
function(run stage)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "package_consumer: ${stage} failed (${status}):\n${out}\n${err}")
  endif()
  set(stage_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

run("the installed dpmsr --version" ${prefix}/bin/dpmsr --version)
if(NOT stage_output MATCHES "^dpmsr ${VERSION}[ \n]")
  message(FATAL_ERROR "package_consumer: the installed dpmsr --version printed "
                      "'${stage_output}', expected 'dpmsr ${VERSION} ...'")
endif()

set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
# Only the prefix: no package registry, so that nothing but the installed
# tree can satisfy find_package(dpmsr).
run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run("building the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build --parallel 2)
run("running the consumer" ${WORK_DIR}/build/consumer)
message(STATUS "${stage_output}")
