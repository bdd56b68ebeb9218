#include "model/input_error.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace dpmsr {

std::string KeyField(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

std::string IndexField(std::string_view parent, size_t index) {
  return fmt::format("{}[{}]", parent, index);
}

std::string LineField(std::string_view source, int64_t line) {
  return fmt::format("{}:{}", source, line);
}

InputError MissingKey(std::string field) {
  return InputError(std::move(field), "missing (required)");
}

InputError WrongType(std::string field, std::string_view expected, std::string_view got) {
  return InputError(std::move(field), fmt::format("expected {}, got {}", expected, got));
}

InputError UnknownKey(std::string field, std::initializer_list<std::string_view> known) {
  return InputError(std::move(field),
                    fmt::format("unknown key (known keys: {})", fmt::join(known, ", ")));
}

InputError OutOfRange(std::string field, std::string_view value, int64_t lo, int64_t hi,
                      std::string_view note) {
  return InputError(std::move(field), fmt::format("{} is outside [{}, {}]{}", value, lo, hi,
                                                  note.empty() ? "" : fmt::format(" ({})", note)));
}

InputError OutOfRange(std::string field, int64_t value, int64_t lo, int64_t hi,
                      std::string_view note) {
  return OutOfRange(std::move(field), std::to_string(value), lo, hi, note);
}

}  // namespace dpmsr
