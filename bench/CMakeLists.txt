# Google Benchmark binaries; bench/run_benchmarks.sh runs them and stores
# results under bench/results/; docs/benchmarks.md reports them.
add_subdirectory(exact)
add_subdirectory(robustness)
add_subdirectory(optimized)
