# Each adversary does what it claims (adversaries/), the frozen attack
# replays exactly, and `dpmsr attack` end to end through the built binary.
dpmsr_add_test(NAME adversaries_test SOURCES adversaries_test.cc LABEL unit
               LIBS dpmsr::adversaries dpmsr::test_support fmt::fmt)
target_compile_definitions(adversaries_test PRIVATE DPMSR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dpmsr_add_test(NAME attack_cli_test SOURCES attack_cli_test.cc LABEL unit
               LIBS dpmsr::test_support nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(attack_cli_test PRIVATE DPMSR_BINARY="$<TARGET_FILE:dpmsr>")
add_dependencies(attack_cli_test dpmsr)
