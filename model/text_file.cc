#include "model/text_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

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

// The process ID of a temporary's name tail "PID-N" (the part after
// ".tmp-"), or 0 when the tail is not of that form.
pid_t TemporaryPid(std::string_view tail) {
  const size_t dash = tail.find('-');
  if (dash == std::string_view::npos || dash == 0 || dash > 10 || dash + 1 == tail.size()) {
    return 0;
  }
  const auto digits = [](std::string_view text) {
    return text.find_first_not_of("0123456789") == std::string_view::npos;
  };
  if (!digits(tail.substr(0, dash)) || !digits(tail.substr(dash + 1))) return 0;
  const long long pid = std::stoll(std::string(tail.substr(0, dash)));
  return pid > 0 && pid <= INT_MAX ? static_cast<pid_t>(pid) : 0;
}

}  // namespace

std::vector<std::string> RemoveStaleTemporaries(const std::string& path) {
  const size_t slash = path.rfind('/');
  const std::string folder =
      slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const std::string prefix = (slash == std::string::npos ? path : path.substr(slash + 1)) + ".tmp-";
  std::vector<std::string> removed;
  std::unique_ptr<DIR, int (*)(DIR*)> dir(::opendir(folder.c_str()), &::closedir);
  if (dir == nullptr) return removed;
  std::vector<std::string> stale;
  while (const dirent* entry = ::readdir(dir.get())) {
    const std::string_view name = entry->d_name;
    if (!name.starts_with(prefix)) continue;
    const pid_t pid = TemporaryPid(name.substr(prefix.size()));
    // Alive (kill succeeds), or alive under another user (EPERM): kept.
    if (pid == 0 || pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    stale.push_back(path + ".tmp-" + std::string(name.substr(prefix.size())));
  }
  std::sort(stale.begin(), stale.end());
  for (const std::string& name : stale) {
    if (::unlink(name.c_str()) != 0) continue;
    std::fprintf(stderr, "note: removed %s left by a killed run\n", name.c_str());
    removed.push_back(name);
  }
  return removed;
}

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
  OutputFile file(path, option);
  WriteAll(file.fd(), text, path);
  file.Commit();
}

OutputFile::OutputFile(const std::string& path, const std::string& option)
    : path_(path), written_name_(path) {
  const auto cannot_create = [&] {
    return InputError(option, fmt::format("cannot write \"{}\": {}", path, std::strerror(errno)));
  };
  struct stat existing {};
  const bool exists = ::lstat(path.c_str(), &existing) == 0;
  if (exists && !S_ISREG(existing.st_mode)) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd_ < 0) throw cannot_create();
    in_place_ = true;
    return;
  }
  RemoveStaleTemporaries(path);
  // O_EXCL: a name another process holds is never shared; the next is tried.
  for (int attempt = 0; fd_ < 0; ++attempt) {
    written_name_ = fmt::format("{}.tmp-{}-{}", path, ::getpid(), attempt);
    fd_ = ::open(written_name_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && (errno != EEXIST || attempt == 99)) throw cannot_create();
  }
  if (exists && ::fchmod(fd_, existing.st_mode & 07777) != 0) {
    const int error = errno;
    ::close(fd_);
    ::unlink(written_name_.c_str());
    throw WriteFailed(error, path_);
  }
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!done_ && !in_place_) ::unlink(written_name_.c_str());
}

void OutputFile::Close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw WriteFailed(errno, path_);
}

void OutputFile::Rename(const std::string& name) {
  Close();
  if (!in_place_ && std::rename(written_name_.c_str(), name.c_str()) != 0) {
    throw WriteFailed(errno, path_);
  }
  done_ = true;
}

void OutputFile::Commit() {
  Rename(path_);
  if (!in_place_) ::unlink((path_ + ".incomplete").c_str());
}

std::string OutputFile::KeepIncomplete() {
  const std::string kept = in_place_ ? path_ : path_ + ".incomplete";
  Rename(kept);
  return kept;
}

bool SameFile(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty() || a == "-" || b == "-") return false;
  struct stat sa {
  }, sb{};
  const bool a_exists = ::stat(a.c_str(), &sa) == 0;
  const bool b_exists = ::stat(b.c_str(), &sb) == 0;
  if (a_exists || b_exists) {
    return a_exists && b_exists && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  }
  // Neither exists yet: the same name in the same folder.
  const auto split = [](const std::string& path) {
    const size_t slash = path.rfind('/');
    if (slash == std::string::npos) return std::pair<std::string, std::string>(".", path);
    return std::pair(slash == 0 ? std::string("/") : path.substr(0, slash), path.substr(slash + 1));
  };
  const auto [folder_a, name_a] = split(a);
  const auto [folder_b, name_b] = split(b);
  return name_a == name_b && ::stat(folder_a.c_str(), &sa) == 0 &&
         ::stat(folder_b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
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
