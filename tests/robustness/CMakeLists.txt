# Robustness tests (issue 3).
dpmsr_add_test(NAME robustness_test SOURCES robustness_test.cc
               LABEL unit LIBS dpmsr::robustness)
dpmsr_add_test(NAME robustness_local_search_test
               SOURCES local_search_test.cc
               LABEL unit LIBS dpmsr::robustness)
# Needs nauty-geng and nauty-directg (Debian package nauty) on PATH.
dpmsr_add_test(NAME robustness_nauty_agreement_test
               SOURCES nauty_agreement_test.cc
               LABEL unit LIBS dpmsr::robustness TIMEOUT 900)
dpmsr_add_test(NAME robustness_cli_test SOURCES robustness_cli_test.cc
               LABEL unit LIBS dpmsr_robustness_cli)
dpmsr_add_test(NAME robustness_graph_io_test SOURCES graph_io_test.cc
               LABEL unit LIBS dpmsr::robustness)
# Needs the cbc binary (Debian package coinor-cbc) on PATH.
dpmsr_add_test(NAME robustness_milp_test SOURCES milp_test.cc
               LABEL unit LIBS dpmsr::robustness TIMEOUT 300)
dpmsr_add_test(NAME robustness_paper_claims_test SOURCES paper_claims_test.cc
               LABEL unit LIBS dpmsr::robustness TIMEOUT 300)
# Needs the clasp binary (Debian package clasp) on PATH.
dpmsr_add_test(NAME robustness_opb_test SOURCES opb_test.cc
               LABEL unit LIBS dpmsr::robustness TIMEOUT 300)
