# The verification library on graphs of known class, and `dpmsr verify`
# end to end through the built binary (sharding, summaries, bad input, one
# shard of a whole family against its recorded counts).
dpmsr_add_test(NAME verify_test SOURCES verify_test.cc LABEL unit
               LIBS dpmsr::verification dpmsr::adversaries dpmsr::reference dpmsr::robustness
                    dpmsr::test_support)
dpmsr_add_test(NAME certified_test SOURCES certified_test.cc LABEL unit
               LIBS dpmsr::verification dpmsr::adversaries dpmsr::reference dpmsr::robustness dpmsr::model)
dpmsr_add_test(NAME verify_cli_test SOURCES verify_cli_test.cc LABEL unit full
               LIBS dpmsr::robustness dpmsr::test_support nlohmann_json::nlohmann_json fmt::fmt
               ARGS --gtest_filter=-VerifyFamilyTest.*)
# One shard of the 5-agent digraphs against the counts of the recorded runs.
dpmsr_add_test_run(NAME verify_family_shard BINARY verify_cli_test LABEL unit full
                   ARGS --gtest_filter=VerifyFamilyTest.* TIMEOUT 900)
target_compile_definitions(verify_cli_test PRIVATE DPMSR_BINARY="$<TARGET_FILE:dpmsr>"
                           DPMSR_GENG4="${CMAKE_CURRENT_SOURCE_DIR}/geng4.g6"
                           DPMSR_DIGRAPHS5="${CMAKE_CURRENT_SOURCE_DIR}/digraphs5.d6"
                           DPMSR_DIGRAPHS5_COUNTS="${CMAKE_CURRENT_SOURCE_DIR}/digraphs5-shard0of64.json")
add_dependencies(verify_cli_test dpmsr)
