// The upper bounds of the numeric inputs that memory and time impose, and
// the one estimate of a run's memory that every command checks before it
// allocates (docs/scenario-format.md lists the bounds of the fields, each
// command's --help and README.md those of its options).
//
// A run holds the graph (edges), per-agent state (agents) and the positions
// of the last tau + 1 steps (the history ring of each engine: tau + 1 rows of
// n agents for the exact engine, tau + 2 for the fast one). The estimate is
// compared with the memory this process may use: the smaller of the
// machine's physical memory (sysconf _SC_PHYS_PAGES) and the address-space
// limit (getrlimit RLIMIT_AS).
#ifndef DPMSR_MODEL_RESOURCE_LIMITS_H_
#define DPMSR_MODEL_RESOURCE_LIMITS_H_

#include <cstdint>
#include <string>

namespace dpmsr {

// The largest delay bound `tau` (and `attack --tau`): beyond 10^7 the
// engines' history ring alone, filled before the first step, takes seconds
// per agent pair and gigabytes at a few hundred agents, and tau + 2 stays
// far from overflow.
inline constexpr int64_t kMaxTau = 10'000'000;

// The largest number of steps of a run (`steps`, `--steps`, also times the
// agents: the agent-steps counted in int64 and printed as rates).
inline constexpr int64_t kMaxAgentSteps = int64_t{1} << 62;

// The most significant digits of `simulate --decimal`: a double holds 17,
// and each value's digits are computed from its exact fraction.
inline constexpr int kMaxDecimalDigits = 1000;

// The largest delay bound of `verify --tau-max`: each tau = 1..tau_max runs
// every malicious set against every adversary again, with a delay list of
// tau + 1 entries per edge.
inline constexpr int kMaxVerifyTau = 100;

// The engine of a run, whose bytes per edge, per agent and per history
// entry the estimate uses (measured on k-in graphs; docs/scenario-format.md).
enum class EngineKind { kExact, kFast };

// The bytes a run of `agents` agents, `edges` edges and delay bound `tau`
// needs on `engine`, saturating at INT64_MAX (never overflowing).
int64_t EstimatedRunBytes(int64_t agents, int64_t edges, int64_t tau, EngineKind engine);

// The memory this process may use: min(physical memory, RLIMIT_AS), or
// INT64_MAX when neither is known.
int64_t MemoryLimitBytes();

// Throws InputError(field, "WHAT need about X GB, more than the Y GB this
// process may use (physical memory, ulimit -v)") when `bytes` exceeds
// MemoryLimitBytes().
void RequireMemory(const std::string& field, const std::string& what, int64_t bytes);

}  // namespace dpmsr

#endif  // DPMSR_MODEL_RESOURCE_LIMITS_H_
