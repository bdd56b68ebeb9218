# The exact engine against the Python fractions model
# (bench/python_fractions_model.py), results in docs/benchmarks.md.
dpmsr_add_executable(NAME exact_engine_bench SOURCES exact_engine_bench.cc
                     LIBS dpmsr::reference dpmsr::test_support benchmark::benchmark)
target_compile_definitions(exact_engine_bench PRIVATE DPMSR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
