add_executable(exact_engine_bench exact_engine_bench.cc)
target_link_libraries(exact_engine_bench PRIVATE dpmsr::reference benchmark::benchmark)
target_compile_definitions(exact_engine_bench PRIVATE DPMSR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
