// Directed rounding of rationals to doubles and the exact interval test
// built on it, on bounds that are not doubles (1/3, 0.1, -0.1), bounds a
// hair above and below a double, and bounds beyond the double range; and
// the exact extremes of doubles.
#include "trajectory/exact_doubles.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "model/rational.h"

namespace dpmsr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kTiny = std::numeric_limits<double>::denorm_min();

Rational Pow10(int e) {
  BigInt p = 1;
  for (int q = 0; q < e; ++q) p *= 10;
  return Rational(p);
}

Rational Pow2(int e) {
  BigInt p = 1;
  p <<= std::abs(e);
  return e >= 0 ? Rational(p) : Rational(BigInt(1), p);
}

// The expected roundings by hand, from the binary expansions:
//   1/3  = 0x1.5555...p-2 (5 repeating): 52 bits of fraction give
//          0x1.5555555555555p-2 < 1/3 and the next, 0x1.5555555555556p-2 > 1/3;
//   1/10 = 0x1.9999...p-4: 0x1.9999999999999p-4 < 1/10 < 0x1.999999999999ap-4
//          (the latter is the double 0.1, rounded up to nearest).
TEST(ExactDoublesTest, RoundsBoundsThatAreNotDoubles) {
  EXPECT_EQ(RoundUpToDouble(Rational(1, 3)), 0x1.5555555555556p-2);
  EXPECT_EQ(RoundDownToDouble(Rational(1, 3)), 0x1.5555555555555p-2);
  EXPECT_EQ(RoundUpToDouble(Rational(1, 10)), 0x1.999999999999ap-4);
  EXPECT_EQ(RoundDownToDouble(Rational(1, 10)), 0x1.9999999999999p-4);
  EXPECT_EQ(RoundUpToDouble(Rational(-1, 10)), -0x1.9999999999999p-4);
  EXPECT_EQ(RoundDownToDouble(Rational(-1, 10)), -0x1.999999999999ap-4);
  // Round to nearest puts 1/3 below and 1/10 above: one of each direction
  // is wrong for one of them.
  EXPECT_LT(ToDouble(Rational(1, 3)), RoundUpToDouble(Rational(1, 3)));
  EXPECT_GT(ToDouble(Rational(1, 10)), RoundDownToDouble(Rational(1, 10)));
}

TEST(ExactDoublesTest, DoublesRoundToThemselves) {
  for (double d : {0.0, 0.5, -0.5, 1.0, 3.0, 1e300, -1e300, kMax, -kMax, kTiny, -kTiny}) {
    EXPECT_EQ(RoundUpToDouble(FromDouble(d)), d) << d;
    EXPECT_EQ(RoundDownToDouble(FromDouble(d)), d) << d;
  }
}

// 1 + 2^-80 lies strictly between 1 and the next double 1 + 2^-52, and
// 1 - 2^-80 strictly between the previous double 1 - 2^-53 and 1.
TEST(ExactDoublesTest, BoundsJustAboveAndBelowADouble) {
  const Rational above = Rational(1) + Pow2(-80);
  const Rational below = Rational(1) - Pow2(-80);
  EXPECT_EQ(RoundUpToDouble(above), 1.0 + 0x1p-52);
  EXPECT_EQ(RoundDownToDouble(above), 1.0);
  EXPECT_EQ(RoundUpToDouble(below), 1.0);
  EXPECT_EQ(RoundDownToDouble(below), 1.0 - 0x1p-53);
  // Nearest rounding takes both to 1.0, which is outside [above, 2] and
  // outside [0, below].
  EXPECT_EQ(ToDouble(above), 1.0);
  EXPECT_EQ(ToDouble(below), 1.0);
  EXPECT_FALSE(ExactDoubleInterval(above, 2).Contains(1.0));
  EXPECT_FALSE(ExactDoubleInterval(0, below).Contains(1.0));
  EXPECT_TRUE(ExactDoubleInterval(below, above).Contains(1.0));
}

// Beyond the double range: no finite double is >= 10^400, every finite one
// is >= -10^400. DBL_MAX + 2^970 is half a unit above DBL_MAX = (2^53 - 1)
// 2^971 (nearest rounding would say infinity); DBL_MAX + 2^960 is nearer
// DBL_MAX. Below the smallest subnormal 2^-1074: 2^-1100 rounds up to it and
// down to 0.
TEST(ExactDoublesTest, HugeAndTinyBounds) {
  const Rational huge = Pow10(400);
  EXPECT_EQ(RoundUpToDouble(huge), kInf);
  EXPECT_EQ(RoundDownToDouble(huge), kMax);
  EXPECT_EQ(RoundUpToDouble(Rational(-huge)), -kMax);
  EXPECT_EQ(RoundDownToDouble(Rational(-huge)), -kInf);
  for (int e : {960, 970}) {
    const Rational just_above_max = FromDouble(kMax) + Pow2(e);
    EXPECT_EQ(RoundUpToDouble(just_above_max), kInf) << e;
    EXPECT_EQ(RoundDownToDouble(just_above_max), kMax) << e;
  }
  EXPECT_EQ(RoundUpToDouble(Pow2(-1100)), kTiny);
  EXPECT_EQ(RoundDownToDouble(Pow2(-1100)), 0.0);
  EXPECT_EQ(RoundUpToDouble(Rational(-Pow2(-1100))), 0.0);
  EXPECT_EQ(RoundDownToDouble(Rational(-Pow2(-1100))), -kTiny);
  EXPECT_FALSE(ExactDoubleInterval(huge, Rational(2) * huge).Contains(kMax));
  EXPECT_TRUE(ExactDoubleInterval(Rational(-huge), huge).Contains(kMax));
  EXPECT_TRUE(ExactDoubleInterval(Rational(-huge), huge).Contains(-kMax));
}

// The double comparison against the rounded ends gives the exact answer,
// checked in rationals (FromDouble(x) against the rational ends) on the
// doubles within 3 units of each end.
TEST(ExactDoublesTest, ContainsIsTheExactComparison) {
  const std::vector<std::pair<Rational, Rational>> intervals = {
      {Rational(1, 3), Rational(2, 3)},
      {Rational(-1, 10), Rational(1, 10)},
      {Rational(1) - Pow2(-80), Rational(1) + Pow2(-80)},
      {Rational(1909, 10000), Rational(42697, 5000)},  // the paper's S
      {Rational(-7, 3), Rational(-7, 3)},              // a point that is no double
      {Rational(5, 4), Rational(5, 4)},                // a point that is one
  };
  int checked = 0;
  for (const auto& [lo, hi] : intervals) {
    const ExactDoubleInterval interval(lo, hi);
    for (const Rational& end : {lo, hi}) {
      double x = ToDouble(end);
      for (int q = 0; q < 3; ++q) x = std::nextafter(x, -kInf);
      for (int q = 0; q < 7; ++q, x = std::nextafter(x, kInf)) {
        const Rational exact = FromDouble(x);
        EXPECT_EQ(interval.Contains(x), lo <= exact && exact <= hi)
            << "x = " << FormatExact(exact) << " in [" << FormatExact(lo) << ", " << FormatExact(hi)
            << "]";
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * 2 * 7);
  EXPECT_FALSE(ExactDoubleInterval(0, 1).Contains(std::nan("")));
}

// The extremes are those of the rationals the doubles are, by hand.
TEST(ExactDoublesTest, RangeOfDoublesIsExact) {
  DoubleRange range;
  EXPECT_TRUE(range.empty());
  for (double d : {0.1, -0.0, 1e300, kTiny, -2.5, 0x1.5555555555555p-2}) range.Add(d);
  EXPECT_FALSE(range.empty());
  EXPECT_EQ(range.lo(), Rational(-5, 2));
  EXPECT_EQ(range.hi(), FromDouble(1e300));
  DoubleRange small;
  small.Add(0.1);
  small.Add(kTiny);
  // 0.1 is the double 3602879701896397/2^55, and the smallest subnormal 2^-1074.
  EXPECT_EQ(small.hi(), Rational(3602879701896397) * Pow2(-55));
  EXPECT_EQ(small.lo(), Pow2(-1074));
}

}  // namespace
}  // namespace dpmsr
