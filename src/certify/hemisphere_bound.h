#pragma once
// Certified upper bounds of sup |P| over the hemisphere H = {|w|^2 + tau^(2q) = 1, tau >= 0}
// for a polynomial P(w, tau) with exact rational coefficients.
//
// Two sound bounds, the smaller is kept:
//  * "monomial": sum_e |c_e| sup_H |w^a tau^c| (triangle inequality, sphere_sup.h);
//  * "homogenized": on H, 1 = |w|^2 + tau^(2q), so a term c_e v^e equals
//    c_e v^e (|w|^2 + tau^(2q))^r. With the weighted degree d(e) = q |a| + c (tau weighs 1/q,
//    scaled by q), the terms whose d(e) agree modulo 2q are lifted to the largest d in their
//    class; the lifted polynomial equals P on H, its like terms may cancel, and its monomial
//    bound is again valid. (For the paper's oscillator, beta^2 s w2 (1 - w2^2) becomes
//    beta^2 (s w2 w1^2 + s^3 w2): 1/8 + sqrt(27)/16 instead of 1/2 + sqrt(27)/16.)
#include <map>
#include <string>

#include "exact/mpoly.h"

namespace pbound {

using RationalTerms = std::map<Exponents, Rational>;  // exponents of w_1..w_n, tau -> coefficient

struct HemisphereBound {
  Rational upper;           // >= sup_H |P|
  std::string method;       // "monomial" or "homogenized"
  RationalTerms rewritten;  // the polynomial whose monomial bound is `upper` (equal to P on H)
};

// `metric`: a diagonal D (empty = I); H is then sum D_i w_i^2 + tau^(2q) = 1 and the lift
// multiplies by (sum D_i w_i^2 + tau^(2q))^r (sphere_sup.h has the weighted monomial sup).

// Sum of |c_e| times the rounded-up sup of |v^e| on H.
Rational monomial_bound(const RationalTerms& P, int q, const std::vector<Rational>& metric = {});

// P lifted class by class as described above (equal to P on H).
RationalTerms homogenize_on_hemisphere(const RationalTerms& P, int q, const std::vector<Rational>& metric = {});

HemisphereBound hemisphere_sup_bound(const RationalTerms& P, int q, const std::vector<Rational>& metric = {});

// The coefficient of beta^k of every term of P (a polynomial in w, tau with coefficients in Q[beta]).
RationalTerms beta_coefficient(const MPoly& P, int k);

}  // namespace pbound
