# Double engine tests: hand-computed steps and trimming, the paper's
# examples against the exact engine, non-finite and huge values.
find_package(OpenMP REQUIRED COMPONENTS CXX)
dpmsr_add_test(NAME fast_engine_test SOURCES fast_engine_test.cc LABEL unit
               LIBS dpmsr::optimized dpmsr::reference dpmsr::crosscheck dpmsr::test_support
                    fmt::fmt OpenMP::OpenMP_CXX)
# The kernel paths (scalar and each Highway target): the group kernels
# against the reference rule, exhaustively on small ternary vectors and on
# random doubles; whole trajectories bit-identical across paths.
dpmsr_add_test(NAME trimming_kernel_test SOURCES trimming_kernel_test.cc LABEL unit
               LIBS dpmsr::optimized dpmsr::reference)
dpmsr_add_test(NAME kernel_paths_test SOURCES kernel_paths_test.cc LABEL unit
               LIBS dpmsr::optimized)
