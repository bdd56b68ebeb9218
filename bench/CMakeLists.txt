# Google Benchmark binaries; results go to bench/results/ and docs/benchmarks.md.
add_subdirectory(robustness)
add_subdirectory(optimized)
