// Out of memory: a run whose input asks for more memory than the machine
// has ends with one line "error: out of memory while WHAT" and exit status
// 2 (the size came from the input), whether the allocation that failed was
// GMP's or the C++ library's.
//
// WHAT is the current activity of the thread: an Activity scope set by the
// commands at their main phases ("reading the scenario", "running the
// exact engine at k = 12", "deciding robustness"), "running dpmsr" outside
// every scope.
#ifndef DPMSR_MODEL_OUT_OF_MEMORY_H_
#define DPMSR_MODEL_OUT_OF_MEMORY_H_

#include <string>
#include <string_view>

namespace dpmsr {

// Makes `what` the thread's current activity while the scope lives (at
// most 150 bytes of it are kept); the enclosing one is current again after
// it. A scope left by an exception records its activity as the one at
// failure (ActivityAtFailure), unless a scope inside it already did.
class Activity {
 public:
  explicit Activity(std::string_view what);
  ~Activity();
  Activity(const Activity&) = delete;
  Activity& operator=(const Activity&) = delete;

  // Replaces this scope's activity (e.g. the step of a run), without
  // allocating.
  void Update(std::string_view what);

 private:
  std::string enclosing_;
  int exceptions_;
};

// The thread's current activity.
std::string CurrentActivity();

// The activity of the innermost scope that the exception being handled
// left (the current activity when it left none): what the process was doing
// when a std::bad_alloc was thrown.
std::string ActivityAtFailure();

// "error: out of memory while WHAT" (no newline).
std::string OutOfMemoryMessage(std::string_view what);

// Makes GMP allocate through functions that, when memory runs out, write
// OutOfMemoryMessage(CurrentActivity()) and a newline to standard error
// with write(2) and end the process with _exit(2): GMP cannot report a
// failed allocation to its caller, and unwinding through its C frames is
// not safe. The dpmsr binary calls it once, before any work.
void InstallOutOfMemoryHandlers();

}  // namespace dpmsr

#endif  // DPMSR_MODEL_OUT_OF_MEMORY_H_
