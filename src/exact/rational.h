#pragma once
// Exact rational numbers (GMP) and their exact text. Parsing user numbers and the lossy
// conversions (to shorter rationals, to doubles) are in exact/rational_convert.h.
#include <gmpxx.h>
#include <stdexcept>
#include <string>

namespace pbound {

using Rational = mpq_class;
using Integer = mpz_class;

enum class Rounding { Down, Up, Nearest };

// "p/q" in lowest terms, or "p" for integers.
std::string exact_string(const Rational& q);

// Decimal text with `digits` significant digits, rounded in the given direction
// (Up means the printed number is >= q).
std::string decimal_string(const Rational& q, int digits = 12, Rounding dir = Rounding::Nearest);

// floor(log2 |q|) for q != 0.
long floor_log2(const Rational& q);

inline Rational abs_q(const Rational& q) { return q < 0 ? Rational(-q) : q; }

// q^k exactly, in lowest terms (0^0 = 1).
Rational power(const Rational& q, unsigned long k);

}  // namespace pbound
