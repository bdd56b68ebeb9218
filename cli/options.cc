#include "cli/options.h"

#include <algorithm>
#include <charconv>
#include <system_error>

namespace dpmsr {

std::string BoundsMessage(const std::string& text, int64_t lo, int64_t hi, std::string_view note) {
  // Read as CLI11 reads the option's value, so that the bounds hold for
  // exactly the number it stores.
  int64_t value = 0;
  if (CLI::detail::lexical_cast(text, value)) {
    return value >= lo && value <= hi ? "" : BoundsWords(Excerpt(text), lo, hi, note);
  }
  // Not a 64-bit integer: beyond the bounds when it is all digits (after a
  // sign), else CLI11's conversion refuses it.
  const size_t digits = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  const bool integer =
      text.size() > digits &&
      std::all_of(text.begin() + digits, text.end(), [](char c) { return c >= '0' && c <= '9'; });
  return integer ? BoundsWords(Excerpt(text), lo, hi, note) : "";
}

std::string SeedMessage(const std::string& text) {
  uint64_t value = 0;
  const char* const end = text.data() + text.size();
  const std::from_chars_result read = std::from_chars(text.data(), end, value);
  if (!text.empty() && read.ptr == end && read.ec == std::errc()) return "";
  return fmt::format("must be in [0, {}], got {}", UINT64_MAX, Excerpt(text));
}

}  // namespace dpmsr
