# The claims layer (docs/reproduction.md): the registry of every checkable
# claim of the paper (registry.json) and the recorded verification runs the
# theorem claims cite (recorded_runs.json), compiled in with the examples by
# embed_data.cmake; the check of each claim written once (checks.h) on the
# engines, the robustness library, the adversaries, the symbolic proofs and
# the verification; the figures (gnuplot) and the report of `dpmsr reproduce`.
set(DPMSR_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cc)
file(GLOB DPMSR_EXAMPLE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.json)
add_custom_command(
  OUTPUT ${DPMSR_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
          -DREGISTRY=${CMAKE_CURRENT_SOURCE_DIR}/registry.json
          -DRECORDED=${CMAKE_CURRENT_SOURCE_DIR}/recorded_runs.json
          -DOUTPUT=${DPMSR_EMBEDDED} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_data.cmake
  DEPENDS ${DPMSR_EXAMPLE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/registry.json
          ${CMAKE_CURRENT_SOURCE_DIR}/recorded_runs.json
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_data.cmake
  COMMENT "Embedding examples/*.json, claims/registry.json and claims/recorded_runs.json")

dpmsr_add_library(NAME claims LAYER claims
  SOURCES checks.cc example_graph_claims.cc figures.cc matrix_claims.cc proposition_claims.cc
          recorded_runs.cc registry.cc report.cc robustness_claims.cc robustness_decisions.cc
          simulation_claims.cc small_graphs.cc theorem_claims.cc ${DPMSR_EMBEDDED}
  PUBLIC dpmsr::model
  PRIVATE dpmsr::verification dpmsr::adversaries dpmsr::proofs dpmsr::reference dpmsr::robustness
          nlohmann_json::nlohmann_json fmt::fmt)
