# Optimised double engine (issue 4): optimized/fast_engine.h, and the forward
# error bound that the differential properties check it against.
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_library(dpmsr_optimized
  fast_engine.cc
  forward_error.cc
  differential.cc
)
add_library(dpmsr::optimized ALIAS dpmsr_optimized)
# dpmsr::reference only for the differential check against the exact engine.
target_link_libraries(dpmsr_optimized PUBLIC dpmsr::model PRIVATE dpmsr::reference OpenMP::OpenMP_CXX)
