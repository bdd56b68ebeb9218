#include "model/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {
namespace {

constexpr const char* kStandardOutput = "standard output";

InputError CannotRead(const std::string& path) {
  return InputError(path, fmt::format("cannot read: {}", std::strerror(errno)));
}

std::system_error WriteFailed(int error, const std::string& name) {
  return std::system_error(error, std::generic_category(), name);
}

// Writes all of `bytes` to `fd`: 0, or the errno of the write that failed.
int WriteBytes(int fd, std::string_view bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote < 0) return errno;
    done += static_cast<size_t>(wrote);
  }
  return 0;
}

// Writes `text` to the open `fd` and closes it: 0, or the errno of the
// first call that failed (the descriptor is closed either way).
int WriteAndClose(int fd, std::string_view text) {
  int error = WriteBytes(fd, text);
  if (::close(fd) != 0 && error == 0) error = errno;
  return error;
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

void WriteAll(int fd, std::string_view bytes, const std::string& name) {
  if (const int error = WriteBytes(fd, bytes); error != 0) throw WriteFailed(error, name);
}

void WriteTextFile(const std::string& path, std::string_view text, const std::string& option) {
  const auto cannot_create = [&] {
    return InputError(option, fmt::format("cannot write \"{}\": {}", path, std::strerror(errno)));
  };
  struct stat existing {};
  const bool exists = ::lstat(path.c_str(), &existing) == 0;
  if (exists && !S_ISREG(existing.st_mode)) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) throw cannot_create();
    if (const int error = WriteAndClose(fd, text); error != 0) throw WriteFailed(error, path);
    return;
  }
  std::string temporary;
  int fd = -1;
  // O_EXCL: a name another process holds is never shared; the next is tried.
  for (int attempt = 0; fd < 0; ++attempt) {
    temporary = fmt::format("{}.tmp-{}-{}", path, ::getpid(), attempt);
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && (errno != EEXIST || attempt == 99)) throw cannot_create();
  }
  int error = 0;
  if (exists && ::fchmod(fd, existing.st_mode & 07777) != 0) error = errno;
  if (error == 0) {
    error = WriteAndClose(fd, text);
  } else {
    ::close(fd);
  }
  if (error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(temporary.c_str());
    throw WriteFailed(error, path);
  }
}

void FlushStandardOutput() {
  // C's stdout first: a failed fflush drops what it held, so a second one
  // (std::cout.flush() calls fflush) would succeed with the reason lost.
  if (std::fflush(stdout) != 0) throw WriteFailed(errno, kStandardOutput);
  std::cout.flush();
  // An earlier write failed, but what it left was written since (or
  // dropped): its reason is gone.
  if (std::ferror(stdout) || std::cout.bad()) {
    throw std::runtime_error(fmt::format("{}: a write failed", kStandardOutput));
  }
}

}  // namespace dpmsr
