// The project's random source (model/random.h): splitmix64's published
// output for seed 0, bounded draws without modulo bias, unit draws in [0, 1).
#include "model/random.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace dpmsr {
namespace {

// The first outputs of Vigna's reference splitmix64.c for seed 0.
TEST(RandomTest, SplitMix64ReferenceSequence) {
  Random rng(0);
  EXPECT_EQ(rng.Next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(rng.Next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(rng.Next(), 0x06c45d188009454fULL);
  EXPECT_EQ(rng.Next(), 0xf88bb8a8724c81ecULL);
}

// Below(b) is Next() % b for every accepted draw: the draws of a copy of the
// generator predict it, draws below 2^64 mod b are skipped.
TEST(RandomTest, BelowIsModuloOfTheAcceptedDraws) {
  for (uint64_t bound : {uint64_t{1}, uint64_t{2}, uint64_t{7}, uint64_t{1000003},
                         (uint64_t{1} << 63) + 1, ~uint64_t{0}}) {
    Random rng(42), copy(42);
    const uint64_t reject_below = (0 - bound) % bound;
    int rejected = 0;
    for (int q = 0; q < 2000; ++q) {
      uint64_t x = copy.Next();
      while (x < reject_below) {
        x = copy.Next();
        ++rejected;
      }
      ASSERT_EQ(rng.Below(bound), x % bound) << bound;
    }
    // 2^64 mod (2^63 + 1) = 2^63 - 1: about half of the draws are rejected,
    // which is what keeps the upper half of the range from being hit twice.
    if (bound == (uint64_t{1} << 63) + 1) {
      EXPECT_GT(rejected, 1500);
      EXPECT_LT(rejected, 2500);
    }
  }
}

// Counts over many draws of a small bound are within 6 standard deviations
// of uniform (a test that fails with probability below 1e-8).
TEST(RandomTest, BelowIsUniformOnASmallBound) {
  Random rng(7);
  const int kBound = 10, kDraws = 1000000;
  std::vector<int> count(kBound, 0);
  for (int q = 0; q < kDraws; ++q) ++count[rng.Below(kBound)];
  for (int c : count) EXPECT_NEAR(c, kDraws / kBound, 6 * 300);  // sd = sqrt(n p (1-p)) = 300
}

TEST(RandomTest, UnitIsInTheHalfOpenInterval) {
  Random rng(3);
  double lo = 1, hi = 0;
  for (int q = 0; q < 100000; ++q) {
    const double u = rng.Unit();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_LT(lo, 0.001);
  EXPECT_GT(hi, 0.999);
}

}  // namespace
}  // namespace dpmsr
