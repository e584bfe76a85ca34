#pragma once
// Sparse multivariate polynomials over Q[beta]: each term is an exponent vector of the
// variables v_0..v_{k-1} with a coefficient that is itself a univariate polynomial in the
// gain beta with exact rational coefficients (QPoly). Used for the skew-symmetric certificate
// (Theorem 2), where the closed loop on the hemisphere is a polynomial vector field whose
// coefficients depend polynomially on beta. Zero coefficients are never stored.
#include <map>
#include <string>
#include <vector>

#include "exact/poly.h"

namespace pbound {

using Exponents = std::vector<int>;

class MPoly {
 public:
  explicit MPoly(int nvars = 0) : nvars_(nvars) {}
  static MPoly constant(int nvars, const QPoly& c);
  static MPoly variable(int nvars, int i);                          // v_i
  static MPoly term(int nvars, const Exponents& e, const QPoly& c);  // c v^e

  int nvars() const { return nvars_; }
  bool is_zero() const { return terms_.empty(); }
  std::size_t size() const { return terms_.size(); }
  const std::map<Exponents, QPoly>& terms() const { return terms_; }

  MPoly partial(int i) const;  // d/dv_i
  int total_degree() const;    // in the variables v (-1 for zero)
  int beta_degree() const;     // max degree of the coefficients in beta (-1 for zero)

  // Exact value at a rational point and gain; a floating-point value for sampling.
  Rational operator()(const std::vector<Rational>& v, const Rational& beta) const;
  double evaluate(const std::vector<double>& v, double beta) const;

  MPoly& operator+=(const MPoly& o);
  MPoly& operator-=(const MPoly& o);
  MPoly& operator*=(const QPoly& c);
  friend MPoly operator+(MPoly a, const MPoly& b) { return a += b; }
  friend MPoly operator-(MPoly a, const MPoly& b) { return a -= b; }
  friend MPoly operator*(MPoly a, const QPoly& c) { return a *= c; }
  friend MPoly operator*(const QPoly& c, MPoly a) { return a *= c; }
  friend MPoly operator*(const MPoly& a, const MPoly& b);
  friend bool operator==(const MPoly& a, const MPoly& b) { return a.nvars_ == b.nvars_ && a.terms_ == b.terms_; }

  // "(5 beta) w1 + (beta^2) w2 s" with the given variable names and parameter name.
  std::string to_string(const std::vector<std::string>& names, const std::string& param = "beta") const;

 private:
  void add_term(const Exponents& e, const QPoly& c);
  int nvars_;
  std::map<Exponents, QPoly> terms_;
};

}  // namespace pbound
