#pragma once
// The supremum of |w^a tau^c| over the hemisphere |w|^2 + tau^(2q) = 1, tau >= 0.
// With y_i = w_i^2 and y_t = tau^(2q) (nonnegative, summing to 1) the monomial is
// prod y_i^(e_i) with e_i = a_i/2 and e_t = c/(2q); by the weighted AM-GM inequality its
// maximum is prod (e_i/E)^(e_i), E = sum e_i, attained at y_i = e_i/E. Hence
// sup^(2q) = prod_i (q a_i / N)^(q a_i) (c / N)^c with N = q|a| + c, a rational.
#include "exact/mpoly.h"

namespace pbound {

struct MonomialSup {
  Rational power;   // sup^root, exact
  int root = 1;     // 2q
  Rational upper;   // rational >= sup (exact when sup is rational), within 2^-64 relative
  bool exact = false;
};

// e has n + 1 entries: the exponents of w_1..w_n, then of tau.
// With a diagonal metric D (empty = I) the hemisphere is sum D_i w_i^2 + tau^(2q) = 1; in
// v_i = sqrt(D_i) w_i it is the Euclidean one and w^a = v^a prod D_i^(-a_i/2), so
// sup^(2q) gains the exact rational factor prod D_i^(-q a_i).
MonomialSup hemisphere_monomial_sup(const Exponents& e, int q, const std::vector<Rational>& metric = {});

}  // namespace pbound
