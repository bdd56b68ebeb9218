# Robustness properties (issue 3).
dpmsr_add_test(NAME robustness_properties SOURCES robustness_properties.cc
               LABEL property LIBS dpmsr::robustness TIMEOUT 300)
