// The exact number reader: a JSON value read by the scenario format's exact
// JSON reader (model/exact_json.h) as a number, from a JSON number or a
// string ("0.3", "1/3", "-2.5e-7"). Every input is accepted or refused with
// an InputError; an accepted number x
//   * formats back exactly: ParseRational(FormatExact(x)) == x;
//   * agrees with an independent decimal reader: when the text is a
//     decimal that the C library's strtod reads whole to a finite double,
//     ToDouble(x) is that double (both round to nearest);
//   * formats to 1..20 significant digits (FormatSignificant) that read
//     back within half a unit of the last digit, unless the value's decimal
//     exponent is beyond what the reader takes (kMaxDecimalExponent).
// Size: exponents beyond kMaxDecimalExponent are refused, so a value's
// digits are bounded by the input's length plus 4000.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_support.h"
#include "model/exact_json.h"
#include "model/rational.h"

namespace {

using dpmsr::Rational;
using dpmsr::fuzz::Check;

Rational Abs(const Rational& x) { return x < 0 ? Rational(-x) : x; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text = dpmsr::fuzz::Text(data, size);
  const std::optional<Rational> value = dpmsr::fuzz::AcceptedOrRefused([&] {
    const nlohmann::json v = dpmsr::internal::ParseExactJson(text, "fuzz.json");
    return dpmsr::internal::ReadRational(v, "number");
  });
  if (!value) return 0;
  const Rational& x = *value;
  const std::string exact = dpmsr::FormatExact(x);
  Check(dpmsr::ParseRational(exact) == x, "FormatExact does not read back: " + exact);

  // The lexeme: the string's content or the number's text, without the
  // JSON quotes and surrounding blanks.
  std::string lexeme(text);
  const size_t first = lexeme.find_first_not_of(" \t\r\n");
  const size_t last = lexeme.find_last_not_of(" \t\r\n");
  lexeme = first == std::string::npos ? "" : lexeme.substr(first, last - first + 1);
  if (lexeme.size() >= 2 && lexeme.front() == '"') lexeme = lexeme.substr(1, lexeme.size() - 2);
  const bool plain = lexeme.find_first_not_of("+-.0123456789eE") == std::string::npos;
  if (plain && !lexeme.empty()) {
    errno = 0;
    char* end = nullptr;
    const double d = std::strtod(lexeme.c_str(), &end);
    if (end == lexeme.c_str() + lexeme.size() && errno == 0 && std::isfinite(d)) {
      Check(dpmsr::ToDouble(x) == d, "ToDouble differs from strtod on " + lexeme + ": " + exact);
    }
  }

  if (x != 0) {
    const int digits = 1 + static_cast<int>(size % 20);
    const std::string rounded = dpmsr::FormatSignificant(x, digits);
    // A display format: its exponent is the value's magnitude, which may
    // exceed what the reader takes in scientific notation ("108.1e4000" is
    // 1.081e+4002); then the reader refuses it for its exponent.
    const size_t e = rounded.find('e');
    const int exponent = e == std::string::npos ? 0 : std::stoi(rounded.substr(e + 1));
    if (std::abs(exponent) > dpmsr::kMaxDecimalExponent) return 0;
    const Rational back = dpmsr::ParseRational(rounded);
    // Half a unit of the last digit is at most |x| 10^(1 - digits) / 2.
    Rational unit = 1;
    for (int q = 1; q < digits; ++q) unit /= 10;
    Check(Abs(back - x) * 2 <= Abs(x) * unit,
          "FormatSignificant(" + std::to_string(digits) + ") is off: " + rounded + " for " + exact);
  }
  return 0;
}
