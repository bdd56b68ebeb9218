// An allocator for per-thread scratch: every block starts on its own
// 128-byte boundary and owns whole 128-byte units, so no two blocks share a
// cache line or an adjacent-line prefetch pair. The engine's per-thread
// scratch buffers are small (a group's values are lanes x in-degree
// doubles) and were allocated one after another; from the ordinary heap,
// two threads' buffers could then share lines, and every store of one
// thread invalidated the other's copy (false sharing). Whether they did
// depended on the heap's layout: measured at n = 10^6 on two threads, the
// same run took 0.46 s or 0.80 s per 20 steps depending only on whether the
// scenario had a description key.
#ifndef DPMSR_OPTIMIZED_LINE_ALIGNED_ALLOCATOR_H_
#define DPMSR_OPTIMIZED_LINE_ALIGNED_ALLOCATOR_H_

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace dpmsr::fast {

inline constexpr size_t kLinePairBytes = 128;

template <typename T>
struct LineAlignedAllocator {
  using value_type = T;
  LineAlignedAllocator() = default;
  template <typename U>
  explicit LineAlignedAllocator(const LineAlignedAllocator<U>&) {}

  T* allocate(size_t count) {
    const size_t bytes = count * sizeof(T);
    const size_t rounded = (bytes / kLinePairBytes + 1) * kLinePairBytes;
    void* p = std::aligned_alloc(kLinePairBytes, rounded);
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t) { std::free(p); }

  friend bool operator==(const LineAlignedAllocator&, const LineAlignedAllocator&) { return true; }
};

// A vector whose storage no other thread's data shares a line with.
template <typename T>
using LineAlignedVector = std::vector<T, LineAlignedAllocator<T>>;

}  // namespace dpmsr::fast

#endif  // DPMSR_OPTIMIZED_LINE_ALIGNED_ALLOCATOR_H_
