# Robustness tests: hand-checked profiles, the sufficient conditions, the
# local search, graph formats,
# the exporters against CBC and clasp, the paper's claims, the CLI, and the
# exhaustive agreement on every small graph nauty generates.
dpmsr_add_test(NAME robustness_test SOURCES robustness_test.cc
               LABEL unit LIBS dpmsr::robustness)
dpmsr_add_test(NAME robustness_sufficient_conditions_test SOURCES sufficient_conditions_test.cc
               LABEL unit LIBS dpmsr::robustness)
dpmsr_add_test(NAME robustness_removal_test SOURCES removal_test.cc
               LABEL unit LIBS dpmsr::robustness)
target_compile_definitions(robustness_removal_test PRIVATE
                           DPMSR_DIGRAPHS5="${PROJECT_SOURCE_DIR}/tests/verification/digraphs5.d6")
dpmsr_add_test(NAME robustness_local_search_test SOURCES local_search_test.cc
               LABEL unit LIBS dpmsr::robustness)
# Needs nauty-geng and nauty-directg (Debian package nauty) on PATH. The
# 8-agent graphs run in the Release stage only (label full). Measured alone
# on the 2-core machine: 15 s Release and 92 s under ASan+UBSan for the
# first run, 41 s Release for the 8-agent one.
dpmsr_add_test(NAME robustness_nauty_agreement_test SOURCES nauty_agreement_test.cc
               LABEL unit LIBS dpmsr::robustness dpmsr::test_support
               ARGS --gtest_filter=-NautyAgreement.AllGraphsOn8Agents TIMEOUT 600)
dpmsr_add_test_run(NAME robustness_nauty_agreement_8_test BINARY robustness_nauty_agreement_test
                   LABEL unit full ARGS --gtest_filter=NautyAgreement.AllGraphsOn8Agents
                   TIMEOUT 300)
# Without nauty every case skips (DPMSR_REQUIRE_TOOL, naming the package):
# ctest then reports these two as skipped, not passed.
set_tests_properties(robustness_nauty_agreement_test robustness_nauty_agreement_8_test
                     PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  PASSED  \\] 0 tests")
# Runs the dpmsr binary.
dpmsr_add_test(NAME robustness_cli_test SOURCES robustness_cli_test.cc
               LABEL unit LIBS dpmsr::robustness dpmsr::test_support nlohmann_json::nlohmann_json
                    fmt::fmt)
target_compile_definitions(robustness_cli_test PRIVATE DPMSR_BINARY="$<TARGET_FILE:dpmsr>")
add_dependencies(robustness_cli_test dpmsr)
dpmsr_add_test(NAME robustness_graph_io_test SOURCES graph_io_test.cc
               LABEL unit LIBS dpmsr::robustness)
# Needs the cbc binary (Debian package coinor-cbc) on PATH.
dpmsr_add_test(NAME robustness_milp_test SOURCES milp_test.cc
               LABEL unit LIBS dpmsr::robustness dpmsr::test_support)
# Needs the clasp binary (Debian package clasp) on PATH.
dpmsr_add_test(NAME robustness_opb_test SOURCES opb_test.cc
               LABEL unit LIBS dpmsr::robustness dpmsr::test_support)
