# Robustness benchmarks, results in docs/benchmarks.md; summarize.py and
# plot.sh turn the JSON output into medians and a plot.
dpmsr_add_executable(NAME robustness_bench SOURCES robustness_bench.cc
                     LIBS dpmsr::robustness dpmsr::test_support benchmark::benchmark)
