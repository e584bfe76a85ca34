#pragma once
// A rigorous interval of doubles: every operation returns an interval that contains the exact
// real result for every choice of reals in the operands (outward rounding).
//
// It wraps boost::numeric::interval with the rounded_arith_opp policy (upward rounding mode
// set by fesetround, the lower bound obtained as -((-a) op b)) and save_state, so the caller's
// rounding mode is restored after each operation. All operations are defined out of line in
// interval.cpp, which is compiled with -frounding-math: a translation unit compiled without
// that flag (tests, benchmarks) cannot constant-fold or reorder them across the mode switch.
#include <string>

#include "exact/rational.h"

namespace pbound {

class Interval {
 public:
  Interval() : lo_(0), hi_(0) {}
  Interval(double x) : lo_(x), hi_(x) {}  // NOLINT: doubles are exact points
  Interval(double lo, double hi);         // precondition lo <= hi (checked)
  // The smallest double interval containing q (both ends exact when q is a double).
  static Interval enclose(const Rational& q);
  static Interval whole();

  double lo() const { return lo_; }
  double hi() const { return hi_; }
  double mid() const { return 0.5 * lo_ + 0.5 * hi_; }
  bool contains(const Rational& q) const;  // exact comparison
  bool contains_zero() const { return lo_ <= 0 && 0 <= hi_; }

  friend Interval operator+(const Interval& a, const Interval& b);
  friend Interval operator-(const Interval& a, const Interval& b);
  friend Interval operator-(const Interval& a);
  friend Interval operator*(const Interval& a, const Interval& b);
  friend Interval operator/(const Interval& a, const Interval& b);  // whole line if 0 in b
  Interval& operator+=(const Interval& b) { return *this = *this + b; }
  Interval& operator-=(const Interval& b) { return *this = *this - b; }
  Interval& operator*=(const Interval& b) { return *this = *this * b; }
  Interval& operator/=(const Interval& b) { return *this = *this / b; }

 private:
  double lo_, hi_;
};

Interval hull(const Interval& a, const Interval& b);
// Empty intersections are reported by returning false.
bool intersect(const Interval& a, const Interval& b, Interval& out);
Interval sqrt(const Interval& a);  // precondition a.lo() >= 0
Interval abs(const Interval& a);
// An enclosure of g^(-alpha) for g > 0 and rational alpha = m/q > 0: (g^m)^(1/q) and its
// reciprocal in MPFR, each step rounded in the direction that keeps the end a bound.
Interval pow_neg_rational(const Interval& g, const Rational& alpha);
std::string to_string(const Interval& a);

}  // namespace pbound
