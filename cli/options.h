// The option checks every command shares, each refusing with
// InputError or CLI11's ValidationError naming the option (exit 2):
//
//   bounded integers  "--NAME: must be in [LO, HI], got VALUE", the bounds
//                     in the option's --help; a value beyond 64 bits is
//                     refused with the same words
//   named choices     "--NAME: unknown value \"X\" (known: a, b, c)", the
//                     names from one table per enum (model/names.h)
//   agent lists       1-based numbers and ranges, "1,4-6"
//                     (trajectory/selection.h ParseAgentList)
#ifndef DPMSR_CLI_OPTIONS_H_
#define DPMSR_CLI_OPTIONS_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "model/input_error.h"
#include "model/names.h"
#include "model/resource_limits.h"

namespace dpmsr {

// The validator of AddBoundedOption: "" when `text` is an integer in
// [lo, hi] as CLI11 reads it, or not an integer at all (CLI11's conversion
// then refuses it); else the words of CheckBounds, for a value beyond 64
// bits its text (an Excerpt).
std::string BoundsMessage(const std::string& text, int64_t lo, int64_t hi, std::string_view note);

// Registers the integer option `name` into `*value` (an integer type, or an
// std::optional of one), refused as CheckBounds words it when outside
// [lo, hi] (checked as the command line is parsed, before any work). The
// help is `help` with "{range}" replaced by "LO..HI", or with " (LO..HI)"
// appended when it holds no "{range}"; `note` says why the bounds are what
// they are.
template <typename T>
CLI::Option* AddBoundedOption(CLI::App* cmd, const std::string& name, T* value, int64_t lo,
                              int64_t hi, std::string help, std::string_view note = {}) {
  const std::string range = fmt::format("{}..{}", lo, hi);
  const size_t at = help.find("{range}");
  if (at == std::string::npos) {
    help += " (" + range + ")";
  } else {
    help.replace(at, 7, range);
  }
  const std::string why(note);
  return cmd->add_option(name, *value, help)
      ->check(CLI::Validator(
          [lo, hi, why](std::string& text) { return BoundsMessage(text, lo, hi, why); }, ""));
}

// The validator of AddSeedOption: "" when `text` is a decimal number in
// 0..2^64 - 1, else "must be in [0, 18446744073709551615], got TEXT".
std::string SeedMessage(const std::string& text);

// Registers the seed option `name` into `*value` (uint64_t, or an
// std::optional of one): a decimal number in 0..2^64 - 1, each seed its own
// stream (model/random.h). CLI11 alone would read "-1" and 2^64 as
// 2^64 - 1; they are refused. The help is `help` with "{range}" replaced
// by "0..2^64 - 1".
template <typename T>
CLI::Option* AddSeedOption(CLI::App* cmd, const std::string& name, T* value, std::string help) {
  const size_t at = help.find("{range}");
  if (at != std::string::npos) help.replace(at, 7, "0..2^64 - 1");
  return cmd->add_option(name, *value, help)
      ->check(CLI::Validator([](std::string& text) { return SeedMessage(text); }, ""));
}

}  // namespace dpmsr

#endif  // DPMSR_CLI_OPTIONS_H_
