// The sample type of the floating-point engines (optimized/fast_engine.h,
// optimized/naive_engine.h): what used() reports of the engine contract
// (model/engine.h).
#ifndef DPMSR_OPTIMIZED_USED_SAMPLE_H_
#define DPMSR_OPTIMIZED_USED_SAMPLE_H_

#include <cstdint>

namespace dpmsr {

// A neighbour position a normal agent used in the last step: x-hat_j[time]
// with j = neighbour, its value as the engine read it, and the weight a_ij,
// in the engine's floating type.
template <typename Float>
struct BasicUsedSample {
  int neighbour = 0;
  int64_t time = 0;
  Float weight = 0;
  Float value = 0;
};
using UsedSample = BasicUsedSample<double>;

}  // namespace dpmsr

#endif  // DPMSR_OPTIMIZED_USED_SAMPLE_H_
