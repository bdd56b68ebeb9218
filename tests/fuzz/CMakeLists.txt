# Fuzz targets for every input reader (docs/fuzzing.md).
#
# Each target targets/<name>_fuzz.cc defines LLVMFuzzerTestOneInput. In every
# build it is linked with replay_main.cc into fuzz_<name>_replay, and ctest
# fuzz_replay_<name> (label unit) runs it over the committed corpus
# corpus/<name>/ and the inputs of every finding, regressions/<name>/, so
# that they stay tests in every preset. With DPMSR_FUZZ (clang, the fuzz and
# asan-ubsan presets) it is also linked with libFuzzer into fuzz_<name>, and
# ctest fuzz_<name> (label fuzz) runs it for DPMSR_FUZZ_SECONDS through
# run_fuzz.py, the script of long runs.
set(DPMSR_FUZZ_TARGETS scenario graph number solver_answer cli)
set(DPMSR_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest (label fuzz)")

set(fuzz_libs_scenario dpmsr::model)
set(fuzz_libs_graph dpmsr::robustness dpmsr::model)
set(fuzz_libs_number dpmsr::model)
set(fuzz_libs_solver_answer dpmsr::robustness dpmsr::model)
set(fuzz_libs_cli dpmsr::cli dpmsr::claims dpmsr::model)

foreach(name ${DPMSR_FUZZ_TARGETS})
  set(source targets/${name}_fuzz.cc)
  dpmsr_add_executable(NAME fuzz_${name}_replay SOURCES ${source} replay_main.cc
                       LIBS ${fuzz_libs_${name}})
  target_include_directories(fuzz_${name}_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set(inputs "")
  foreach(folder seeds corpus regressions)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/${name})
    endif()
  endforeach()
  dpmsr_add_test_run(NAME fuzz_replay_${name} BINARY fuzz_${name}_replay LABEL unit
                     ARGS ${inputs} TIMEOUT 120)
  if(DPMSR_FUZZ)
    dpmsr_add_executable(NAME fuzz_${name} SOURCES ${source} LIBS ${fuzz_libs_${name}})
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    # The budget plus startup, corpus loading and the run's summary, three
    # times over.
    math(EXPR timeout "3 * (${DPMSR_FUZZ_SECONDS} + 30)")
    add_test(NAME fuzz_${name}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.py --ci
                     --build-dir ${PROJECT_BINARY_DIR} --target ${name}
                     --seconds ${DPMSR_FUZZ_SECONDS})
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
  endif()
endforeach()

# The fuzz script's command line (run_fuzz.py): bad input exits 2
# naming the option, in every build (no fuzz build is needed to refuse it).
add_test(NAME fuzz_script_bad_input
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_test.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.py)
set_tests_properties(fuzz_script_bad_input PROPERTIES LABELS unit TIMEOUT 60)
