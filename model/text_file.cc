#include "model/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {
namespace {

InputError CannotRead(const std::string& path) {
  return InputError(path, fmt::format("cannot read: {}", std::strerror(errno)));
}

}  // namespace

std::string ReadTextFile(const std::string& path) {
  const bool standard_input = path == "-";
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> owned(
      standard_input ? nullptr : std::fopen(path.c_str(), "rb"), &std::fclose);
  std::FILE* file = standard_input ? stdin : owned.get();
  if (file == nullptr) throw CannotRead(path);
  std::string text;
  char buffer[1 << 16];
  size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, count);
  if (std::ferror(file)) throw CannotRead(path);
  return text;
}

}  // namespace dpmsr
