#include "model/rational.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {
namespace {

BigInt Pow10(int e) {
  BigInt result = 1;
  BigInt base = 10;
  // Square-and-multiply: e is at most a few thousand.
  for (unsigned k = static_cast<unsigned>(e); k != 0; k >>= 1) {
    if (k & 1U) result *= base;
    base *= base;
  }
  return result;
}

// Base 10 always: BigInt's string constructor would read "0606" as octal.
BigInt Decimal(std::string_view digits) {
  BigInt out;
  mpz_set_str(out.backend().data(), std::string(digits).c_str(), 10);
  return out;
}

bool IsDigits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

[[noreturn]] void Reject(std::string_view text, std::string_view why) {
  throw std::invalid_argument(fmt::format("\"{}\" is not an exact number: {}", Excerpt(text), why));
}

}  // namespace

Rational ParseRational(std::string_view text) {
  if (text.empty()) Reject(text, "it is empty");
  if (text.size() > kMaxNumberChars) {
    Reject(text, fmt::format("longer than {} characters", kMaxNumberChars));
  }
  std::string_view body = text;
  bool negative = false;
  if (body.front() == '+' || body.front() == '-') {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  std::string lower;
  for (char c : body) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "nan" || lower == "inf" || lower == "infinity") {
    Reject(text, "non-finite values are not allowed");
  }
  if (size_t slash = body.find('/'); slash != std::string_view::npos) {
    std::string_view p = body.substr(0, slash), q = body.substr(slash + 1);
    if (!IsDigits(p) || !IsDigits(q)) Reject(text, "expected p/q with integers p and q > 0");
    const BigInt den = Decimal(q);
    if (den == 0) Reject(text, "the denominator is zero");
    Rational value(Decimal(p), den);
    return negative ? Rational(-value) : value;
  }
  std::string_view mantissa = body, exponent;
  if (size_t e = body.find_first_of("eE"); e != std::string_view::npos) {
    mantissa = body.substr(0, e);
    exponent = body.substr(e + 1);
    if (exponent.empty()) Reject(text, "the exponent is empty");
  }
  std::string_view int_part = mantissa, frac_part;
  if (size_t dot = mantissa.find('.'); dot != std::string_view::npos) {
    int_part = mantissa.substr(0, dot);
    frac_part = mantissa.substr(dot + 1);
    if (!frac_part.empty() && !IsDigits(frac_part)) Reject(text, "bad digits after the point");
  }
  if (int_part.empty() && frac_part.empty()) Reject(text, "no digits");
  if (!int_part.empty() && !IsDigits(int_part)) Reject(text, "bad digits");
  int exp10 = 0;
  if (!exponent.empty()) {
    bool exp_negative = false;
    if (exponent.front() == '+' || exponent.front() == '-') {
      exp_negative = exponent.front() == '-';
      exponent.remove_prefix(1);
    }
    if (!IsDigits(exponent)) Reject(text, "bad exponent");
    if (exponent.size() > 6 || std::stoi(std::string(exponent)) > kMaxDecimalExponent) {
      Reject(text, fmt::format("the exponent exceeds {} in magnitude", kMaxDecimalExponent));
    }
    exp10 = std::stoi(std::string(exponent));
    if (exp_negative) exp10 = -exp10;
  }
  std::string digits = std::string(int_part) + std::string(frac_part);
  exp10 -= static_cast<int>(frac_part.size());
  const BigInt num = Decimal(digits.empty() ? std::string("0") : digits);
  Rational value = exp10 >= 0 ? Rational(BigInt(num * Pow10(exp10))) : Rational(num, Pow10(-exp10));
  return negative ? Rational(-value) : value;
}

std::string FormatExact(const Rational& value) {
  const BigInt num = numerator(value);
  const BigInt den = denominator(value);
  if (den == 1) return num.str();
  return num.str() + "/" + den.str();
}

std::string FormatSignificant(const Rational& value, int digits) {
  if (digits < 1) throw std::invalid_argument(fmt::format("digits must be >= 1, got {}", digits));
  if (value == 0) {
    return digits == 1 ? std::string("0") : "0." + std::string(digits - 1, '0');
  }
  const bool negative = value < 0;
  const Rational magnitude = negative ? Rational(-value) : value;
  // Find e with 10^e <= magnitude < 10^(e+1), starting from a bit estimate.
  const BigInt num = numerator(magnitude);
  const BigInt den = denominator(magnitude);
  long e = static_cast<long>(std::floor(
      (static_cast<double>(msb(num)) - static_cast<double>(msb(den))) * 0.30102999566398120));
  auto scaled = [&](long exp) {  // magnitude / 10^exp
    return exp >= 0 ? Rational(magnitude / Rational(Pow10(static_cast<int>(exp))))
                    : Rational(magnitude * Rational(Pow10(static_cast<int>(-exp))));
  };
  while (scaled(e) >= 10) ++e;
  while (scaled(e) < 1) --e;
  // m = round(magnitude * 10^(digits-1-e)), ties away from zero.
  Rational shifted = scaled(e - (digits - 1));
  BigInt m = numerator(shifted) / denominator(shifted);
  Rational remainder = shifted - Rational(m);
  if (remainder * 2 >= 1) ++m;
  if (m == Pow10(digits)) {  // rounding carried into a new digit: 9.99 -> 10.0
    m /= 10;
    ++e;
  }
  std::string d = m.str();
  std::string out = negative ? "-" : "";
  if (e >= -6 && e < 21) {
    if (e >= 0) {
      if (static_cast<long>(d.size()) <= e + 1) {
        out += d + std::string(e + 1 - d.size(), '0');
      } else {
        out += d.substr(0, e + 1) + "." + d.substr(e + 1);
      }
    } else {
      out += "0." + std::string(-e - 1, '0') + d;
    }
  } else {
    out += d.substr(0, 1);
    if (d.size() > 1) out += "." + d.substr(1);
    out += fmt::format("e{}{:02d}", e < 0 ? '-' : '+', std::labs(e));
  }
  return out;
}

double ToDouble(const Rational& value) { return value.convert_to<double>(); }

Rational FromDouble(double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("{} is not finite", value));
  }
  int exp = 0;
  const double frac = std::frexp(value, &exp);
  // frac * 2^53 is an integer for every double.
  BigInt mantissa(static_cast<long long>(std::ldexp(frac, 53)));
  exp -= 53;
  BigInt power = 1;
  power <<= std::abs(exp);
  return exp >= 0 ? Rational(BigInt(mantissa * power)) : Rational(mantissa, power);
}

long double ToLongDouble(const Rational& value) {
  constexpr int kDigits = std::numeric_limits<long double>::digits;
  static_assert(kDigits <= 64, "the mantissa is taken as a 64-bit integer");
  if (value == 0) return 0;
  const BigInt num = abs(numerator(value));
  const BigInt den = denominator(value);
  // q = floor(num / den * 2^-e) with 2^(kDigits - 1) <= q < 2^kDigits:
  // the first guess of e is off by at most one.
  int64_t e = static_cast<int64_t>(msb(num)) - static_cast<int64_t>(msb(den)) - (kDigits - 1);
  auto quotient = [&](int64_t shift) {
    return shift >= 0 ? BigInt(num / (den << static_cast<unsigned>(shift)))
                      : BigInt((num << static_cast<unsigned>(-shift)) / den);
  };
  BigInt q = quotient(e);
  if (msb(q) < static_cast<unsigned>(kDigits - 1)) q = quotient(--e);
  const long double magnitude = std::ldexp(static_cast<long double>(q.convert_to<uint64_t>()),
                                           static_cast<int>(std::clamp<int64_t>(e, -70000, 70000)));
  return value < 0 ? -magnitude : magnitude;
}

Rational FromLongDouble(long double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("{} is not finite", static_cast<double>(value)));
  }
  constexpr int kDigits = std::numeric_limits<long double>::digits;
  int exp = 0;
  const long double frac = std::frexp(value, &exp);
  // |frac| * 2^kDigits is an integer below 2^64 for every long double.
  const long double scaled = std::ldexp(std::fabs(frac), kDigits);
  BigInt mantissa(static_cast<unsigned long long>(scaled));
  if (value < 0) mantissa = -mantissa;
  exp -= kDigits;
  BigInt power = 1;
  power <<= std::abs(exp);
  return exp >= 0 ? Rational(BigInt(mantissa * power)) : Rational(mantissa, power);
}

size_t BitLength(const Rational& value) {
  const BigInt num = numerator(value);
  const BigInt den = denominator(value);
  return (num == 0 ? 0 : msb(abs(num)) + 1) + msb(den) + 1;
}

}  // namespace dpmsr
