# The claims library: the registry against its checks and the paper, the
# small-graph families against their known counts, and the checks of the
# paper's example and robustness claims against the numbers the paper
# prints or hand calculation gives (the theorem checks over graph families
# run in the reproduce test, tests/reproduce).
set(DPMSR_PAPER_TEX ${PROJECT_SOURCE_DIR}/../shared/paper/dibaji-ishii-2017-resilient-consensus-second-order.tex
    CACHE FILEPATH "The paper's LaTeX source, for the registry's label check (absent: not checked)")
dpmsr_add_test(NAME claims_test SOURCES registry_test.cc simulation_claims_test.cc
               robustness_claims_test.cc LABEL unit
               LIBS dpmsr::claims dpmsr::robustness dpmsr::test_support)
if(EXISTS ${DPMSR_PAPER_TEX})
  target_compile_definitions(claims_test PRIVATE DPMSR_PAPER_TEX="${DPMSR_PAPER_TEX}")
endif()
