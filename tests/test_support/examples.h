// The scenario files of examples/ (the ones `dpmsr simulate --example NAME`
// embeds), read from the source tree for tests.
#ifndef DPMSR_TEST_SUPPORT_EXAMPLES_H_
#define DPMSR_TEST_SUPPORT_EXAMPLES_H_

#include <string>
#include <vector>

#include "model/scenario.h"

namespace dpmsr::test {

// The names of examples/*.json without ".json", sorted.
std::vector<std::string> ExampleNames();

// The path of examples/NAME.json in the source tree.
std::string ExamplePath(const std::string& name);

// The parsed example (ParseScenario, not validated). Throws InputError when
// there is no such example.
Scenario LoadExample(const std::string& name);

}  // namespace dpmsr::test

#endif  // DPMSR_TEST_SUPPORT_EXAMPLES_H_
