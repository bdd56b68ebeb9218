# The claims library: the registry against its checks and the paper, the
# small-graph families against their known counts, and the checks of the
# paper's example and robustness claims against the numbers the paper
# prints or hand calculation gives (the theorem checks over graph families
# run in the reproduce test, tests/reproduce).
set(DPMSR_PAPER_TEX ${PROJECT_SOURCE_DIR}/../shared/paper/dibaji-ishii-2017-resilient-consensus-second-order.tex
    CACHE FILEPATH "The paper's LaTeX source, for the registry's label check (absent: not checked)")
dpmsr_add_test(NAME claims_test SOURCES registry_test.cc simulation_claims_test.cc
               robustness_claims_test.cc recorded_runs_test.cc LABEL unit
               LIBS dpmsr::claims dpmsr::verification dpmsr::robustness dpmsr::test_support)
if(EXISTS ${DPMSR_PAPER_TEX})
  target_compile_definitions(claims_test PRIVATE DPMSR_PAPER_TEX="${DPMSR_PAPER_TEX}")
endif()
# claims/recorded_runs.json against the committed outputs it names (counts,
# violations, SHA-256), with a control record that must fail. Measured: 7 s.
add_test(NAME recorded_outputs_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/recorded_outputs_test.py
                 ${PROJECT_SOURCE_DIR}/claims/recorded_runs.json
                 ${PROJECT_SOURCE_DIR}/docs/evidence/verification)
set_tests_properties(recorded_outputs_test PROPERTIES LABELS unit TIMEOUT 60)
