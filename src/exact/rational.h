#pragma once
// Exact rational numbers (GMP) and the only ways pbound turns them into text or
// into shorter rationals. Every lossy conversion names its rounding direction.
#include <gmpxx.h>
#include <stdexcept>
#include <string>

namespace pbound {

using Rational = mpq_class;
using Integer = mpz_class;

enum class Rounding { Down, Up, Nearest };

// Parses "3", "-7/12", "6.5", "1e-3", "2.5e2" into the exact rational they denote.
// Throws std::invalid_argument naming the text when it is not such a number.
Rational parse_rational(const std::string& text);

// "p/q" in lowest terms, or "p" for integers.
std::string exact_string(const Rational& q);

// Decimal text with `digits` significant digits, rounded in the given direction
// (Up means the printed number is >= q).
std::string decimal_string(const Rational& q, int digits = 12, Rounding dir = Rounding::Nearest);

// The decimal with `digits` significant digits nearest q in the given direction (Up: >= q), exact.
Rational decimal_round(const Rational& q, int digits, Rounding dir);

// A dyadic rational r with r >= q (Up) or r <= q (Down) and |r - q| <= 2^-bits |q|.
Rational round_dyadic(const Rational& q, int bits, Rounding dir);

// The double nearest to q (ties to even; +-inf beyond the doubles), by MPFR.
double nearest_double(const Rational& q);
// The double on the given side of q (Up: the least double >= q, +inf beyond the doubles; Down:
// the greatest <= q), or the nearest, by MPFR.
double rounded_double(const Rational& q, Rounding dir);

// floor(log2 |q|) for q != 0.
long floor_log2(const Rational& q);

inline Rational abs_q(const Rational& q) { return q < 0 ? Rational(-q) : q; }

// q^k exactly, in lowest terms (0^0 = 1).
Rational power(const Rational& q, unsigned long k);

}  // namespace pbound
