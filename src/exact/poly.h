#pragma once
// Univariate polynomials with exact rational coefficients.
// Coefficient k multiplies x^k; the representation never keeps trailing zeros,
// so the zero polynomial has no coefficients and degree -1.
#include <string>
#include <vector>

#include "exact/rational.h"

namespace pbound {

class QPoly {
 public:
  QPoly() = default;
  explicit QPoly(std::vector<Rational> coefficients);
  explicit QPoly(long c) : QPoly(std::vector<Rational>{Rational(c)}) {}
  static QPoly constant(const Rational& c);
  static QPoly monomial(const Rational& c, int k);  // c x^k

  int degree() const { return static_cast<int>(c_.size()) - 1; }
  bool is_zero() const { return c_.empty(); }
  const std::vector<Rational>& coefficients() const { return c_; }
  Rational coefficient(int k) const;  // zero beyond the degree

  Rational operator()(const Rational& x) const;  // exact Horner evaluation
  // Horner in double, for display, search and simulation only: never a certified number.
  double approximate(double x) const;
  QPoly derivative(int order = 1) const;
  QPoly compose_affine(const Rational& a, const Rational& b) const;  // p(a x + b)
  QPoly reversed(int d) const;  // x^d p(1/x), precondition d >= degree()

  QPoly& operator+=(const QPoly& o);
  QPoly& operator-=(const QPoly& o);
  QPoly& operator*=(const Rational& c);
  friend QPoly operator+(QPoly a, const QPoly& b) { return a += b; }
  friend QPoly operator-(QPoly a, const QPoly& b) { return a -= b; }
  friend QPoly operator*(QPoly a, const Rational& c) { return a *= c; }
  friend QPoly operator*(const Rational& c, QPoly a) { return a *= c; }
  friend QPoly operator*(const QPoly& a, const QPoly& b);
  friend bool operator==(const QPoly& a, const QPoly& b) { return a.c_ == b.c_; }
  friend bool operator!=(const QPoly& a, const QPoly& b) { return !(a == b); }
  QPoly& operator*=(const QPoly& o) { return *this = *this * o; }

  bool all_coefficients_nonnegative() const;
  // "3/2 + 7/4 x^2" in the variable name given.
  std::string to_string(const std::string& var = "x") const;
  std::vector<std::string> exact_coefficients() const;

 private:
  void trim();
  std::vector<Rational> c_;
};

// The monic greatest common divisor (zero when both are zero).
QPoly gcd(const QPoly& a, const QPoly& b);

// Exact long division a = quotient b + remainder, deg remainder < deg b. Precondition: b != 0.
struct QPolyDivision {
  QPoly quotient, remainder;
};
QPolyDivision divide(const QPoly& a, const QPoly& b);

// A positive multiple of divide(a, b).remainder with coprime integer coefficients (zero when b
// divides a), by pseudo-division in the integers: no rational arithmetic, so coefficients do
// not grow by a gcd per operation. Sign-preserving, hence usable in Sturm sequences.
// Precondition: b != 0.
QPoly positive_remainder(const QPoly& a, const QPoly& b);

// The coefficients as P / d with P integer (returned in numerators) and d the lcm of the
// denominators; returns d.
Integer common_denominator(const std::vector<Rational>& c, std::vector<Integer>& numerators);

}  // namespace pbound
