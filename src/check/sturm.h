#pragma once
// The checker's own exact real-root reasoning over the rationals: Sturm sequences, Yun's
// square-free decomposition and bisection. It does not use CGAL or exact/real_roots.h, so a
// fault there cannot make a proof log pass. Endpoints are rationals or +-infinity (nullopt).
#include <optional>
#include <utility>

#include "exact/poly.h"

namespace pbound::check {

using Bound = std::optional<Rational>;  // nullopt: -infinity as a lower end, +infinity as an upper end

// The number of distinct real roots of p in the open interval (a, b). Precondition: p != 0, a < b.
int roots_in_open(const QPoly& p, const Bound& a, const Bound& b);

// Q(r) >= 0 for every r in [a, b] (a finite; b finite or +infinity). Precondition: a <= b.
bool nonnegative_on(const QPoly& Q, const Rational& a, const Bound& b);

// Q(r) > 0 for every r in (a, b]. Precondition: a < b.
bool positive_on_half_open(const QPoly& Q, const Rational& a, const Rational& b);

// An interval [lo, hi] holding Q(t) for every t in [a, b], exactly: Q's positive and negative
// terms are each monotone on t >= 0, so lo = Q+(a) + Q-(b) and hi = Q+(b) + Q-(a).
// Precondition: 0 <= a <= b.
std::pair<Rational, Rational> range_on_nonnegative(const QPoly& Q, const Rational& a, const Rational& b);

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

// Thresholds of decreasing bound polynomials. For P != 0 with nonnegative coefficients and
// P(0) = 0, lambda -> P(1/lambda) is strictly decreasing on lambda > 0, so for R > 0 it meets R
// at one threshold t > 0: the order P <= R fails below t and holds from t on.

// lambda^d (P(1/lambda) - R) with d = deg P: the polynomial in lambda whose one positive root is t.
QPoly in_lambda(const QPoly& P, const Rational& R);

// sign(t - x): 1 where the order fails at x, 0 at its threshold, -1 where it holds strictly.
// Precondition: P and R as above, x > 0.
int threshold_side(const QPoly& P, const Rational& R, const Rational& x);

// -1, 0, 1 as the threshold of (Pj, Rj) is below, equal to or above that of (Pb, Rb), exactly.
// Preconditions: both pairs as above, 0 < lo <= t_b <= hi.
int compare_thresholds(const QPoly& Pj, const Rational& Rj, const QPoly& Pb, const Rational& Rb, Rational lo, Rational hi);

}  // namespace pbound::check
