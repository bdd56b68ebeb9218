// The text of a command's input: the file at `path`, or standard input for
// "-". Throws InputError("FILE") when the file cannot be read.
#ifndef DPMSR_CLI_INPUT_FILE_H_
#define DPMSR_CLI_INPUT_FILE_H_

#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {

inline std::string ReadInputFile(const std::string& path) {
  if (path == "-") return std::string(std::istreambuf_iterator<char>(std::cin), {});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("FILE", fmt::format("cannot read '{}'", path));
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace dpmsr

#endif  // DPMSR_CLI_INPUT_FILE_H_
