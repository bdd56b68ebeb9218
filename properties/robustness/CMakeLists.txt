# Robustness properties: Lemma `lemma:robust graphs` and the agreement of
# every exact algorithm with the exhaustive profile.
dpmsr_add_test(NAME robustness_properties SOURCES robustness_properties.cc
               LABEL property LIBS dpmsr::robustness dpmsr::test_support)
