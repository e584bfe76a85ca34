#pragma once
// Exact sign conditions for a polynomial on an interval: the factors (r - a)^m, (r - b)^m at the
// ends are divided out, and what remains changes sign exactly at its roots of odd multiplicity
// (root isolation with multiplicities).
#include "exact/poly.h"

namespace pbound {

// Q(r) >= 0 for every r in [a, b]. Precondition: a <= b.
bool nonnegative_on(const QPoly& Q, const Rational& a, const Rational& b);

// Q(r) > 0 for every r in (a, b]. Precondition: a < b.
bool positive_on_half_open(const QPoly& Q, const Rational& a, const Rational& b);

}  // namespace pbound
