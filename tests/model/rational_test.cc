// Unit tests of model/rational.h: exact parsing, exact and significant-digit
// formatting, conversion to and from double, bit length. Every expected
// value is worked out by hand in the comments.
#include "model/rational.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace dpmsr {
namespace {

using ::testing::HasSubstr;

Rational Q(long p, long q = 1) { return Rational(BigInt(p), BigInt(q)); }

BigInt Pow10(int e) {
  BigInt r = 1;
  for (int k = 0; k < e; ++k) r *= 10;
  return r;
}

// ---------------------------------------------------------------- parsing

TEST(ParseRationalTest, DecimalIsExactNotTheNearestDouble) {
  EXPECT_EQ(ParseRational("0.3"), Q(3, 10));
  EXPECT_NE(ParseRational("0.3"), FromDouble(0.3));  // 0.3 is not a double
  EXPECT_EQ(ParseRational("3.67"), Q(367, 100));
  EXPECT_EQ(ParseRational("2.5"), Q(5, 2));
  EXPECT_EQ(ParseRational("-1.25"), Q(-5, 4));
}

TEST(ParseRationalTest, LeadingZerosAreDecimalNotOctal) {
  // gmp_int's string constructor reads a leading 0 as octal: "025" would be
  // 21. The parser must use base 10 for every digit string.
  EXPECT_EQ(ParseRational("0.25"), Q(1, 4));
  EXPECT_EQ(ParseRational("0.9"), Q(9, 10));
  EXPECT_EQ(ParseRational("0.19"), Q(19, 100));
  EXPECT_EQ(ParseRational("010"), Q(10));
  EXPECT_EQ(ParseRational("08"), Q(8));
  EXPECT_EQ(ParseRational("007/010"), Q(7, 10));
  EXPECT_EQ(ParseRational("0.0625e01"), Q(5, 8));  // 0.625
  EXPECT_EQ(ParseRational("1e08"), Q(100000000));
}

TEST(ParseRationalTest, Fractions) {
  EXPECT_EQ(ParseRational("1/3"), Q(1, 3));
  EXPECT_EQ(ParseRational("-1/3"), Q(-1, 3));
  EXPECT_EQ(ParseRational("+2/4"), Q(1, 2));  // reduced
  EXPECT_EQ(ParseRational("6/3"), Q(2));
  EXPECT_EQ(ParseRational("0/7"), Q(0));
}

TEST(ParseRationalTest, IntegersAndSigns) {
  EXPECT_EQ(ParseRational("-5"), Q(-5));
  EXPECT_EQ(ParseRational("+2"), Q(2));
  EXPECT_EQ(ParseRational("0"), Q(0));
  EXPECT_EQ(ParseRational("-0"), Q(0));
  // Beyond 64 bits: 2^64 = 18446744073709551616.
  BigInt two64 = 1;
  two64 <<= 64;
  EXPECT_EQ(ParseRational("18446744073709551616"), Rational(two64));
}

TEST(ParseRationalTest, ScientificNotation) {
  EXPECT_EQ(ParseRational("1.5e-3"), Q(3, 2000));  // 15 / 10^4
  EXPECT_EQ(ParseRational("-1.5e-3"), Q(-3, 2000));
  EXPECT_EQ(ParseRational("1E2"), Q(100));
  EXPECT_EQ(ParseRational("1e+2"), Q(100));
  EXPECT_EQ(ParseRational("2.5e1"), Q(25));
  EXPECT_EQ(ParseRational("25e-1"), Q(5, 2));
  EXPECT_EQ(ParseRational("1e0"), Q(1));
  // The largest exponent allowed is kMaxDecimalExponent (4000).
  EXPECT_EQ(ParseRational("1e4000"), Rational(Pow10(4000)));
  EXPECT_EQ(ParseRational("1e-4000"), Rational(BigInt(1), Pow10(4000)));
}

TEST(ParseRationalTest, PointWithDigitsOnOneSideOnly) {
  // The grammar allows digits on either side of the point to be empty, not
  // both: ".5" is 1/2 and "5." is 5.
  EXPECT_EQ(ParseRational(".5"), Q(1, 2));
  EXPECT_EQ(ParseRational("-.5"), Q(-1, 2));
  EXPECT_EQ(ParseRational("5."), Q(5));
  EXPECT_EQ(ParseRational(".5e1"), Q(5));
}

void ExpectRejected(const std::string& text, const std::string& why) {
  try {
    ParseRational(text);
    ADD_FAILURE() << "\"" << text << "\" was accepted";
  } catch (const std::invalid_argument& e) {
    // The message quotes the text and says what is wrong.
    EXPECT_THAT(e.what(), HasSubstr("\"" + text + "\"")) << text;
    EXPECT_THAT(e.what(), HasSubstr(why)) << text;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "\"" << text << "\" threw something other than invalid_argument: " << e.what();
  }
}

TEST(ParseRationalTest, RejectsMalformedText) {
  ExpectRejected("", "empty");
  ExpectRejected("abc", "bad digits");
  ExpectRejected("1.2.3", "bad digits after the point");
  ExpectRejected(" 1", "bad digits");
  ExpectRejected("1 ", "bad digits");
  ExpectRejected("1/-2", "p/q");
  ExpectRejected("1/2/3", "p/q");
  ExpectRejected("1.5/2", "p/q");
  ExpectRejected("/3", "p/q");
  ExpectRejected("3/", "p/q");
  ExpectRejected("-", "no digits");
  ExpectRejected(".", "no digits");
  ExpectRejected("e5", "no digits");
  ExpectRejected("1e", "the exponent is empty");
  ExpectRejected("1e+", "bad exponent");
  ExpectRejected("1e2.5", "bad exponent");
  ExpectRejected("+-1", "bad digits");
  ExpectRejected("0x10", "bad digits");
}

TEST(ParseRationalTest, RejectsZeroDenominator) {
  ExpectRejected("1/0", "the denominator is zero");
  ExpectRejected("0/0", "the denominator is zero");
  ExpectRejected("1/000", "the denominator is zero");
}

TEST(ParseRationalTest, RejectsNonFinite) {
  for (const char* text : {"nan", "NaN", "-nan", "inf", "+inf", "-inf", "Infinity", "-Infinity"}) {
    ExpectRejected(text, "non-finite");
  }
}

TEST(ParseRationalTest, RejectsHugeExponents) {
  ExpectRejected("1e99999", "exceeds 4000");
  ExpectRejected("1e-99999", "exceeds 4000");
  ExpectRejected("1e4001", "exceeds 4000");
  ExpectRejected("1e99999999999999999999", "exceeds 4000");
}

// ------------------------------------------------------------ FormatExact

TEST(FormatExactTest, ReducedFractionsAndIntegers) {
  EXPECT_EQ(FormatExact(Q(6, 4)), "3/2");
  EXPECT_EQ(FormatExact(Q(-6, 4)), "-3/2");
  EXPECT_EQ(FormatExact(Q(3, -4)), "-3/4");  // the sign goes to the numerator
  EXPECT_EQ(FormatExact(Q(10, 2)), "5");     // no "/1"
  EXPECT_EQ(FormatExact(Q(-7)), "-7");
  EXPECT_EQ(FormatExact(Q(0, 5)), "0");
  EXPECT_EQ(FormatExact(ParseRational("0.3")), "3/10");
  EXPECT_EQ(FormatExact(ParseRational("1.5e-3")), "3/2000");
}

TEST(FormatExactTest, RoundTripsThroughParseRational) {
  for (const Rational& r : {Q(1, 3), Q(-22, 7), Q(0), Q(123456789, 1000), Q(-1)}) {
    EXPECT_EQ(ParseRational(FormatExact(r)), r) << FormatExact(r);
  }
}

// ------------------------------------------------------ FormatSignificant

TEST(FormatSignificantTest, PlainNotation) {
  EXPECT_EQ(FormatSignificant(Q(1909, 10000), 8), "0.19090000");
  EXPECT_EQ(FormatSignificant(Q(42697, 5000), 8), "8.5394000");  // 8.5394
  EXPECT_EQ(FormatSignificant(Q(1, 3), 5), "0.33333");
  EXPECT_EQ(FormatSignificant(Q(2, 3), 5), "0.66667");
  EXPECT_EQ(FormatSignificant(Q(-2, 3), 5), "-0.66667");
  EXPECT_EQ(FormatSignificant(Q(5, 2), 8), "2.5000000");
  EXPECT_EQ(FormatSignificant(Q(-5), 8), "-5.0000000");
  EXPECT_EQ(FormatSignificant(Q(10), 8), "10.000000");
  EXPECT_EQ(FormatSignificant(Q(12345), 3), "12300");  // integer part padded
  EXPECT_EQ(FormatSignificant(Q(12345), 5), "12345");
  EXPECT_EQ(FormatSignificant(Q(12345), 6), "12345.0");
  EXPECT_EQ(FormatSignificant(Q(1, 1000), 2), "0.0010");
}

TEST(FormatSignificantTest, RoundingCarriesIntoANewDigit) {
  EXPECT_EQ(FormatSignificant(Q(9995, 1000), 3), "10.0");  // 9.995 -> 10.0
  EXPECT_EQ(FormatSignificant(Q(-9995, 1000), 3), "-10.0");
  EXPECT_EQ(FormatSignificant(Q(999999, 1000000), 3), "1.00");  // 0.999999
  EXPECT_EQ(FormatSignificant(Q(9996, 10000), 3), "1.00");      // 0.9996
  EXPECT_EQ(FormatSignificant(Q(95), 1), "100");                // 9.5e1 -> 1e2, plain
  // Just below the tie: no carry.
  EXPECT_EQ(FormatSignificant(Q(99949, 10000), 3), "9.99");  // 9.9949
}

TEST(FormatSignificantTest, TiesGoAwayFromZero) {
  EXPECT_EQ(FormatSignificant(Q(1, 8), 2), "0.13");  // 0.125
  EXPECT_EQ(FormatSignificant(Q(-1, 8), 2), "-0.13");
  EXPECT_EQ(FormatSignificant(Q(5, 2), 1), "3");  // 2.5
  EXPECT_EQ(FormatSignificant(Q(-5, 2), 1), "-3");
  EXPECT_EQ(FormatSignificant(Q(7, 2), 1), "4");     // not round-half-even
  EXPECT_EQ(FormatSignificant(Q(3, 8), 2), "0.38");  // 0.375
  // Just below a tie rounds down: 0.1249999 -> 0.12.
  EXPECT_EQ(FormatSignificant(Q(1249999, 10000000), 2), "0.12");
}

TEST(FormatSignificantTest, ScientificForTinyAndHugeValues) {
  // Plain notation for exponents in [-6, 21), scientific otherwise.
  EXPECT_EQ(FormatSignificant(Rational(Pow10(30)), 8), "1.0000000e+30");
  EXPECT_EQ(FormatSignificant(Rational(-Pow10(30)), 8), "-1.0000000e+30");
  EXPECT_EQ(FormatSignificant(Rational(BigInt(1), Pow10(7)), 3), "1.00e-07");
  EXPECT_EQ(FormatSignificant(Rational(BigInt(-15), Pow10(11)), 2), "-1.5e-10");
  EXPECT_EQ(FormatSignificant(Rational(Pow10(100)), 1), "1e+100");
  EXPECT_EQ(FormatSignificant(Rational(Pow10(21)), 3), "1.00e+21");
  EXPECT_EQ(FormatSignificant(Rational(BigInt(1), Pow10(6)), 3), "0.00000100");
  EXPECT_EQ(FormatSignificant(Rational(Pow10(20)), 3), "100000000000000000000");
  // 1/3 * 10^-9 = 3.333...e-10.
  EXPECT_EQ(FormatSignificant(Rational(BigInt(1), BigInt(3) * Pow10(9)), 4), "3.333e-10");
  // Rounding can carry into the exponent: 9.9995e-8 -> 1.000e-07.
  EXPECT_EQ(FormatSignificant(Rational(BigInt(99995), Pow10(12)), 4), "1.000e-07");
}

TEST(FormatSignificantTest, Zero) {
  EXPECT_EQ(FormatSignificant(Q(0), 1), "0");
  EXPECT_EQ(FormatSignificant(Q(0), 3), "0.00");
  EXPECT_EQ(FormatSignificant(Q(0), 8), "0.0000000");
}

TEST(FormatSignificantTest, RejectsDigitsBelowOne) {
  EXPECT_THROW(FormatSignificant(Q(1), 0), std::invalid_argument);
  EXPECT_THROW(FormatSignificant(Q(1), -3), std::invalid_argument);
}

// ------------------------------------------------- FromDouble / ToDouble

TEST(DoubleConversionTest, DyadicValuesAreExact) {
  EXPECT_EQ(FromDouble(0.5), Q(1, 2));
  EXPECT_EQ(FromDouble(-0.375), Q(-3, 8));
  EXPECT_EQ(FromDouble(3.0), Q(3));
  EXPECT_EQ(FromDouble(0.0), Q(0));
  EXPECT_EQ(FromDouble(-0.0), Q(0));
  EXPECT_EQ(FromDouble(1024.0), Q(1024));
  BigInt two60 = 1;
  two60 <<= 60;
  EXPECT_EQ(FromDouble(std::ldexp(1.0, 60)), Rational(two60));
  EXPECT_EQ(FromDouble(std::ldexp(1.0, -60)), Rational(BigInt(1), two60));
  // The double nearest 0.1 is 3602879701896397 / 2^55.
  BigInt two55 = 1;
  two55 <<= 55;
  EXPECT_EQ(FromDouble(0.1), Rational(BigInt(3602879701896397LL), two55));
  // The smallest subnormal, 2^-1074.
  BigInt two1074 = 1;
  two1074 <<= 1074;
  EXPECT_EQ(FromDouble(std::numeric_limits<double>::denorm_min()), Rational(BigInt(1), two1074));
}

// ------------------------------------------- FromLongDouble / ToLongDouble

TEST(LongDoubleConversionTest, DyadicValuesAreExactBeyondADouble) {
  EXPECT_EQ(FromLongDouble(0.5L), Q(1, 2));
  EXPECT_EQ(FromLongDouble(-0.375L), Q(-3, 8));
  EXPECT_EQ(FromLongDouble(0.0L), Q(0));
  // 1 + 2^-63 has a 64-bit mantissa: a long double (x87) holds it, a
  // double does not.
  BigInt two63 = 1;
  two63 <<= 63;
  const Rational fine = 1 + Rational(BigInt(1), two63);
  if (std::numeric_limits<long double>::digits >= 64) {
    EXPECT_EQ(FromLongDouble(1.0L + std::ldexp(1.0L, -63)), fine);
    EXPECT_EQ(ToLongDouble(fine), 1.0L + std::ldexp(1.0L, -63));
  }
  EXPECT_THROW(FromLongDouble(std::numeric_limits<long double>::infinity()), std::invalid_argument);
}

TEST(LongDoubleConversionTest, RoundTrip) {
  for (long double d :
       {0.5L, -0.375L, 3.0L, 0.0L, 1e300L, -1e-300L, 0.1L, 1.0L / 3.0L,
        std::numeric_limits<long double>::max(), std::numeric_limits<long double>::min()}) {
    EXPECT_EQ(ToLongDouble(FromLongDouble(d)), d) << static_cast<double>(d);
  }
}

// Truncated toward zero: within one unit in the last place, at or below
// the value in magnitude, and finer than the nearest double.
TEST(LongDoubleConversionTest, ToLongDoubleIsWithinOneUnitInTheLastPlace) {
  constexpr int kDigits = std::numeric_limits<long double>::digits;
  for (const Rational& q : {Q(1, 3), Q(-2, 3), Q(10, 7), Q(367, 100), Q(1, 1000000007),
                            Rational(ParseRational("123456789.123456789"))}) {
    const long double d = ToLongDouble(q);
    const Rational got = FromLongDouble(d);
    int e = 0;
    std::frexp(d, &e);
    const Rational ulp = FromLongDouble(std::ldexp(1.0L, e - kDigits));
    const Rational error = q > got ? Rational(q - got) : Rational(got - q);
    EXPECT_LT(error, ulp) << FormatExact(q);
    EXPECT_LE(got < 0 ? Rational(-got) : got, q < 0 ? Rational(-q) : q) << FormatExact(q);
    if (kDigits > 53) {
      const Rational nearest_double = FromDouble(ToDouble(q));
      const Rational double_error =
          q > nearest_double ? Rational(q - nearest_double) : Rational(nearest_double - q);
      EXPECT_LT(error, double_error) << FormatExact(q);
    }
  }
}

TEST(DoubleConversionTest, RoundTrip) {
  for (double d : {0.5, -0.375, 3.0, 0.0, 1e300, -1e-300, 0.1, 1.0 / 3.0,
                   std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()}) {
    EXPECT_EQ(ToDouble(FromDouble(d)), d) << d;
  }
  EXPECT_EQ(ToDouble(Q(-3, 8)), -0.375);
  EXPECT_EQ(ToDouble(Q(5, 2)), 2.5);
}

TEST(DoubleConversionTest, ToDoubleRoundsToNearest) {
  // 1/10 lies between two doubles; the nearest is 0.1 (which is above 1/10),
  // so truncation would give the wrong one.
  EXPECT_EQ(ToDouble(Q(1, 10)), 0.1);
  EXPECT_EQ(ToDouble(Q(3, 10)), 0.3);
  EXPECT_EQ(ToDouble(Q(-1, 10)), -0.1);
  EXPECT_EQ(ToDouble(Q(1, 3)), 1.0 / 3.0);
}

TEST(DoubleConversionTest, FromDoubleRejectsNonFinite) {
  EXPECT_THROW(FromDouble(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(FromDouble(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(FromDouble(-std::numeric_limits<double>::infinity()), std::invalid_argument);
}

// -------------------------------------------------------------- BitLength

TEST(BitLengthTest, HandExamples) {
  EXPECT_EQ(BitLength(Q(0)), 1u);          // 0 bits + 1 bit for the denominator 1
  EXPECT_EQ(BitLength(Q(1)), 2u);          // 1 + 1
  EXPECT_EQ(BitLength(Q(5, 3)), 5u);       // 101 (3) + 11 (2)
  EXPECT_EQ(BitLength(Q(-7, 8)), 7u);      // 111 (3) + 1000 (4), sign ignored
  EXPECT_EQ(BitLength(Q(6, 4)), 4u);       // reduced: 3/2 -> 2 + 2
  EXPECT_EQ(BitLength(Q(255, 256)), 17u);  // 8 + 9
  BigInt two100 = 1;
  two100 <<= 100;
  EXPECT_EQ(BitLength(Rational(BigInt(1), two100)), 102u);  // 1 + 101
}

}  // namespace
}  // namespace dpmsr
