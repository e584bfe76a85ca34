#pragma once
// The checker's own exact real-root reasoning over the rationals: Sturm sequences, Yun's
// square-free decomposition and bisection. It does not use CGAL or exact/real_roots.h, so a
// fault there cannot make a proof log pass. Endpoints are rationals or +-infinity (nullopt).
#include <optional>

#include "exact/poly.h"

namespace pbound::check {

using Bound = std::optional<Rational>;  // nullopt: -infinity as a lower end, +infinity as an upper end

// The number of distinct real roots of p in the open interval (a, b). Precondition: p != 0, a < b.
int roots_in_open(const QPoly& p, const Bound& a, const Bound& b);

// The number of real roots of p in [a, b] (ends may be infinite) counted with multiplicity.
// Precondition: p != 0.
int roots_with_multiplicity(const QPoly& p, const Bound& a, const Bound& b);

// Q(r) >= 0 for every r in [a, b] (a finite; b finite or +infinity). Precondition: a <= b.
bool nonnegative_on(const QPoly& Q, const Rational& a, const Bound& b);

// Q(r) > 0 for every r in (a, b]. Precondition: a < b.
bool positive_on_half_open(const QPoly& Q, const Rational& a, const Rational& b);

// An algebraic number given as the unique root of `poly` in [lo, hi] (lo == hi: rational).
struct Algebraic {
  QPoly poly;
  Rational lo, hi;
};

// True when poly has exactly one distinct root in [lo, hi].
bool isolates_one_root(const Algebraic& x);

// Halves x's interval, keeping the root, given the square-free part of x.poly (computed once
// for many steps). Precondition: isolates_one_root(x), lo < hi.
void bisect(Algebraic& x, const QPoly& square_free_of_poly);
// p / gcd(p, p'): the same distinct roots, each simple.
QPoly square_free_part(const QPoly& p);

// -1, 0, 1 as x < y, x = y, x > y (exactly: equality by a common root of gcd in the overlap).
// Preconditions: both isolate one root.
int compare(Algebraic x, Algebraic y);

}  // namespace pbound::check
