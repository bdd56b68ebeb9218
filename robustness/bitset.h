// A fixed-width bitset of W 64-bit words for the branch and bound: value
// semantics, no bounds checks (callers keep indices below 64 * W and bits
// beyond the number of agents clear).
#ifndef DPMSR_ROBUSTNESS_BITSET_H_
#define DPMSR_ROBUSTNESS_BITSET_H_

#include <array>
#include <bit>
#include <cstdint>

namespace dpmsr::internal {

template <int W>
struct Bits {
  std::array<uint64_t, W> w{};

  void Set(int i) { w[i >> 6] |= uint64_t{1} << (i & 63); }
  void Reset(int i) { w[i >> 6] &= ~(uint64_t{1} << (i & 63)); }
  bool Test(int i) const { return (w[i >> 6] >> (i & 63)) & 1; }
  int Count() const {
    int c = 0;
    for (uint64_t x : w) c += std::popcount(x);
    return c;
  }
  bool Any() const {
    for (uint64_t x : w) {
      if (x) return true;
    }
    return false;
  }
  friend Bits operator&(Bits a, const Bits& b) {
    for (int k = 0; k < W; ++k) a.w[k] &= b.w[k];
    return a;
  }
  friend Bits operator|(Bits a, const Bits& b) {
    for (int k = 0; k < W; ++k) a.w[k] |= b.w[k];
    return a;
  }
  // a & ~b.
  friend Bits AndNot(Bits a, const Bits& b) {
    for (int k = 0; k < W; ++k) a.w[k] &= ~b.w[k];
    return a;
  }
  friend int CountAnd(const Bits& a, const Bits& b) {
    int c = 0;
    for (int k = 0; k < W; ++k) c += std::popcount(a.w[k] & b.w[k]);
    return c;
  }
  friend bool operator==(const Bits&, const Bits&) = default;
  // Calls f(i) for every set bit i, ascending.
  template <typename F>
  void ForEach(F&& f) const {
    for (int k = 0; k < W; ++k) {
      for (uint64_t x = w[k]; x; x &= x - 1) f(k * 64 + std::countr_zero(x));
    }
  }
  // The lowest set bit, or -1.
  int First() const {
    for (int k = 0; k < W; ++k) {
      if (w[k]) return k * 64 + std::countr_zero(w[k]);
    }
    return -1;
  }
};

// Bits 0..n-1 set.
template <int W>
Bits<W> FirstBits(int n) {
  Bits<W> b;
  for (int k = 0; k < W; ++k) {
    int lo = 64 * k;
    if (n >= lo + 64) {
      b.w[k] = ~uint64_t{0};
    } else if (n > lo) {
      b.w[k] = (uint64_t{1} << (n - lo)) - 1;
    }
  }
  return b;
}

}  // namespace dpmsr::internal

#endif  // DPMSR_ROBUSTNESS_BITSET_H_
