// The scenario reader (model/scenario_json.h) and Validate: every input is
// accepted or refused with an InputError naming its field; an accepted
// scenario's JSON (ToJson) parses back to a scenario with the same JSON.
// Limits: at most 300 agents, listed or generated, so that no input makes
// the reader allocate more than a few megabytes.
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "model/scenario_json.h"
#include "model/validation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using dpmsr::fuzz::AcceptedOrRefused;
  using dpmsr::fuzz::Check;
  const dpmsr::ScenarioLimits limits{.max_agents = 300};
  const std::optional<dpmsr::Scenario> scenario = AcceptedOrRefused([&] {
    dpmsr::Scenario s = dpmsr::ParseScenario(dpmsr::fuzz::Text(data, size), "fuzz.json", limits);
    dpmsr::Validate(s);
    return s;
  });
  if (!scenario) return 0;
  const std::string json = dpmsr::ToJson(*scenario);
  const std::optional<dpmsr::Scenario> again =
      AcceptedOrRefused([&] { return dpmsr::ParseScenario(json, "ToJson", limits); });
  Check(again.has_value(), "ToJson wrote a scenario the reader refuses: " + json);
  Check(dpmsr::ToJson(*again) == json, "the scenario changed through ToJson: " + json);
  return 0;
}
