#include "test_support/examples.h"

#include <algorithm>
#include <filesystem>

#include "model/scenario_json.h"

namespace dpmsr::test {

std::vector<std::string> ExampleNames() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(DPMSR_SOURCE_DIR "/examples")) {
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string ExamplePath(const std::string& name) {
  return std::string(DPMSR_SOURCE_DIR) + "/examples/" + name + ".json";
}

Scenario LoadExample(const std::string& name) { return LoadScenarioFile(ExamplePath(name)); }

}  // namespace dpmsr::test
