#include "model/input_error.h"

#include <fmt/format.h>

namespace dpmsr {

std::string KeyField(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

std::string IndexField(std::string_view parent, size_t index) {
  return fmt::format("{}[{}]", parent, index);
}

}  // namespace dpmsr
