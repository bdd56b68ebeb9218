# Double engine tests: hand-computed steps and trimming, the paper's
# examples against the exact engine, non-finite and huge values.
find_package(OpenMP REQUIRED COMPONENTS CXX)
dpmsr_add_test(NAME fast_engine_test SOURCES fast_engine_test.cc LABEL unit
               LIBS dpmsr::optimized dpmsr::reference dpmsr::crosscheck dpmsr::test_support
                    fmt::fmt OpenMP::OpenMP_CXX)
