// The conditions a scenario must meet before an engine runs it, beyond what
// the reader checks (model/scenario_json.h), and the warnings that do not
// stop a run.
#ifndef DPMSR_MODEL_VALIDATION_H_
#define DPMSR_MODEL_VALIDATION_H_

#include <string>
#include <vector>

#include "model/scenario.h"

namespace dpmsr {

// Checks everything the engines rely on, throwing InputError naming the
// field: T > 0, alpha > 0, condition `eqn:alpha_T` unless overridden,
// 0 <= f <= n, 0 <= tau <= kMaxTau, steps * n <= kMaxAgentSteps, a run
// whose fast-engine estimate fits in memory (model/resource_limits.h),
// lengths of x0/v0/delta/history, malicious agents and their
// strategies, update schedules, delays <= tau including the effective
// delays of held samples, explicit weights in (0,1) with row sums <= 1,
// edge sets that are subgraphs of the graph, steps >= 0.
void Validate(const Scenario& scenario);

// Throws InputError naming the first malicious agent whose strategy is not
// scripted ("positions"): the engines run scripted agents only; the
// adversary library (adversaries/) runs the adaptive strategies and freezes
// them into positions.
void RequireScripted(const Scenario& scenario);

// Warnings that do not stop a run: more malicious agents than the model
// allows (f-total: more than f in all; f-local: more than f among some
// normal agent's in-neighbours), so the theorems make no promise.
std::vector<std::string> ModelWarnings(const Scenario& scenario);

// Warnings "FIELD: what is useless" for legal values that make a run
// pointless: steps = 0 (only the initial state), and, for DP-MSR, f > 0 at
// least the in-degree of every normal agent (each trims all its neighbours'
// values, so no agent ever uses a neighbour).
std::vector<std::string> UselessValueWarnings(const Scenario& scenario);

}  // namespace dpmsr

#endif  // DPMSR_MODEL_VALIDATION_H_
