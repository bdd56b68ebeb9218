# The dpmsr command. The examples are compiled in (cli/embed_examples.cmake).
set(DPMSR_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cc)
file(GLOB DPMSR_EXAMPLE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.json)
add_custom_command(
  OUTPUT ${DPMSR_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
          -DOUTPUT=${DPMSR_EMBEDDED} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_examples.cmake
  DEPENDS ${DPMSR_EXAMPLE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_examples.cmake
  COMMENT "Embedding examples/*.json")
add_library(dpmsr_examples ${DPMSR_EMBEDDED})
add_library(dpmsr::examples ALIAS dpmsr_examples)
target_include_directories(dpmsr_examples PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(dpmsr main.cc simulate_command.cc)
target_link_libraries(dpmsr PRIVATE dpmsr::reference dpmsr::optimized dpmsr::examples dpmsr_robustness_cli
                      CLI11::CLI11 fmt::fmt)
