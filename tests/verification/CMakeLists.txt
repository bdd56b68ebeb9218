# The verification library on graphs of known class, and `dpmsr verify`
# end to end through the built binary (sharding, summaries, bad input).
dpmsr_add_test(NAME verify_test SOURCES verify_test.cc LABEL unit
               LIBS dpmsr::verification dpmsr::reference dpmsr::robustness dpmsr::test_support)
dpmsr_add_test(NAME verify_cli_test SOURCES verify_cli_test.cc LABEL unit full
               LIBS dpmsr::robustness dpmsr::test_support nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(verify_cli_test PRIVATE DPMSR_BINARY="$<TARGET_FILE:dpmsr>"
                           DPMSR_GENG4="${CMAKE_CURRENT_SOURCE_DIR}/geng4.g6")
add_dependencies(verify_cli_test dpmsr)
