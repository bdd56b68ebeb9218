#include "model/input_error.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace dpmsr {

std::string Printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && c != '\n' && c != '\t') || byte == 0x7f) {
      out += fmt::format("\\x{:02x}", byte);
    } else {
      out += c;
    }
  }
  return out;
}

namespace {

// The length of the prefix an Excerpt of `token` shows.
size_t ExcerptLength(std::string_view token) {
  if (token.size() <= kExcerptChars) return token.size();
  size_t cut = kExcerptChars;
  while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xc0) == 0x80) --cut;
  return cut;
}

// What an Excerpt of `token` shows after its prefix: "" or "... (N bytes)".
std::string ExcerptSuffix(std::string_view token) {
  return token.size() <= kExcerptChars ? "" : fmt::format("... ({} bytes)", token.size());
}

}  // namespace

std::string Excerpt(std::string_view token) {
  return std::string(token.substr(0, ExcerptLength(token))) + ExcerptSuffix(token);
}

std::string KeyField(std::string_view parent, std::string_view key) {
  const bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  const std::string_view prefix = key.substr(0, ExcerptLength(key));
  std::string shown;
  if (plain) {
    shown = prefix;
  } else {
    // Quoted as a JSON string, so that "", "a.b" or "x[0]" cannot read as
    // another path.
    shown = "\"";
    for (const char c : prefix) {
      if (c == '"' || c == '\\') {
        shown += '\\';
        shown += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        shown += fmt::format("\\u{:04x}", static_cast<int>(c));
      } else {
        shown += c;
      }
    }
    shown += '"';
  }
  shown += ExcerptSuffix(key);
  return parent.empty() ? shown : fmt::format("{}.{}", parent, shown);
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

std::string BoundsWords(std::string_view value, int64_t lo, int64_t hi, std::string_view note) {
  return fmt::format("must be in [{}, {}], got {}{}", lo, hi, value,
                     note.empty() ? std::string() : fmt::format(" ({})", note));
}

void CheckBounds(std::string_view option, int64_t value, int64_t lo, int64_t hi,
                 std::string_view note) {
  if (value < lo || value > hi) {
    throw InputError(std::string(option), BoundsWords(std::to_string(value), lo, hi, note));
  }
}

}  // namespace dpmsr
