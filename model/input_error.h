// The one error type for bad user input: it names the field at fault, so
// that every message reads "FIELD: what is wrong", and the CLI exits non-zero.
// A field is a path into the input: in JSON, keys joined by '.' and list
// indices in brackets ("graph.k", "delays[0].edge", "malicious.4.positions[2]").
#ifndef DPMSR_MODEL_INPUT_ERROR_H_
#define DPMSR_MODEL_INPUT_ERROR_H_

#include <stdexcept>
#include <string>
#include <string_view>

namespace dpmsr {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message)
      : std::runtime_error(field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// The field paths: `key` inside `parent` ("parent.key", or "key" at the top
// level, where `parent` is empty) and entry `index` of the list `parent`
// ("parent[index]").
std::string KeyField(std::string_view parent, std::string_view key);
std::string IndexField(std::string_view parent, size_t index);

}  // namespace dpmsr

#endif  // DPMSR_MODEL_INPUT_ERROR_H_
