#pragma once
// The conversions of rationals that only the producer makes: parsing user numbers (decimals and
// exponents allowed, unlike the proof format) and rounding to shorter rationals or to doubles.
// Every lossy conversion names its rounding direction.
#include <string>

#include "exact/rational.h"

namespace pbound {

// Parses "3", "-7/12", "6.5", "1e-3", "2.5e2" into the exact rational they denote.
// Throws std::invalid_argument naming the text when it is not such a number.
Rational parse_rational(const std::string& text);

// The decimal with `digits` significant digits nearest q in the given direction (Up: >= q), exact.
Rational decimal_round(const Rational& q, int digits, Rounding dir);

// decimal_string(q, digits, dir) for a person to read: the same digits and rounding, written
// d.ddd e+X when |q| >= 1e15 or |q| < 1e-6 (so that no run of zeros hides the magnitude). The
// text read back (parse_rational) is exactly the rational that decimal_string's text denotes.
std::string readable_decimal(const Rational& q, int digits = 12, Rounding dir = Rounding::Nearest);

// A dyadic rational r with r >= q (Up) or r <= q (Down) and |r - q| <= 2^-bits |q|.
Rational round_dyadic(const Rational& q, int bits, Rounding dir);

// The double nearest to q (ties to even; +-inf beyond the doubles), by MPFR.
double nearest_double(const Rational& q);
// The double on the given side of q (Up: the least double >= q, +inf beyond the doubles; Down:
// the greatest <= q), or the nearest, by MPFR.
double rounded_double(const Rational& q, Rounding dir);

}  // namespace pbound
