// The project's one seeded random source, for everything generated from a
// seed: graphs (model/graph_generator.h, robustness/constructions.h) and
// initial values (the "uniform" generator of the scenario format). The same
// seed gives the same sequence on every platform (std:: distributions are
// not portable). The engine is splitmix64 (Steele, Lea and Flood 2014): one
// 64-bit state, well mixed, and every seed is a good seed.
#ifndef DPMSR_MODEL_RANDOM_H_
#define DPMSR_MODEL_RANDOM_H_

#include <cstdint>

#include "model/debug_check.h"
#include "model/rational.h"

namespace dpmsr {

class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}

  // The next 64 uniform bits.
  uint64_t Next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  // Uniform in [0, bound) for bound >= 1, without modulo bias: a draw x is
  // rejected (and drawn again) when x < 2^64 mod bound, so the accepted
  // draws are a multiple of bound in number and x % bound is exactly
  // uniform. Rejections happen with probability below bound / 2^64.
  uint64_t Below(uint64_t bound) {
    DPMSR_DCHECK(bound >= 1);
    const uint64_t reject_below = (0 - bound) % bound;  // 2^64 mod bound
    uint64_t x = Next();
    while (x < reject_below) x = Next();
    return x % bound;
  }

  // Uniform in [0, 1): the top 53 bits of a draw, so every double of the
  // form m / 2^53 is equally likely.
  double Unit() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

 private:
  uint64_t state_;
};

// The dyadic grid of [lo, hi] that the "uniform" value generator of the
// scenario format draws from: lo + (hi - lo) m / 2^20 with m uniform in
// 0..2^20, exact, and dyadic when lo and hi are (so that the exact and the
// double engine start from identical states). Requires lo <= hi.
class DyadicUniform {
 public:
  static constexpr int kBits = 20;
  DyadicUniform(const Rational& lo, const Rational& hi)
      : lo_(lo), step_((hi - lo) / Rational(BigInt(1) << kBits)) {}
  Rational operator()(Random& random) const {
    return lo_ + step_ * Rational(random.Below((uint64_t{1} << kBits) + 1));
  }

 private:
  Rational lo_, step_;
};

}  // namespace dpmsr

#endif  // DPMSR_MODEL_RANDOM_H_
