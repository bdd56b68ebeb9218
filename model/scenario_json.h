// The JSON scenario format (docs/scenario-format.md): reading, writing and
// validation. Numbers may be JSON numbers or strings and are read exactly
// from their text; duplicate keys and unknown keys are errors.
#ifndef DPMSR_MODEL_SCENARIO_JSON_H_
#define DPMSR_MODEL_SCENARIO_JSON_H_

#include <string>
#include <string_view>
#include <vector>

#include "model/input_error.h"
#include "model/scenario.h"

namespace dpmsr {

// Reads the structure of a scenario: JSON syntax, known keys, value types,
// exact numbers, the graph (unknown agents, self-loops, duplicate edges).
// A missing "steps" leaves steps = kStepsNotGiven for the caller to supply. Throws
// InputError naming the field (`source` prefixes JSON syntax errors).
// Does not check cross-field conditions: call Validate for those.
Scenario ParseScenario(std::string_view text, std::string_view source);

// Reads a file ("-" is standard input) and parses it. Throws InputError
// when the file cannot be read.
Scenario LoadScenarioFile(const std::string& path);

// Checks everything the engines rely on, throwing InputError naming the
// field: T > 0, alpha > 0, condition `eqn:alpha_T` unless overridden,
// f >= 0, lengths of x0/v0/delta/history, malicious agents and their
// strategies, update schedules, delays <= tau including the effective
// delays of held samples, explicit weights in (0,1) with row sums <= 1,
// edge sets that are subgraphs of the graph, steps >= 0.
void Validate(const Scenario& scenario);

// Warnings that do not stop a run: more malicious agents than the model
// allows (f-total: more than f in all; f-local: more than f among some
// normal agent's in-neighbours), so the theorems make no promise.
std::vector<std::string> ModelWarnings(const Scenario& scenario);

// The scenario in the JSON format, numbers as exact strings, 1-based agents.
// ParseScenario(ToJson(s)) reproduces s.
std::string ToJson(const Scenario& scenario);

}  // namespace dpmsr

#endif  // DPMSR_MODEL_SCENARIO_JSON_H_
