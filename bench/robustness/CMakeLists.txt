# Robustness bench (issue 3): results in docs/benchmarks-robustness.md;
# summarize.py and plot.sh turn the JSON output into medians and a plot.
add_executable(robustness_bench robustness_bench.cc)
target_link_libraries(robustness_bench PRIVATE dpmsr::robustness benchmark::benchmark)
