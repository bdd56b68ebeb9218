// DPMSR_DCHECK(condition): a check of an internal invariant, cheap enough
// for hot loops, that aborts with the condition, file and line when it
// fails. Compiled in only with DPMSR_DCHECKS (CMake option DPMSR_DCHECKS:
// on in the debug and asan-ubsan presets, off in Release, where the
// condition is not evaluated). Preconditions that callers can violate are
// not invariants: they throw with the offending values, in every build.
#ifndef DPMSR_MODEL_DEBUG_CHECK_H_
#define DPMSR_MODEL_DEBUG_CHECK_H_

#include <cstdio>
#include <cstdlib>

#if defined(DPMSR_DCHECKS) && DPMSR_DCHECKS
#define DPMSR_DCHECK(condition)                                                                 \
  do {                                                                                          \
    if (!(condition)) {                                                                         \
      std::fprintf(stderr, "%s:%d: DPMSR_DCHECK failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                             \
    }                                                                                           \
  } while (false)
#else
// sizeof keeps the condition compiled (names stay checked) but unevaluated.
#define DPMSR_DCHECK(condition) static_cast<void>(sizeof(!(condition)))
#endif

#endif  // DPMSR_MODEL_DEBUG_CHECK_H_
