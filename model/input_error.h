// The one error type for bad user input, and the words every input reader
// uses for the common faults.
//
// An InputError names the field at fault, so that every message reads
// "FIELD: what is wrong", and the CLI exits non-zero. A field is a path into
// the input: in JSON, keys joined by '.' and list indices in brackets
// ("graph.k", "delays[0].edge", "malicious.4.positions[2]"); in line-based
// text, "FILE:LINE" ("graphs.g6:3"); for a whole file, its path.
//
// The four common faults are worded by the factories below, one wording
// each, whatever the reader:
//   missing key   "FIELD: missing (required)"
//   wrong type    "FIELD: expected EXPECTED, got GOT"
//   unknown key   "FIELD: unknown key (known keys: a, b, c)"
//   out of range  "FIELD: VALUE is outside [LO, HI]", optionally " (NOTE)"
// Faults particular to one input (a self-loop, times out of order, a
// truncated graph6 string) are worded where they are found.
#ifndef DPMSR_MODEL_INPUT_ERROR_H_
#define DPMSR_MODEL_INPUT_ERROR_H_

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dpmsr {

// `text` with every control character other than newline and tab, and
// DEL, written as \xNN: an input's bytes quoted in a message can then
// neither cut it short (a NUL ends what()) nor drive the terminal.
std::string Printable(std::string_view text);

// What a message quotes of a token of the input (a number, a key, a word):
// the token itself when it has at most kExcerptChars bytes, else its first
// kExcerptChars bytes (not cutting a UTF-8 character) and "... (N bytes)",
// so that a 100 MB token still makes a one-line message.
inline constexpr size_t kExcerptChars = 60;
std::string Excerpt(std::string_view token);

class InputError : public std::runtime_error {
 public:
  // The message is "FIELD: MESSAGE", both made Printable.
  InputError(std::string field, const std::string& message)
      : std::runtime_error(Printable(field) + ": " + Printable(message)),
        field_(Printable(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// The field paths: `key` inside `parent` ("parent.key", or "key" at the top
// level, where `parent` is empty), entry `index` of the list `parent`
// ("parent[index]"), and line `line` of the file `source` ("source:line").
// A key that is empty or holds other than letters, digits, '_' and '-' is
// shown as a JSON string ("", "a.b"), so that it cannot read as a path; a
// key is shown as its Excerpt.
std::string KeyField(std::string_view parent, std::string_view key);
std::string IndexField(std::string_view parent, size_t index);
std::string LineField(std::string_view source, int64_t line);

// A required key is absent; `field` is the path of the key itself.
InputError MissingKey(std::string field);

// The value at `field` is not of the kind `expected` ("an integer", "a
// list", "\"f-total\" or \"f-local\""); `got` shows what is there.
InputError WrongType(std::string field, std::string_view expected, std::string_view got);

// The key at `field` (its full path) is none of `known`.
InputError UnknownKey(std::string field, std::initializer_list<std::string_view> known);

// `value` (the number, or a phrase naming it: "agent 7") is outside
// [lo, hi]; `note`, when given, says why the range is what it is.
InputError OutOfRange(std::string field, std::string_view value, int64_t lo, int64_t hi,
                      std::string_view note = {});
InputError OutOfRange(std::string field, int64_t value, int64_t lo, int64_t hi,
                      std::string_view note = {});

// "must be in [lo, hi], got VALUE", followed by " (NOTE)" when `note` is
// given: the words of every bound of a number.
std::string BoundsWords(std::string_view value, int64_t lo, int64_t hi, std::string_view note = {});

// Throws InputError(option, "must be in [lo, hi], got VALUE"), followed by
// " (NOTE)" when `note` is given, unless lo <= value <= hi. For bounds that
// depend on the input (an f below the graph's agents).
void CheckBounds(std::string_view option, int64_t value, int64_t lo, int64_t hi,
                 std::string_view note = {});

}  // namespace dpmsr

#endif  // DPMSR_MODEL_INPUT_ERROR_H_
