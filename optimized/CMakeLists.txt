# The double engine (optimized/fast_engine.h), its trimming kernel
# (optimized/trimming_kernel.h, header only) and its forward error bound
# (optimized/forward_error.h). It knows only the model: the comparison with
# the exact engine is crosscheck/.
find_package(OpenMP REQUIRED COMPONENTS CXX)
dpmsr_add_library(NAME optimized LAYER engines
  SOURCES fast_engine.cc forward_error.cc naive_engine.cc
  PUBLIC dpmsr::model PRIVATE OpenMP::OpenMP_CXX)
