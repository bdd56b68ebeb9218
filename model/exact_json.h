// The exact JSON reading shared by the model's JSON readers (the scenario
// format, model/scenario_json.h, and the graph generator spec,
// model/graph_generator.h). Numbers keep their text: a JSON number that is
// not an integer becomes a string holding its lexeme, so that "0.3" and 0.3
// both read as 3/10; duplicate keys are errors instead of being overwritten.
// Every reader below throws InputError naming `field`, worded by
// model/input_error.h.
#ifndef DPMSR_MODEL_EXACT_JSON_H_
#define DPMSR_MODEL_EXACT_JSON_H_

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/input_error.h"
#include "model/names.h"
#include "model/rational.h"

namespace dpmsr::internal {

// The deepest nesting of lists and objects a JSON input may have: the
// readers refuse a deeper one while parsing, before building it, so that no
// value they hold is deeper (nlohmann::json destroys and prints values
// recursively). The formats need a depth of 5 at most.
inline constexpr int kMaxJsonDepth = 100;

// Parses `text`, refusing duplicate keys (the field is the key's path).
// Syntax errors name `source` as the field, a list or object nested deeper
// than kMaxJsonDepth names the top-level key holding it (`source` when the
// top level itself is too deep). A token quoted in a message is shown as
// its Excerpt (model/input_error.h).
nlohmann::json ParseExactJson(std::string_view text, std::string_view source);

// Parses `text` as nlohmann::json::parse does (numbers as JSON numbers,
// a repeated key keeps the last value), with the depth limit and syntax
// errors of ParseExactJson; every error names `source` as the field.
nlohmann::json ParseJson(std::string_view text, std::string_view source);

// The value as JSON text, shortened to 40 characters, for messages. Reads
// only as much of `v` as it shows, without recursion.
std::string Describe(const nlohmann::json& v);

// A number: a JSON integer, or a string read exactly by ParseRational.
Rational ReadRational(const nlohmann::json& v, const std::string& field);
// A list of numbers; entry k is named field[k].
std::vector<Rational> ReadRationals(const nlohmann::json& v, const std::string& field);
// A JSON integer in [lo, hi].
int64_t ReadInt(const nlohmann::json& v, const std::string& field, int64_t lo = INT64_MIN,
                int64_t hi = INT64_MAX);
bool ReadBool(const nlohmann::json& v, const std::string& field);
std::string ReadString(const nlohmann::json& v, const std::string& field);

// One of the named string values of an enumeration (model/names.h), else
// WrongType(field, "\"a\" or \"b\"", ...).
template <typename E, size_t N>
E ReadChoice(const nlohmann::json& v, const std::string& field, const NameTable<E, N>& table) {
  if (v.is_string()) {
    if (const std::optional<E> value = FindNamed(table, v.get<std::string>())) return *value;
  }
  throw WrongType(field, NamesList(table, " or ", "\""), Describe(v));
}

// `v` itself when it is a list (an object), for chaining.
const nlohmann::json& ExpectArray(const nlohmann::json& v, const std::string& field);
const nlohmann::json& ExpectObject(const nlohmann::json& v, const std::string& field);

// Throws UnknownKey for the first key of `object` not in `known`.
void RejectUnknownKeys(const nlohmann::json& object, const std::string& field,
                       std::initializer_list<std::string_view> known);
// Throws MissingKey for the first of `required` that `object` lacks.
void RequireKeys(const nlohmann::json& object, const std::string& field,
                 std::initializer_list<std::string_view> required);
// An object with only `known` keys, among them every one of `required`.
const nlohmann::json& ReadObject(const nlohmann::json& v, const std::string& field,
                                 std::initializer_list<std::string_view> known,
                                 std::initializer_list<std::string_view> required);

}  // namespace dpmsr::internal

#endif  // DPMSR_MODEL_EXACT_JSON_H_
