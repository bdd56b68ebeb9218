# Google Benchmark binaries; bench/run_benchmarks.sh runs them and stores
# results under bench/results/; docs/benchmarks.md reports them. The bench
# library exports bench/'s headers (the double engine's bench scenarios).
dpmsr_add_library(NAME bench LAYER testing INTERFACE PUBLIC dpmsr::model)
add_subdirectory(exact)
add_subdirectory(robustness)
add_subdirectory(optimized)
add_subdirectory(verification)
