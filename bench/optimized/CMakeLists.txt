# Double engine benchmarks: throughput against n, the roofline kernel, the
# naive baseline and the exact engine in one binary; a peak memory probe.
# Results: docs/benchmarks.md.
find_package(OpenMP REQUIRED COMPONENTS CXX)
dpmsr_add_executable(NAME fast_engine_bench SOURCES fast_engine_bench.cc
                     LIBS dpmsr::optimized dpmsr::reference dpmsr::bench
                          benchmark::benchmark OpenMP::OpenMP_CXX)
dpmsr_add_executable(NAME fast_engine_memory SOURCES fast_engine_memory.cc
                     LIBS dpmsr::optimized dpmsr::bench)
