# The double engine (optimized/fast_engine.h), its trimming kernel
# (optimized/trimming_kernel.h, header only) and its forward error bound
# (optimized/forward_error.h). It knows only the model: the comparison with
# the exact engine is crosscheck/.
# The vector kernel (trimming_kernel_simd.cc) is compiled for every Highway
# target from the baseline x86-64 up and dispatched at run time
# (kernel_path.h).
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(hwy REQUIRED)
dpmsr_add_library(NAME optimized LAYER engines
  SOURCES fast_engine.cc fast_engine_step.cc forward_error.cc trimming_kernel_simd.cc
          naive_engine.cc
  PUBLIC dpmsr::model PRIVATE OpenMP::OpenMP_CXX hwy::hwy)
# Every kernel path must compute bit-identical states, so no a * b + c may
# become an FMA on a target that has one (GCC's default for C++ is
# -ffp-contract=fast, even under -std=c++20; clang's is "on", within a
# statement): -ffp-contract=off for the engine and both kernels.
target_compile_options(dpmsr_optimized PRIVATE -ffp-contract=off)
