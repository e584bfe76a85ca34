#pragma once
// Exact real root isolation (the only part of pbound that includes CGAL).
// Contract: every returned interval [lo, hi] contains exactly one distinct real root of the
// polynomial, and hi - lo <= 2^-bits |root| (relative precision); a rational root found as the
// simplest rational of its interval, and in particular the root 0, is returned as a point.
#include <vector>

#include "exact/poly.h"

namespace pbound {

// A real algebraic number: the unique root of `poly` in [lo, hi] (lo == hi for a rational root).
struct RealRoot {
  QPoly poly;
  Rational lo, hi;
  int multiplicity = 1;
};

// All distinct real roots of p in the closed interval [a, b], in increasing order.
// Precondition: p is not the zero polynomial, a <= b.
std::vector<RealRoot> isolate_roots(const QPoly& p, const Rational& a, const Rational& b, int bits = 64);

// All distinct real roots of p, in increasing order. Precondition: p is not zero.
std::vector<RealRoot> isolate_all_roots(const QPoly& p, int bits = 64);

// Narrows r so that hi - lo <= 2^-bits |root|.
void refine_root(RealRoot& r, int bits);

// Number of distinct real roots of p in [a, b]. Precondition: p is not zero.
int count_roots(const QPoly& p, const Rational& a, const Rational& b);

}  // namespace pbound
