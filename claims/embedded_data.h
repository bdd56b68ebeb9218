// The scenarios of examples/ compiled into the binary, so that
// `dpmsr simulate --example NAME` runs the paper's examples anywhere.
#ifndef DPMSR_CLI_EMBEDDED_EXAMPLES_H_
#define DPMSR_CLI_EMBEDDED_EXAMPLES_H_

#include <string_view>
#include <vector>

namespace dpmsr {

struct EmbeddedExample {
  std::string_view name;  // file name without .json
  std::string_view json;
};

const std::vector<EmbeddedExample>& EmbeddedExamples();

}  // namespace dpmsr

#endif  // DPMSR_CLI_EMBEDDED_EXAMPLES_H_
