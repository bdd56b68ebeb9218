// Doubles judged exactly against rationals, with double comparisons alone.
//
// Every finite double is a rational, so "lo <= x" for a rational lo and a
// double x has an exact answer. Rounding lo once, upwards, to the smallest
// double lo_d >= lo makes the double comparison lo_d <= x give that answer
// for every finite double x: if lo <= x, then x is a double >= lo, so
// lo_d <= x by minimality; if lo_d <= x, then lo <= lo_d <= x. Likewise
// downwards for an upper bound. Round-to-nearest (ToDouble) would not do:
// the nearest double to 1/3 is below 1/3, so it would count it inside
// [1/3, 1].
//
// And the least or greatest of some doubles, found by double comparisons,
// is exactly the least or greatest of the rationals they are: only that
// one double need be converted (FromDouble) to give the exact extreme.
#ifndef DPMSR_TRAJECTORY_EXACT_DOUBLES_H_
#define DPMSR_TRAJECTORY_EXACT_DOUBLES_H_

#include <algorithm>
#include <limits>

#include "model/rational.h"

namespace dpmsr {

// The smallest double >= value; +infinity when value > DBL_MAX.
double RoundUpToDouble(const Rational& value);
// The largest double <= value; -infinity when value < -DBL_MAX.
double RoundDownToDouble(const Rational& value);

// The interval [lo, hi] with rational ends, for exact membership tests of
// finite doubles at the cost of two double comparisons.
class ExactDoubleInterval {
 public:
  ExactDoubleInterval(const Rational& lo, const Rational& hi)
      : lo_(RoundUpToDouble(lo)), hi_(RoundDownToDouble(hi)) {}

  // lo <= x <= hi in exact arithmetic, for every finite double x (see the
  // file comment); false for NaN.
  bool Contains(double x) const { return lo_ <= x && x <= hi_; }
  // The ends as rounded: the smallest double >= lo, the largest <= hi.
  double lo() const { return lo_; }
  double hi() const { return hi_; }

 private:
  double lo_, hi_;
};

// The least and the greatest of the finite doubles added, exact.
class DoubleRange {
 public:
  void Add(double x) {
    lo_ = std::min(lo_, x);
    hi_ = std::max(hi_, x);
  }
  bool empty() const { return lo_ > hi_; }
  // Require !empty().
  Rational lo() const { return FromDouble(lo_); }
  Rational hi() const { return FromDouble(hi_); }

 private:
  double lo_ = std::numeric_limits<double>::infinity();
  double hi_ = -std::numeric_limits<double>::infinity();
};

}  // namespace dpmsr

#endif  // DPMSR_TRAJECTORY_EXACT_DOUBLES_H_
