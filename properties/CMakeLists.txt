# RapidCheck property suites (ctest label property). Budgets are seeded and
# fixed for CI; RC_PARAMS in the environment overrides them (README).
dpmsr_add_library(NAME generators LAYER testing
  SOURCES attack_generators.cc generators.cc
  PUBLIC dpmsr::model rapidcheck PRIVATE dpmsr::robustness)

# 1000 synchronous + 1000 asynchronous scenarios in CI.
dpmsr_add_test(NAME matrix_forms_property SOURCES matrix_forms_property.cc LABEL property
               LIBS dpmsr::reference dpmsr::generators
               RC_PARAMS "seed=20261212 max_success=1000")

# The safety half of Theorems NecSufSynch and DelaySuf.
dpmsr_add_test(NAME safety_property SOURCES safety_property.cc LABEL property
               LIBS dpmsr::reference dpmsr::generators
               RC_PARAMS "seed=20261212 max_success=1000")

add_subdirectory(robustness)
add_subdirectory(optimized)
add_subdirectory(adversaries)
