# The model shared by both engines: rationals, digraphs, scenarios and their
# JSON format, validation.
add_library(dpmsr_model
  digraph.cc
  graph_generator.cc
  rational.cc
  scenario.cc
  scenario_json.cc
)
add_library(dpmsr::model ALIAS dpmsr_model)
target_include_directories(dpmsr_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dpmsr_model PUBLIC fmt::fmt PkgConfig::GMP Boost::headers
                      nlohmann_json::nlohmann_json)
