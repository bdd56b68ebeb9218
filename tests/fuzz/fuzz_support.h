// What every fuzz target asserts besides "no crash": a reader either
// accepts its input or refuses it with the project's InputError, whose
// message reads "FIELD: what is wrong" with both parts non-empty and at
// most kMaxMessageBytes long, whatever the size of the input. Any other
// exception escaping a reader is a finding: the target prints it and
// aborts, which libFuzzer reports as a crash and saves the input.
#ifndef DPMSR_FUZZ_FUZZ_SUPPORT_H_
#define DPMSR_FUZZ_FUZZ_SUPPORT_H_

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "model/input_error.h"

namespace dpmsr::fuzz {

// Prints "fuzz finding: WHAT" on stderr and aborts.
[[noreturn]] inline void Fail(std::string_view what) {
  std::fprintf(stderr, "fuzz finding: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

// Fails unless `condition`.
inline void Check(bool condition, std::string_view what) {
  if (!condition) Fail(what);
}

// The longest message an InputError may have: a message quotes tokens of
// the input as their Excerpt (model/input_error.h) and a field path holds
// at most kMaxJsonDepth (100) keys, each an excerpt, so a longer one
// copies the input.
inline constexpr size_t kMaxMessageBytes = 10'000;

// Fails unless `e` names a field and says what is wrong, in at most
// kMaxMessageBytes.
inline void CheckInputError(const InputError& e) {
  const std::string what = e.what();
  Check(what.size() <= kMaxMessageBytes,
        "an InputError of " + std::to_string(what.size()) +
            " bytes: " + std::string(std::string_view(what).substr(0, 200)) + "...");
  Check(!e.field().empty(), "an InputError with an empty field: " + what);
  Check(what.starts_with(e.field() + ": ") && what.size() > e.field().size() + 2,
        "an InputError whose message is not 'FIELD: what is wrong': " + what);
}

// The value `read()` returns, or nullopt when it throws a well-formed
// InputError; any other exception fails.
template <typename Read>
auto AcceptedOrRefused(Read&& read) -> std::optional<std::invoke_result_t<Read>> {
  try {
    return read();
  } catch (const InputError& e) {
    CheckInputError(e);
    return std::nullopt;
  } catch (const std::exception& e) {
    Fail(std::string("an exception other than InputError: ") + e.what());
  } catch (...) {
    Fail("a non-standard exception");
  }
}

// The input as text.
inline std::string_view Text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace dpmsr::fuzz

#endif  // DPMSR_FUZZ_FUZZ_SUPPORT_H_
