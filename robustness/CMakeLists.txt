# (r,s)-robustness library (issue 3): exact decision, profile and
# certificates (robustness.h), graph formats (graph_io.h), constructions
# (constructions.h), the Usevitch-Panagou MILP exporter (milp.h), the
# closed-pair pseudo-Boolean exporter (opb.h). The SAT
# algorithm links Debian's static CaDiCaL (libcadical-dev).
find_path(CADICAL_INCLUDE_DIR cadical.hpp REQUIRED)
find_library(CADICAL_LIBRARY cadical REQUIRED)
add_library(dpmsr_robustness
  constructions.cc
  graph_io.cc
  local_search.cc
  milp.cc
  opb.cc
  robustness.cc
  sat_search.cc
)
add_library(dpmsr::robustness ALIAS dpmsr_robustness)
target_include_directories(dpmsr_robustness PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(dpmsr_robustness PRIVATE ${CADICAL_INCLUDE_DIR})
target_link_libraries(dpmsr_robustness PUBLIC dpmsr::model fmt::fmt
                      PRIVATE ${CADICAL_LIBRARY})

# The `dpmsr robustness` and `dpmsr graph` subcommands, linked into the dpmsr binary by cli/.
add_library(dpmsr_robustness_cli ${PROJECT_SOURCE_DIR}/cli/robustness_command.cc
            ${PROJECT_SOURCE_DIR}/cli/graph_command.cc)
target_include_directories(dpmsr_robustness_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dpmsr_robustness_cli PUBLIC dpmsr::robustness CLI11::CLI11
                      nlohmann_json::nlohmann_json fmt::fmt)
