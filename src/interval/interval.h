#pragma once
// A rigorous interval of doubles: every operation returns an interval that contains the exact
// real result for every choice of reals in the operands (outward rounding).
//
// It wraps boost::numeric::interval with the WidenedRounding policy (interval/widened_rounding.h):
// each end is computed in round-to-nearest and moved one double outward, so no operation
// switches the FPU's rounding mode and the operations can be inlined (a compiler folding them
// at compile time rounds to nearest too, as the policy assumes).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <boost/numeric/interval/checking.hpp>
#include <boost/numeric/interval/interval.hpp>
#include <boost/numeric/interval/policies.hpp>
#include <boost/numeric/interval/utility.hpp>
#include <boost/numeric/interval/arith.hpp>

#include "exact/rational.h"
#include "interval/widened_rounding.h"

namespace pbound {

class Interval {
 public:
  Interval() : lo_(0), hi_(0) {}
  Interval(double x) : lo_(x), hi_(x) {}  // NOLINT: doubles are exact points
  Interval(double lo, double hi) : lo_(lo), hi_(hi) {  // precondition lo <= hi (checked)
    if (__builtin_expect(!(lo <= hi), 0)) refuse_ends();
  }
  // The smallest double interval containing q (both ends exact when q is a double).
  static Interval enclose(const Rational& q);
  static Interval whole();

  double lo() const { return lo_; }
  double hi() const { return hi_; }
  double mid() const { return 0.5 * lo_ + 0.5 * hi_; }
  bool contains(const Rational& q) const;  // exact comparison
  bool contains_zero() const { return lo_ <= 0 && 0 <= hi_; }

  // + - * / are defined below (inline); a / b is the whole line when 0 is in b.
  Interval& operator+=(const Interval& b);
  Interval& operator-=(const Interval& b);
  Interval& operator*=(const Interval& b);
  Interval& operator/=(const Interval& b);

 private:
  [[noreturn]] static void refuse_ends();  // out of line: keeps the constructor small enough to inline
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

namespace interval_detail {
namespace bi = boost::numeric::interval_lib;
using Rigorous = boost::numeric::interval<double, bi::policies<WidenedRounding, bi::checking_base<double>>>;
inline Rigorous raw(const Interval& a) { return Rigorous(a.lo(), a.hi()); }
inline Interval wrap(const Rigorous& r) { return Interval(r.lower(), r.upper()); }
}  // namespace interval_detail

// The operations' common case (finite ends) is written out so that it inlines: each end
// computed in round-to-nearest and moved one double outward (WidenedRounding); infinite ends
// take Boost's case analysis out of line.
Interval add_slow(const Interval& a, const Interval& b);
Interval sub_slow(const Interval& a, const Interval& b);
Interval mul_slow(const Interval& a, const Interval& b);
inline bool finite_ends(const Interval& a, const Interval& b) {
  return std::isfinite(a.lo()) && std::isfinite(a.hi()) && std::isfinite(b.lo()) && std::isfinite(b.hi());
}
__attribute__((always_inline)) inline Interval operator+(const Interval& a, const Interval& b) {
  if (__builtin_expect(finite_ends(a, b), 1)) {
    const double lo = WidenedRounding::pred(a.lo() + b.lo()), hi = WidenedRounding::succ(a.hi() + b.hi());
    if (__builtin_expect(std::isfinite(lo) && std::isfinite(hi), 1)) return Interval(lo, hi);
  }
  return add_slow(a, b);
}
__attribute__((always_inline)) inline Interval operator-(const Interval& a, const Interval& b) {
  if (__builtin_expect(finite_ends(a, b), 1)) {
    const double lo = WidenedRounding::pred(a.lo() - b.hi()), hi = WidenedRounding::succ(a.hi() - b.lo());
    if (__builtin_expect(std::isfinite(lo) && std::isfinite(hi), 1)) return Interval(lo, hi);
  }
  return sub_slow(a, b);
}
inline Interval operator-(const Interval& a) { return Interval(-a.hi(), -a.lo()); }
__attribute__((always_inline)) inline Interval operator*(const Interval& a, const Interval& b) {
  // Finite ends (the common case): the exact products of the ends bound the product set, and
  // pred/succ are monotone, so pred(min of the rounded products) and succ(max) enclose it.
  // Infinite ends (0 times infinity) take Boost's case analysis.
  if (__builtin_expect(finite_ends(a, b), 1)) {
    double p1 = a.lo() * b.lo(), p2 = a.lo() * b.hi(), p3 = a.hi() * b.lo(), p4 = a.hi() * b.hi();
    double lo = std::min(std::min(p1, p2), std::min(p3, p4)), hi = std::max(std::max(p1, p2), std::max(p3, p4));
    return Interval(WidenedRounding::pred(lo), WidenedRounding::succ(hi));
  }
  return mul_slow(a, b);
}
inline Interval operator/(const Interval& a, const Interval& b) {
  using namespace interval_detail;
  if (b.contains_zero()) return Interval::whole();
  return wrap(raw(a) / raw(b));
}
__attribute__((always_inline)) inline Interval& Interval::operator+=(const Interval& b) { return *this = *this + b; }
__attribute__((always_inline)) inline Interval& Interval::operator-=(const Interval& b) { return *this = *this - b; }
__attribute__((always_inline)) inline Interval& Interval::operator*=(const Interval& b) { return *this = *this * b; }
inline Interval& Interval::operator/=(const Interval& b) { return *this = *this / b; }

}  // namespace pbound
