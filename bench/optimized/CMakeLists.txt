# Optimised engine benchmarks (issue 4): throughput against n, the roofline
# kernel, the naive baseline and the exact engine in one binary; a peak
# memory probe. Results: docs/benchmarks-optimized.md.
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_executable(fast_engine_bench fast_engine_bench.cc)
target_link_libraries(fast_engine_bench PRIVATE dpmsr::optimized dpmsr::reference benchmark::benchmark
                      OpenMP::OpenMP_CXX)
add_executable(fast_engine_memory fast_engine_memory.cc)
target_link_libraries(fast_engine_memory PRIVATE dpmsr::optimized)
