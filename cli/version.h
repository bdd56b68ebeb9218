// The version of dpmsr and the git revision the binary was built from
// (`dpmsr --version`), recorded at build time by cli/version.cmake.
#ifndef DPMSR_CLI_VERSION_H_
#define DPMSR_CLI_VERSION_H_

namespace dpmsr {

extern const char kVersion[];   // the project version, e.g. "0.1.0"
extern const char kRevision[];  // `git describe --always --dirty`, or "unknown"

}  // namespace dpmsr

#endif  // DPMSR_CLI_VERSION_H_
