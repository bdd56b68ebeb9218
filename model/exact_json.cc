#include "model/exact_json.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace dpmsr::internal {
namespace {

using nlohmann::json;

// A syntax error of the JSON parser at byte `position`. Its message `what`
// may quote a token of any length after its first quote mark ("last read:
// '...'", "number overflow parsing '...'"): a long message is shown up to
// that mark, then the rest as its Excerpt.
[[noreturn]] void ThrowSyntaxError(std::string_view source, std::size_t position,
                                   std::string_view what) {
  constexpr size_t kLongMessage = 200;
  std::string shown(what);
  if (what.size() > kLongMessage) {
    const size_t quote = what.find('\'');
    const size_t cut = quote == std::string_view::npos ? 0 : quote + 1;
    shown = std::string(what.substr(0, cut)) + Excerpt(what.substr(cut));
  }
  throw InputError(
      std::string(source),
      fmt::format("invalid JSON near byte {}: {}{}", position, shown,
                  what.find("overflow") != std::string_view::npos
                      ? " (write numbers beyond the double range as strings, e.g. \"1e400\")"
                      : ""));
}

// A list or object opened inside kMaxJsonDepth others; `top_key` is the
// top-level key holding it as a field name, empty when the top level is a
// list.
[[noreturn]] void ThrowTooDeep(std::string_view source, const std::string& top_key) {
  throw InputError(top_key.empty() ? std::string(source) : top_key,
                   fmt::format("lists and objects nested deeper than {} levels (the reader's "
                               "limit)",
                               kMaxJsonDepth));
}

// Builds a json DOM from SAX events, keeping the text of every non-integer
// number (JSON floats become strings holding their lexeme, so "0.3" and 0.3
// are both read exactly later) and refusing duplicate keys, which the
// standard DOM parser would silently overwrite.
class ExactDomBuilder {
 public:
  explicit ExactDomBuilder(std::string_view source) : source_(source) {}

  bool null() { return Put(json(nullptr)); }
  bool boolean(bool b) { return Put(json(b)); }
  bool number_integer(json::number_integer_t v) { return Put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return Put(json(v)); }
  bool number_float(json::number_float_t, const json::string_t& lexeme) {
    return Put(json(lexeme));
  }
  bool string(json::string_t& s) { return Put(json(s)); }
  bool binary(json::binary_t&) { return Put(json(nullptr)); }
  bool start_object(std::size_t) { return Open(json::object()); }
  bool key(json::string_t& k) {
    if (!keys_.back().insert(k).second) {
      throw InputError(KeyField(Path(), k), "the key appears twice in one object");
    }
    pending_key_ = k;
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    keys_.pop_back();
    names_.pop_back();
    return true;
  }
  bool start_array(std::size_t) { return Open(json::array()); }
  bool end_array() { return end_object(); }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) {
    ThrowSyntaxError(source_, position, ex.what());
  }

  json Take() { return std::move(root_); }

 private:
  bool Open(json container) {
    if (stack_.size() >= static_cast<size_t>(kMaxJsonDepth)) {
      ThrowTooDeep(source_, stack_.front()->is_object() ? names_[1] : "");
    }
    names_.push_back(NextName());
    Put(std::move(container));
    stack_.push_back(last_);
    keys_.emplace_back();
    return true;
  }
  bool Put(json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      last_ = &root_;
    } else if (stack_.back()->is_array()) {
      stack_.back()->push_back(std::move(value));
      last_ = &stack_.back()->back();
    } else {
      last_ = &(*stack_.back())[pending_key_];
      *last_ = std::move(value);
    }
    return true;
  }
  // The name of a container about to start: its key, or [index] in a list.
  std::string NextName() const {
    if (stack_.empty()) return "";
    if (stack_.back()->is_array()) return IndexField("", stack_.back()->size());
    return KeyField("", pending_key_);  // quoted where a raw key would mislead
  }
  // The open containers as a field name, e.g. malicious.1 or delays[0].
  std::string Path() const {
    std::string out;
    for (const std::string& name : names_) {
      if (!out.empty() && !name.empty() && name.front() != '[') out += ".";
      out += name;
    }
    return out;
  }

  std::string_view source_;
  json root_;
  json* last_ = nullptr;
  std::vector<json*> stack_;
  std::vector<std::set<std::string>> keys_;
  std::vector<std::string> names_;  // parallel to stack_
  std::string pending_key_;
};

}  // namespace

json ParseExactJson(std::string_view text, std::string_view source) {
  ExactDomBuilder builder(source);
  json::sax_parse(text.begin(), text.end(), &builder);
  return builder.Take();
}

json ParseJson(std::string_view text, std::string_view source) {
  const auto limit = [&](int depth, json::parse_event_t event, json&) {
    if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) &&
        depth >= kMaxJsonDepth) {
      ThrowTooDeep(source, "");
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), limit);
  } catch (const json::parse_error& e) {
    ThrowSyntaxError(source, e.byte, e.what());
  }
}

namespace {

// `s` as a JSON string; a UTF-8 character that the cut of a prefix left
// incomplete is dropped.
std::string Quoted(const std::string& s) {
  return json(s).dump(-1, ' ', false, json::error_handler_t::ignore);
}

}  // namespace

std::string Describe(const json& v) {
  constexpr size_t kShown = 40;
  // v as JSON text, depth first with an explicit stack of the open lists
  // and objects, until the text is longer than shown.
  struct Open {
    const json* container;
    json::const_iterator next;
  };
  std::vector<Open> open;
  std::string text;
  const json* value = &v;
  while (text.size() <= kShown) {
    if (value != nullptr) {
      if (value->is_structured()) {
        text += value->is_object() ? '{' : '[';
        open.push_back({value, value->cbegin()});
      } else if (value->is_string()) {
        const std::string& s = value->get_ref<const std::string&>();
        text += Quoted(s.substr(0, kShown + 1));
      } else {
        text += value->dump();
      }
      value = nullptr;
      continue;
    }
    if (open.empty()) break;
    Open& top = open.back();
    if (top.next == top.container->cend()) {
      text += top.container->is_object() ? '}' : ']';
      open.pop_back();
      continue;
    }
    if (top.next != top.container->cbegin()) text += ',';
    if (top.container->is_object()) text += Quoted(top.next.key().substr(0, kShown + 1)) + ':';
    value = &*top.next;
    ++top.next;
  }
  return text.size() > kShown ? text.substr(0, kShown - 3) + "..." : text;
}

Rational ReadRational(const json& v, const std::string& field) {
  if (v.is_number_integer()) {
    return v.is_number_unsigned() ? Rational(v.get<uint64_t>()) : Rational(v.get<int64_t>());
  }
  if (v.is_string()) {
    try {
      return ParseRational(v.get<std::string>());
    } catch (const std::invalid_argument& e) {
      throw InputError(field, e.what());
    }
  }
  throw WrongType(field, "a number", Describe(v));
}

std::vector<Rational> ReadRationals(const json& v, const std::string& field) {
  std::vector<Rational> out;
  ExpectArray(v, field);
  for (size_t k = 0; k < v.size(); ++k) out.push_back(ReadRational(v[k], IndexField(field, k)));
  return out;
}

int64_t ReadInt(const json& v, const std::string& field, int64_t lo, int64_t hi) {
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<uint64_t>() > INT64_MAX)) {
    throw WrongType(field, "an integer", Describe(v));
  }
  const int64_t value = v.get<int64_t>();
  if (value < lo || value > hi) throw OutOfRange(field, value, lo, hi);
  return value;
}

bool ReadBool(const json& v, const std::string& field) {
  if (!v.is_boolean()) throw WrongType(field, "true or false", Describe(v));
  return v.get<bool>();
}

std::string ReadString(const json& v, const std::string& field) {
  if (!v.is_string()) throw WrongType(field, "a string", Describe(v));
  return v.get<std::string>();
}

const json& ExpectArray(const json& v, const std::string& field) {
  if (!v.is_array()) throw WrongType(field, "a list", Describe(v));
  return v;
}

const json& ExpectObject(const json& v, const std::string& field) {
  if (!v.is_object()) throw WrongType(field, "an object", Describe(v));
  return v;
}

void RejectUnknownKeys(const json& object, const std::string& field,
                       std::initializer_list<std::string_view> known) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw UnknownKey(KeyField(field, key), known);
    }
  }
}

void RequireKeys(const json& object, const std::string& field,
                 std::initializer_list<std::string_view> required) {
  for (std::string_view key : required) {
    if (!object.contains(key)) throw MissingKey(KeyField(field, key));
  }
}

const json& ReadObject(const json& v, const std::string& field,
                       std::initializer_list<std::string_view> known,
                       std::initializer_list<std::string_view> required) {
  ExpectObject(v, field);
  RejectUnknownKeys(v, field, known);
  RequireKeys(v, field, required);
  return v;
}

}  // namespace dpmsr::internal
