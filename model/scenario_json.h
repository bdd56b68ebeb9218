// The JSON scenario format (docs/scenario-format.md): reading and writing.
// Numbers may be JSON numbers or strings and are read exactly from their
// text; duplicate keys and unknown keys are errors. What the engines rely on
// beyond the structure is checked by Validate (model/validation.h).
#ifndef DPMSR_MODEL_SCENARIO_JSON_H_
#define DPMSR_MODEL_SCENARIO_JSON_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "model/input_error.h"
#include "model/scenario.h"

namespace dpmsr {

// The most agents a scenario file may hold.
inline constexpr int64_t kMaxScenarioAgents = 100'000'000;

// Reads the structure of a scenario: JSON syntax, known keys, value types,
// exact numbers, the graph (unknown agents, self-loops, duplicate edges).
// A missing "steps" leaves steps = kStepsNotGiven for the caller to supply. Throws
// InputError naming the field (`source` prefixes JSON syntax errors).
// Does not check cross-field conditions: call Validate
// (model/validation.h) for those.
//
// `limits` bounds what a file may make the reader allocate: the number of
// agents, listed or generated (a generated graph is further bounded by the
// machine's memory, model/graph_generator.h). Beyond it: InputError naming
// "agents" or "graph.agents".
struct ScenarioLimits {
  int64_t max_agents = kMaxScenarioAgents;
};
Scenario ParseScenario(std::string_view text, std::string_view source,
                       const ScenarioLimits& limits = {});

// Reads a file ("-" is standard input) and parses it. Throws InputError
// when the file cannot be read.
Scenario LoadScenarioFile(const std::string& path);

// The scenario in the JSON format, numbers as exact strings, 1-based agents.
// ParseScenario(ToJson(s)) reproduces s.
std::string ToJson(const Scenario& scenario);

}  // namespace dpmsr

#endif  // DPMSR_MODEL_SCENARIO_JSON_H_
