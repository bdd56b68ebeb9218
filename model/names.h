// The names of the scenario format's enumerations, one table per enum, read
// by the scenario reader, written by its writer and offered by the CLI's
// options (docs/scenario-format.md). A table lists each value once, in the
// order messages list them.
#ifndef DPMSR_MODEL_NAMES_H_
#define DPMSR_MODEL_NAMES_H_

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "model/input_error.h"
#include "model/resource_limits.h"
#include "model/scenario.h"

namespace dpmsr {

template <typename E>
struct NamedValue {
  std::string_view name;
  E value;
};

template <typename E, size_t N>
using NameTable = std::array<NamedValue<E>, N>;

// The value named `name`, if any.
template <typename E, size_t N>
constexpr std::optional<E> FindNamed(const NameTable<E, N>& table, std::string_view name) {
  for (const NamedValue<E>& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

// The name of `value`, which the table lists.
template <typename E, size_t N>
constexpr std::string_view NameOf(const NameTable<E, N>& table, E value) {
  for (const NamedValue<E>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return {};
}

// The names joined by `separator`, each between `quote`s: "a, b, c".
template <typename E, size_t N>
std::string NamesList(const NameTable<E, N>& table, std::string_view separator,
                      std::string_view quote = {}) {
  std::string out;
  for (const NamedValue<E>& entry : table) {
    if (!out.empty()) out += separator;
    out.append(quote).append(entry.name).append(quote);
  }
  return out;
}

inline constexpr NameTable<MaliciousModel, 2> kMaliciousModelNames = {{
    {"f-total", MaliciousModel::kFTotal},
    {"f-local", MaliciousModel::kFLocal},
}};

inline constexpr NameTable<Algorithm, 2> kAlgorithmNames = {{
    {"dp-msr", Algorithm::kDpMsr},
    {"conventional", Algorithm::kConventional},
}};

inline constexpr NameTable<MaliciousAgent::Strategy, 7> kStrategyNames = {{
    {"positions", MaliciousAgent::Strategy::kPositions},
    {"constant", MaliciousAgent::Strategy::kConstant},
    {"random", MaliciousAgent::Strategy::kRandom},
    {"necessity", MaliciousAgent::Strategy::kNecessity},
    {"inside-trim", MaliciousAgent::Strategy::kInsideTrim},
    {"two-faced", MaliciousAgent::Strategy::kTwoFaced},
    {"worst-case", MaliciousAgent::Strategy::kWorstCase},
}};

inline constexpr NameTable<AttackObjective, 3> kObjectiveNames = {{
    {"spread", AttackObjective::kSpread},
    {"bias", AttackObjective::kBias},
    {"rate", AttackObjective::kRate},
}};

// MaliciousAgent::side: +1 pulls the targets up, -1 down.
inline constexpr NameTable<int, 2> kSideNames = {{{"up", 1}, {"down", -1}}};

// MaliciousAgent::adversarial_timing.
inline constexpr NameTable<bool, 2> kTimingNames = {{{"scenario", false}, {"adversarial", true}}};

// The value named `text` in `table`, else InputError(option, "unknown
// value \"TEXT\" (known: a, b, c)").
template <typename E, size_t N>
E ParseChoice(std::string_view option, std::string_view text, const NameTable<E, N>& table) {
  if (const std::optional<E> value = FindNamed(table, text)) return *value;
  throw InputError(std::string(option), fmt::format("unknown value \"{}\" (known: {})",
                                                    Excerpt(text), NamesList(table, ", ")));
}

// The engines of `simulate --engine`.
inline constexpr NameTable<EngineKind, 2> kEngineNames = {{
    {"exact", EngineKind::kExact},
    {"fast", EngineKind::kFast},
}};

}  // namespace dpmsr

#endif  // DPMSR_MODEL_NAMES_H_
