# The three engines of the differential check (crosscheck/differential.h) on
# the paper's examples and generated scenarios.
dpmsr_add_test(NAME differential_test SOURCES differential_test.cc LABEL unit
               LIBS dpmsr::optimized dpmsr::crosscheck dpmsr::test_support fmt::fmt)
