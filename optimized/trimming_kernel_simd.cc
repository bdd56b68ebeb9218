// The vector group kernel (optimized/trimming_kernel.h, TrimGroup), compiled
// once per Highway target (foreach_target.h re-includes this file for each),
// and the kernel paths (optimized/kernel_path.h) over them.
//
// A lane is an agent. Each lane runs exactly the scalar kernel's operations:
// the insertion network of TrimThresholdsOfFixed by min/max, the marks by
// the comparisons value >= upper and value <= lower, the kept sum in list
// order q = 0..d-1 adding the value or +0 (IfThenZeroElse, the scalar
// Masked), the kept count. Lanes whose marks exceed the trim on a side (ties
// at a threshold beyond the drops left) are redone by the scalar kernel
// (TrimLaneScalar), whose decision and sum replace the lane's. So every lane
// is bit-identical to the scalar path. No multiply is involved, and the
// library is compiled with -ffp-contract=off (optimized/CMakeLists.txt)
// anyway, so no target contracts anything into an FMA.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "optimized/trimming_kernel_simd.cc"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// foreach_target.h must precede highway.h.
#include <hwy/highway.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "model/input_error.h"
#include "optimized/kernel_path.h"
#include "optimized/trimming_kernel.h"

HWY_BEFORE_NAMESPACE();
namespace dpmsr {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The group kernel for a trim of kTrim (0..kMaxThresholdTrim), on groups of
// exactly Lanes() lanes.
template <int kTrim>
void TrimGroupFixed(const fast::TrimGroup& g) {
  const hn::ScalableTag<double> dd;
  using V = hn::Vec<decltype(dd)>;
  const size_t lanes = hn::Lanes(dd);
  const int d = g.received;
  const double* const value = g.value;
  const V own = hn::LoadU(dd, g.own);
  V upper = hn::Set(dd, std::numeric_limits<double>::infinity());
  V lower = hn::Set(dd, -std::numeric_limits<double>::infinity());
  if constexpr (kTrim > 0) {
    // TrimThresholdsOfFixed's network, lane-wise.
    V up[kTrim], lo[kTrim];
    for (int s = 0; s < kTrim; ++s) up[s] = lo[s] = own;
    for (int q = 0; q < d; ++q) {
      const V v = hn::LoadU(dd, value + q * lanes);
      V w = hn::Max(v, own);
      for (int s = 0; s < kTrim; ++s) {
        const V larger = hn::Max(up[s], w);
        w = hn::Min(up[s], w);
        up[s] = larger;
      }
      V z = hn::Min(v, own);
      for (int s = 0; s < kTrim; ++s) {
        const V smaller = hn::Min(lo[s], z);
        z = hn::Max(lo[s], z);
        lo[s] = smaller;
      }
    }
    upper = up[kTrim - 1];
    lower = lo[kTrim - 1];
  }
  // MarkAtOrBeyond lane-wise, with the sums; counts in doubles (exact below
  // 2^53) so that no conversion between lane types is needed.
  const V one = hn::Set(dd, 1.0);
  V sum = hn::Zero(dd), kept = hn::Zero(dd), up_marked = hn::Zero(dd), lo_marked = hn::Zero(dd);
  uint8_t* const drop = g.drop;
  // Lane flags fit a byte of mask bits (StoreMaskBits) per value.
  // Little-endian: byte k of the word below is the flag of value q0 + k.
  static_assert(hn::MaxLanes(hn::ScalableTag<double>()) <= 8);
  static_assert(std::endian::native == std::endian::little);
  uint64_t drop_word = 0;
  for (int q = 0; q < d; ++q) {
    const V v = hn::LoadU(dd, value + q * lanes);
    const auto up = hn::Ge(v, upper);
    const auto lo = hn::Le(v, lower);
    const auto dropped = hn::Or(up, lo);
    up_marked = hn::Add(up_marked, hn::IfThenElseZero(up, one));
    lo_marked = hn::Add(lo_marked, hn::IfThenElseZero(lo, one));
    sum = hn::Add(sum, hn::IfThenZeroElse(dropped, v));
    kept = hn::Add(kept, hn::IfThenZeroElse(dropped, one));
    uint8_t bits[8] = {};
    hn::StoreMaskBits(dd, dropped, bits);
    // Eight q at a time, the mask bytes side by side in a word: bit l of
    // each byte is lane l's flag, so (word >> l) & 0x0101... is lane l's
    // eight flags as bytes, in list order, stored at once (one shift, one
    // and, one store per lane and eight values, instead of eight of each).
    drop_word |= uint64_t{bits[0]} << (8 * (q % 8));
    if (q % 8 == 7 || q == d - 1) {
      const int q0 = q - q % 8;
      for (size_t l = 0; l < lanes; ++l) {
        const uint64_t flags = (drop_word >> l) & 0x0101010101010101u;
        std::memcpy(drop + l * d + q0, &flags, q - q0 + 1);
      }
      drop_word = 0;
    }
  }
  hn::StoreU(sum, dd, g.sum);
  HWY_ALIGN double kept_lanes[hn::MaxLanes(dd)];
  hn::Store(kept, dd, kept_lanes);
  for (size_t l = 0; l < lanes; ++l) g.kept[l] = static_cast<int>(kept_lanes[l]);
  // More than kTrim marks on a side: ties at its threshold beyond the drops
  // left, decided (rarely, on continuous data) by the scalar tie pass;
  // inactive lanes are owed nothing.
  const V trim = hn::Set(dd, kTrim);
  const auto ties = hn::Or(hn::Gt(up_marked, trim), hn::Gt(lo_marked, trim));
  if (!hn::AllFalse(dd, ties)) {
    uint8_t bits[8] = {};
    hn::StoreMaskBits(dd, ties, bits);
    for (size_t l = 0; l < lanes; ++l) {
      const bool tied = (bits[l / 8] >> (l % 8)) & 1;
      if (tied && (!g.active || g.active[l])) fast::TrimLaneScalar(g, static_cast<int>(l));
    }
  }
}

// The group kernel of this target: trims above kMaxThresholdTrim by the
// scalar kernel's selection, lane by lane.
void TrimGroupVector(const fast::TrimGroup& g) {
  static_assert(fast::kMaxThresholdTrim == 8);
  switch (g.trim) {
    case 0:
      return TrimGroupFixed<0>(g);
    case 1:
      return TrimGroupFixed<1>(g);
    case 2:
      return TrimGroupFixed<2>(g);
    case 3:
      return TrimGroupFixed<3>(g);
    case 4:
      return TrimGroupFixed<4>(g);
    case 5:
      return TrimGroupFixed<5>(g);
    case 6:
      return TrimGroupFixed<6>(g);
    case 7:
      return TrimGroupFixed<7>(g);
    case 8:
      return TrimGroupFixed<8>(g);
    default:
      return fast::TrimGroupScalar(g);
  }
}

// This target's kernel path.
KernelPath ThisTargetPath() {
  return {hwy::TargetName(HWY_TARGET), HWY_TARGET,
          static_cast<int>(hn::Lanes(hn::ScalableTag<double>())), &TrimGroupVector};
}

}  // namespace HWY_NAMESPACE
}  // namespace dpmsr
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace dpmsr {

HWY_EXPORT(ThisTargetPath);

namespace {

// Highway's portable emulation, which the scalar path stands in for.
bool IsEmulation(int64_t target) { return target == HWY_EMU128 || target == HWY_SCALAR; }

}  // namespace

std::vector<KernelPath> AvailableKernelPaths() {
  std::vector<KernelPath> paths = {KernelPath{}};
  for (const int64_t target : hwy::SupportedAndGeneratedTargets()) {
    if (IsEmulation(target)) continue;
    // The dispatch table's entry for one target: a ChosenTarget of our own
    // maps the target to its index, as HWY_DYNAMIC_DISPATCH does for the
    // best one, without touching the process-wide choice.
    hwy::ChosenTarget chosen;
    chosen.Update(target);
    paths.push_back(HWY_DISPATCH_TABLE(ThisTargetPath)[chosen.GetIndex()]());
  }
  return paths;
}

KernelPath BestKernelPath() {
  const KernelPath best = HWY_DYNAMIC_DISPATCH(ThisTargetPath)();
  return IsEmulation(best.target) ? KernelPath{} : best;
}

KernelPath KernelPathNamed(const std::string& name) {
  std::string known;
  for (const KernelPath& path : AvailableKernelPaths()) {
    if (path.name == name) return path;
    known += (known.empty() ? "" : ", ") + path.name;
  }
  throw InputError("kernel", "unknown or unsupported kernel path '" + name +
                                 "' (available on this machine: " + known + ")");
}

}  // namespace dpmsr
#endif  // HWY_ONCE
