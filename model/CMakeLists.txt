# The model shared by every engine and analysis: rationals, digraphs,
# scenarios, the scenario format (exact JSON reading, reader, writer,
# validation), generated graphs and values, the project's random source,
# input files, input errors and running out of memory.
dpmsr_add_library(NAME model LAYER model
  SOURCES digraph.cc exact_json.cc graph_generator.cc input_error.cc interrupt.cc
          out_of_memory.cc rational.cc resource_limits.cc
          scenario.cc
          scenario_json_reader.cc scenario_json_writer.cc text_file.cc validation.cc
  PUBLIC fmt::fmt PkgConfig::GMP Boost::headers nlohmann_json::nlohmann_json)
# The invariant checks change inline code (model/debug_check.h): code built
# against the installed headers gets the same setting as the libraries.
if(DPMSR_DCHECKS)
  target_compile_definitions(dpmsr_model INTERFACE $<INSTALL_INTERFACE:DPMSR_DCHECKS=1>)
endif()
