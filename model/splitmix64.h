// splitmix64: a tiny, seedable, well-mixed generator, so that generated
// graphs and initial states are a function of their spec on every platform
// (std:: distributions are not portable).
#ifndef DPMSR_MODEL_SPLITMIX64_H_
#define DPMSR_MODEL_SPLITMIX64_H_

#include <cstdint>

namespace dpmsr {

class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, bound) up to a modulo bias below bound / 2^64.
  uint64_t Below(uint64_t bound) { return Next() % bound; }

 private:
  uint64_t state_;
};

}  // namespace dpmsr

#endif  // DPMSR_MODEL_SPLITMIX64_H_
