#include "trajectory/exact_doubles.h"

#include <cmath>

namespace dpmsr {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();

// A finite double within a few units in the last place of `value`, or
// +-DBL_MAX beyond the range: where the searches below start.
double Start(const Rational& value) {
  const double d = ToDouble(value);
  if (std::isfinite(d)) return d;
  return value > 0 ? kMax : -kMax;
}

}  // namespace

double RoundUpToDouble(const Rational& value) {
  double d = Start(value);
  // Up until d >= value (at most a step or two from a near start) ...
  while (FromDouble(d) < value) {
    if (d == kMax) return kInfinity;
    d = std::nextafter(d, kInfinity);
  }
  // ... then down while the next double below is still >= value.
  while (d > -kMax && FromDouble(std::nextafter(d, -kInfinity)) >= value) {
    d = std::nextafter(d, -kInfinity);
  }
  return d;
}

double RoundDownToDouble(const Rational& value) {
  double d = Start(value);
  while (FromDouble(d) > value) {
    if (d == -kMax) return -kInfinity;
    d = std::nextafter(d, -kInfinity);
  }
  while (d < kMax && FromDouble(std::nextafter(d, kInfinity)) <= value) {
    d = std::nextafter(d, kInfinity);
  }
  return d;
}

}  // namespace dpmsr
