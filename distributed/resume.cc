#include "distributed/resume.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "model/input_error.h"
#include "model/text_file.h"

namespace dpmsr {

std::string ReadHeldOutput(const std::string& path, const std::string& option) {
  struct stat info;
  if (stat(path.c_str(), &info) != 0) {
    if (errno == ENOENT) return "";
  } else if (!S_ISREG(info.st_mode)) {
    // A device or pipe has no earlier output to continue (and /dev/zero or
    // /dev/full would be read for ever).
    throw InputError(option, fmt::format("\"{}\" is not a regular file: it continues an earlier "
                                         "output file",
                                         Excerpt(path)));
  }
  std::string text;
  try {
    text = ReadTextFile(path);
  } catch (const InputError& e) {
    throw InputError(option, std::string(e.what()));
  }
  const size_t end = text.rfind('\n');
  text.resize(end == std::string::npos ? 0 : end + 1);
  return text;
}

std::vector<std::string_view> HeldLines(std::string_view held) {
  std::vector<std::string_view> lines;
  for (size_t at = 0; at < held.size();) {
    size_t end = held.find('\n', at);
    if (end == std::string_view::npos) end = held.size();
    lines.push_back(held.substr(at, end - at));
    at = end + 1;
  }
  return lines;
}

StreamOutput::StreamOutput(const std::string& path, int64_t keep, const std::string& option)
    : path_(path) {
  fd_ = open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    throw InputError(option,
                     fmt::format("cannot write \"{}\": {}", Excerpt(path), std::strerror(errno)));
  }
  if (ftruncate(fd_, keep) != 0 || lseek(fd_, keep, SEEK_SET) < 0) {
    const int error = errno;
    close(fd_);
    fd_ = -1;
    throw std::system_error(error, std::generic_category(), path);
  }
}

StreamOutput::~StreamOutput() {
  if (fd_ >= 0) close(fd_);
}

void StreamOutput::Write(std::string_view text) {
  if (fd_ >= 0) {
    WriteAll(fd_, text, path_);
    return;
  }
  std::fwrite(text.data(), 1, text.size(), stdout);
  FlushStandardOutput();
}

void StreamOutput::Close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (close(fd) != 0) throw std::system_error(errno, std::generic_category(), path_);
}

}  // namespace dpmsr
