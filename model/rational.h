// Exact rationals (GMP) and their text forms. Every number a user gives is
// read exactly: "0.3" is 3/10, "1/3" is 1/3, "-1.5e-3" is -3/2000; nothing
// passes through a double.
#ifndef DPMSR_MODEL_RATIONAL_H_
#define DPMSR_MODEL_RATIONAL_H_

#include <string>
#include <string_view>
#include <type_traits>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/gmp.hpp>

namespace dpmsr {

// Expression templates are off so that `auto` never captures an unevaluated
// expression, and Eigen sees an ordinary value type.
using Rational = boost::multiprecision::number<boost::multiprecision::gmp_rational,
                                               boost::multiprecision::et_off>;
using BigInt =
    boost::multiprecision::number<boost::multiprecision::gmp_int, boost::multiprecision::et_off>;

// Largest |exponent| accepted in scientific notation; 1e100000 would already
// be a 40 KB integer, which is never what a scenario means.
inline constexpr int kMaxDecimalExponent = 4000;

// The longest text of a number ParseRational reads: a million digits
// (415 KB of GMP limbs) is far beyond any exact value a scenario holds, and
// reading it takes a few milliseconds.
inline constexpr size_t kMaxNumberChars = 1'000'000;

// Parses an exact rational: [sign] digits [. digits] [e|E [sign] digits],
// or [sign] digits / digits. Throws std::invalid_argument saying what is
// wrong with `text` (empty, longer than kMaxNumberChars, not a number,
// "nan"/"inf", zero denominator, exponent beyond kMaxDecimalExponent),
// quoting it as its Excerpt (model/input_error.h).
Rational ParseRational(std::string_view text);

// "p/q" in lowest terms with q > 0, or "p" when q == 1.
std::string FormatExact(const Rational& value);

// `digits` significant digits, correctly rounded (ties away from zero), in
// plain notation when the exponent is in [-6, 21) and scientific otherwise,
// e.g. 0.19090000, 8.5394000, 1.0000000e+30. Requires digits >= 1.
std::string FormatSignificant(const Rational& value, int digits);

// The nearest double, rounded to nearest (for the double engine and plots).
double ToDouble(const Rational& value);

// The exact value of a finite double (every double is a dyadic rational).
Rational FromDouble(double value);

// The long double truncated toward zero from `value`: within one unit in the
// last place of it (the forward error bound counts a conversion as two
// roundings). Infinite beyond the range; subnormal results may round.
long double ToLongDouble(const Rational& value);

// The exact value of a finite long double.
Rational FromLongDouble(long double value);

// A binary floating type with a 192-bit mantissa and the exponent range
// of the x87 long double, every operation correctly rounded (Boost's
// cpp_bin_float): for the certified runs' finest tier.
using WideFloat = boost::multiprecision::number<
    boost::multiprecision::cpp_bin_float<192, boost::multiprecision::digit_base_2, void, int,
                                         -16382, 16383>,
    boost::multiprecision::et_off>;

// The conversions for a floating type Float (double, long double or
// WideFloat), for code written once over them: ToFloat within one unit in
// the last place (WideFloat: rounded to nearest), FromFloat exact.
template <typename Float>
Float ToFloat(const Rational& value) {
  if constexpr (std::is_same_v<Float, long double>) {
    return ToLongDouble(value);
  } else if constexpr (std::is_same_v<Float, WideFloat>) {
    return WideFloat(value);
  } else {
    static_assert(std::is_same_v<Float, double>);
    return ToDouble(value);
  }
}
inline Rational FromFloat(double value) { return FromDouble(value); }
inline Rational FromFloat(long double value) { return FromLongDouble(value); }
inline Rational FromFloat(const WideFloat& value) { return Rational(value); }

// Bits of the numerator plus bits of the denominator of the reduced value.
size_t BitLength(const Rational& value);

}  // namespace dpmsr

#endif  // DPMSR_MODEL_RATIONAL_H_
