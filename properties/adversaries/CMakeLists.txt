# The theorems as properties under the omniscient adversaries, one suite
# named after the claims (theorem_properties.cc); the generators of
# decided-robustness graphs and attacks are in properties/attack_generators.h.
# The f-local runs (14-16 agents) cost about 20x the others per case, and
# the agreement runs (hundreds of exact steps each) about 100x, so they have
# budgets of their own.
dpmsr_add_test(NAME theorem_properties SOURCES theorem_properties.cc LABEL property
               LIBS dpmsr::adversaries dpmsr::crosscheck dpmsr::generators
               ARGS --gtest_filter=-FLocalAsynchronous.*:*Agreement*
               RC_PARAMS "seed=20261217 max_success=1000")
dpmsr_add_test_run(NAME theorem_properties_f_local BINARY theorem_properties LABEL property
                   ARGS --gtest_filter=FLocalAsynchronous.*
                   RC_PARAMS "seed=20261217 max_success=200")
dpmsr_add_test_run(NAME theorem_properties_agreement BINARY theorem_properties LABEL property
                   ARGS --gtest_filter=*Agreement*
                   RC_PARAMS "seed=20261217 max_success=50" TIMEOUT 600)
