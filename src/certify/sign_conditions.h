#pragma once
// Exact sign conditions for a polynomial on an interval, decided by root isolation with
// multiplicities: the sign of Q just right of a is the sign of its first nonzero derivative
// at a, and it flips exactly at the roots of odd multiplicity.
#include "certify/poly.h"

namespace pbound {

// Sign (-1, 0, 1) of Q on (a, a + eps) for small eps; 0 only for the zero polynomial.
int sign_right_of(const QPoly& Q, const Rational& a);

// Q(r) >= 0 for every r in [a, b]. Precondition: a <= b.
bool nonnegative_on(const QPoly& Q, const Rational& a, const Rational& b);

// Q(r) > 0 for every r in (a, b]. Precondition: a < b.
bool positive_on_half_open(const QPoly& Q, const Rational& a, const Rational& b);

}  // namespace pbound
