// The data compiled into the binary, so that `dpmsr simulate --example NAME`
// and `dpmsr reproduce` run anywhere: the scenarios of examples/, the
// claims registry claims/registry.json and the recorded verification runs
// claims/recorded_runs.json, as their file texts.
#ifndef DPMSR_CLAIMS_EMBEDDED_DATA_H_
#define DPMSR_CLAIMS_EMBEDDED_DATA_H_

#include <string_view>
#include <vector>

namespace dpmsr {

struct EmbeddedExample {
  std::string_view name;  // file name without .json
  std::string_view json;
};

const std::vector<EmbeddedExample>& EmbeddedExamples();

// The text of claims/registry.json.
std::string_view EmbeddedRegistry();

// The text of claims/recorded_runs.json.
std::string_view EmbeddedRecordedRuns();

}  // namespace dpmsr

#endif  // DPMSR_CLAIMS_EMBEDDED_DATA_H_
