// An allocator for the fast engine's large randomly read arrays: blocks of
// 2 MiB or more are 2 MiB-aligned and advised to the kernel as transparent
// huge pages (madvise MADV_HUGEPAGE, which Linux honours in its default
// "madvise" mode). Neighbour positions are read at random across the whole
// ring of positions (tau + 2 rows of n doubles, 56 MB at n = 10^6 and
// tau = 5); with 4 KiB pages nearly every such read also misses the TLB,
// with 2 MiB pages the ring needs a few dozen entries. Where huge pages are
// unavailable the advice is ignored and the memory is ordinary.
#ifndef DPMSR_OPTIMIZED_HUGE_PAGE_ALLOCATOR_H_
#define DPMSR_OPTIMIZED_HUGE_PAGE_ALLOCATOR_H_

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace dpmsr::fast {

inline constexpr size_t kHugePageBytes = size_t{2} << 20;

template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  explicit HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(size_t count) {
    const size_t bytes = count * sizeof(T);
    void* p = nullptr;
    if (bytes >= kHugePageBytes) {
      const size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
      p = std::aligned_alloc(kHugePageBytes, rounded);
      if (p) madvise(p, rounded, MADV_HUGEPAGE);
    } else {
      p = std::malloc(bytes == 0 ? 1 : bytes);
    }
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t) { std::free(p); }

  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }
};

}  // namespace dpmsr::fast

#endif  // DPMSR_OPTIMIZED_HUGE_PAGE_ALLOCATOR_H_
