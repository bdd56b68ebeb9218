# Double engine properties: differential agreement with the exact engine,
# and every kernel path bit-identical to the default one.
# 2000 scenarios per property in CI; more on demand with
# RC_PARAMS="max_success=20000".
dpmsr_add_test(NAME fast_engine_differential_property SOURCES differential_property.cc
               LABEL property LIBS dpmsr::crosscheck dpmsr::optimized dpmsr::generators
               RC_PARAMS "seed=20261212 max_success=2000")
