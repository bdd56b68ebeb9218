# The model shared by every engine and analysis: rationals, digraphs,
# scenarios, the scenario format (reader, writer, validation), generated
# graphs and values, the project's random source, input errors.
dpmsr_add_library(NAME model LAYER model
  SOURCES digraph.cc graph_generator.cc rational.cc scenario.cc scenario_json.cc validation.cc
  PUBLIC fmt::fmt PkgConfig::GMP Boost::headers nlohmann_json::nlohmann_json)
