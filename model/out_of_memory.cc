#include "model/out_of_memory.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>

#include <gmp.h>

namespace dpmsr {
namespace {

constexpr size_t kActivityBytes = 150;

// Fixed buffers, so that the GMP handlers read them without allocating.
thread_local char current[kActivityBytes + 1] = "running dpmsr";
thread_local char at_failure[kActivityBytes + 1] = "";
thread_local bool failure_recorded = false;

void Copy(std::string_view what, char* buffer) {
  const size_t n = std::min(what.size(), kActivityBytes);
  std::memcpy(buffer, what.data(), n);
  buffer[n] = '\0';
}

constexpr std::string_view kPrefix = "error: out of memory while ";

void WriteAll(std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = write(STDERR_FILENO, text.data(), text.size());
    if (written <= 0) return;
    text.remove_prefix(static_cast<size_t>(written));
  }
}

[[noreturn]] void DieOutOfMemory() {
  WriteAll(kPrefix);
  WriteAll(current);
  WriteAll("\n");
  _exit(2);
}

void* Allocate(size_t size) {
  void* p = std::malloc(size);
  if (p == nullptr) DieOutOfMemory();
  return p;
}

void* Reallocate(void* p, size_t, size_t size) {
  void* q = std::realloc(p, size);
  if (q == nullptr) DieOutOfMemory();
  return q;
}

void Free(void* p, size_t) { std::free(p); }

}  // namespace

Activity::Activity(std::string_view what)
    : enclosing_(current), exceptions_(std::uncaught_exceptions()) {
  Copy(what, current);
  failure_recorded = false;
}

Activity::~Activity() {
  if (std::uncaught_exceptions() > exceptions_ && !failure_recorded) {
    Copy(current, at_failure);
    failure_recorded = true;
  }
  Copy(enclosing_, current);
}

void Activity::Update(std::string_view what) { Copy(what, current); }

std::string CurrentActivity() { return current; }

std::string ActivityAtFailure() { return failure_recorded ? at_failure : current; }

std::string OutOfMemoryMessage(std::string_view what) {
  return std::string(kPrefix) + std::string(what);
}

void InstallOutOfMemoryHandlers() { mp_set_memory_functions(Allocate, Reallocate, Free); }

}  // namespace dpmsr
