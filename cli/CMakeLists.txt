# The dpmsr command: every subcommand in dpmsr::cli, main.cc alone in the
# executable. The examples are compiled in by the claims library
# (claims/embed_data.cmake); the version and git revision come from
# cli/version.cmake at build time.
# Rewritten at every build (only if the revision changed), so that
# `dpmsr --version` names the commit the binary was built from.
set(DPMSR_VERSION_CC ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
add_custom_target(dpmsr_version_file
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${DPMSR_VERSION_CC}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${DPMSR_VERSION_CC}
  COMMENT "Recording the git revision")

dpmsr_add_library(NAME cli LAYER cli
  SOURCES attack_command.cc graph_command.cc graph_input.cc options.cc robustness_command.cc
          run_dpmsr.cc simulate_command.cc
          reproduce_command.cc verify_command.cc ${DPMSR_VERSION_CC}
  PUBLIC CLI11::CLI11
  PRIVATE dpmsr::claims dpmsr::distributed dpmsr::adversaries dpmsr::verification dpmsr::simulation dpmsr::reference
          dpmsr::robustness dpmsr::trajectory
          nlohmann_json::nlohmann_json
          fmt::fmt)
add_dependencies(dpmsr_cli dpmsr_version_file)

dpmsr_add_executable(NAME dpmsr SOURCES main.cc LIBS dpmsr::cli dpmsr::distributed dpmsr::model
                     INSTALL)
