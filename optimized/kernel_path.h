// The paths of the double engine's trimming kernel: the scalar kernel
// (optimized/trimming_kernel.h) and a vector kernel per Highway target
// compiled in (optimized/trimming_kernel_simd.cc), one binary choosing at run
// time among the instruction sets of the machine (Highway's dynamic
// dispatch). Every path computes bit-identical results: the same decisions,
// and the same sums from the same operations in the same order.
//
// Tests and benchmarks select a path by name and pass it to FastEngine
// (optimized/fast_engine.h); without one the engine takes BestKernelPath().
#ifndef DPMSR_OPTIMIZED_KERNEL_PATH_H_
#define DPMSR_OPTIMIZED_KERNEL_PATH_H_

#include <cstdint>
#include <string>
#include <vector>

#include "optimized/trimming_kernel.h"

namespace dpmsr {

struct KernelPath {
  // "scalar", or the Highway target's name ("SSSE3", "SSE4", "AVX2", "AVX3").
  std::string name = "scalar";
  // The Highway target bit (HWY_AVX2, ...); 0 for the scalar path.
  int64_t target = 0;
  // Agents per group: the vector's width in doubles (1 for scalar, whose
  // engine path works agent by agent).
  int lanes = 1;
  // The group kernel; every path accepts groups of `lanes` lanes, the scalar
  // one any width.
  fast::TrimGroupKernel trim_group = fast::TrimGroupScalar;
};

// The scalar path first, then every Highway target compiled in and supported
// by this CPU, best first. Highway's portable emulation (EMU128) is left
// out: on x86-64 it is never the best target, and the scalar path covers
// machines without SSSE3.
std::vector<KernelPath> AvailableKernelPaths();

// The path of Highway's dynamic dispatch (the best target of this CPU), or
// the scalar path when that is the emulation.
KernelPath BestKernelPath();

// The available path of that name; throws InputError("kernel", ...) naming
// the available ones for any other.
KernelPath KernelPathNamed(const std::string& name);

}  // namespace dpmsr

#endif  // DPMSR_OPTIMIZED_KERNEL_PATH_H_
