// The one error type for bad user input: it names the field at fault, so
// that every message reads "FIELD: what is wrong", and the CLI exits non-zero.
#ifndef DPMSR_MODEL_INPUT_ERROR_H_
#define DPMSR_MODEL_INPUT_ERROR_H_

#include <stdexcept>
#include <string>

namespace dpmsr {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message)
      : std::runtime_error(field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace dpmsr

#endif  // DPMSR_MODEL_INPUT_ERROR_H_
