#pragma once
// The closed loop x' = A x + b nu(x) of Theorem 2 in hemisphere coordinates (Section 3.2):
// with G = 1 + |x|^2, s = G^(-1/2), w = x s and tau = s^(1/q) where 2 alpha - 1 = m/q in
// lowest terms, the state lives on |w|^2 + tau^(2q) = 1, tau in (0, 1] (tau = 0 is |x| = inf),
// and because x'Ax = 0 the loop is the polynomial vector field
//   u    = -beta (b'w) tau^m
//   w'   = A w + tau^q u (b - w (b'w))
//   tau' = (beta/q) (b'w)^2 tau^(q + 1 + m).
// Variables: v_0..v_{n-1} = w_1..w_n, v_n = tau. Derivation in hemisphere_field.cpp.
#include <optional>
#include <vector>

#include "exact/mpoly.h"
#include "certify/skew_problem.h"

namespace pbound {

struct HemisphereField {
  int n = 0;
  int q = 1, m = 0;          // 2 alpha - 1 = m / q, gcd(m, q) = 1
  std::vector<Rational> metric;  // D (empty = I)
  MPoly u;                   // the feedback as a polynomial on the hemisphere
  std::vector<MPoly> field;  // w_1'..w_n', tau'
  std::vector<std::string> names() const;  // "w1".."wn", "s" (q = 1) or "tau"
};

// With a diagonal metric D (skew_problem.h; empty = I): G = 1 + |x|_D^2, u = -beta (b'D w) tau^m,
// w' = A w + tau^q u (b - w (b'D w)), tau' = (beta/q) (b'D w)^2 tau^(q+1+m), on |w|_D^2 + tau^(2q) = 1
// (the same derivation with x'DAx = 0 in place of x'Ax = 0).
HemisphereField hemisphere_field(const RationalMatrix& A, const std::vector<Rational>& b, const Rational& alpha,
                                 const std::vector<Rational>& metric = {});

// (w, tau) of a state x when tau = (1 + |x|^2)^(-1/(2q)) is rational, else nullopt.
std::optional<std::vector<Rational>> hemisphere_point(const HemisphereField& f, const std::vector<Rational>& x);
std::vector<double> hemisphere_point(const HemisphereField& f, const std::vector<double>& x);

}  // namespace pbound
