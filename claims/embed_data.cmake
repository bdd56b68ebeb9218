# Writes OUTPUT, a C++ source defining the accessors of claims/embedded_data.h:
# every examples/*.json, the claims registry (claims/registry.json) and the
# recorded verification runs (claims/recorded_runs.json) as raw strings, so
# the binary runs them without files.
file(GLOB files "${EXAMPLES_DIR}/*.json")
list(SORT files)
set(body "")
foreach(f ${files})
  get_filename_component(name ${f} NAME_WE)
  file(READ ${f} text)
  string(APPEND body "      {\"${name}\", R\"dpmsr_json(${text})dpmsr_json\"},\n")
endforeach()
file(READ ${REGISTRY} registry)
file(READ ${RECORDED} recorded)
file(WRITE ${OUTPUT}.tmp "// Generated from examples/*.json, claims/registry.json and claims/recorded_runs.json by
// claims/embed_data.cmake.
#include \"claims/embedded_data.h\"

namespace dpmsr {

const std::vector<EmbeddedExample>& EmbeddedExamples() {
  static const std::vector<EmbeddedExample> examples = {
${body}  };
  return examples;
}

std::string_view EmbeddedRegistry() {
  return R\"dpmsr_json(${registry})dpmsr_json\";
}

std::string_view EmbeddedRecordedRuns() {
  return R\"dpmsr_json(${recorded})dpmsr_json\";
}

}  // namespace dpmsr
")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
