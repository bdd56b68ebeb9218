# Optimised engine properties (issue 4): differential agreement with the
# exact engine. 2000 scenarios per property in CI (about 5 s); more on demand with
# RC_PARAMS="max_success=20000".
dpmsr_add_test(NAME fast_engine_differential_property SOURCES differential_property.cc LABEL property
               LIBS dpmsr::optimized dpmsr::generators
               RC_PARAMS "seed=20261212 max_success=2000")
