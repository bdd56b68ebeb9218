# Writes OUTPUT, a C++ source defining dpmsr::EmbeddedExamples(): every
# examples/*.json as a raw string, so the binary runs them without files.
file(GLOB files "${EXAMPLES_DIR}/*.json")
list(SORT files)
set(body "")
foreach(f ${files})
  get_filename_component(name ${f} NAME_WE)
  file(READ ${f} text)
  string(APPEND body "      {\"${name}\", R\"dpmsr_json(${text})dpmsr_json\"},\n")
endforeach()
file(WRITE ${OUTPUT}.tmp "// Generated from examples/*.json by cli/embed_examples.cmake.
#include \"cli/embedded_examples.h\"

namespace dpmsr {

const std::vector<EmbeddedExample>& EmbeddedExamples() {
  static const std::vector<EmbeddedExample> examples = {
${body}  };
  return examples;
}

}  // namespace dpmsr
")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
