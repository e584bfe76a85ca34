#pragma once
// Rational intervals with exact endpoints. Contract of every function here: the returned
// interval contains the true value (or the true range) it encloses.
#include <string>

#include "exact/poly.h"

namespace pbound {

struct QInterval {
  Rational lo, hi;  // invariant lo <= hi
  static QInterval point(const Rational& x) { return {x, x}; }
  bool is_point() const { return lo == hi; }
  Rational width() const { return hi - lo; }
  bool contains(const Rational& x) const { return lo <= x && x <= hi; }
};

QInterval operator+(const QInterval& a, const QInterval& b);
QInterval operator-(const QInterval& a, const QInterval& b);
QInterval operator*(const QInterval& a, const QInterval& b);
// Precondition: 0 is not in b.
QInterval operator/(const QInterval& a, const QInterval& b);
QInterval abs(const QInterval& a);

// Contains { p(x) : lo <= x <= hi }. Centered Taylor form, so the overestimation is
// O(hi - lo) in general and O((hi - lo)^2) near a critical point of p.
QInterval range_enclosure(const QPoly& p, const Rational& lo, const Rational& hi);

// True when hi - lo <= 2^-bits * max(|lo|, |hi|) (a zero-width interval always passes).
bool relatively_narrow(const QInterval& v, int bits);

}  // namespace pbound
