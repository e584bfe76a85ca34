#pragma once
// The exact certificates' bounds at a gain, order by order, for combining with tight bounds:
// both are proven upper bounds on the same sup_t |U^(j)(t)|, so a verdict may use the better one.
//   chains:  order 0: R_0 (|U| <= mu_n^max = R_0 by construction); order j >= 1: P_j(1/lambda)
//            (Assertion 2, valid for every lambda >= 1), against bound_for_order (R_j or min R);
//   skew:    order 0: c0 beta (holds decided exactly: (c0 beta)^(2q) <= R_0^(2q));
//            order j >= 1: M_j(beta) (valid for every beta > 0).
#include <string>
#include <vector>

#include "certify/chain_certificate.h"
#include "certify/skew_certificate.h"

namespace pbound {

struct ExactOrderBound {
  Rational upper;       // a proven upper bound on sup |U^(j)| (rounded up when irrational)
  bool holds = false;   // upper <= R_j, decided exactly (for c0 beta, on the exact c0)
  std::string source;   // "construction", "recursion" (Assertion 2) or "hemisphere" (Theorem 2)
};

// [j], j = 0..p, at the gain lambda (chains) or beta (skew systems).
std::vector<ExactOrderBound> chain_exact_bounds(const ChainCertificate& cert, const Rational& lambda);
std::vector<ExactOrderBound> skew_exact_bounds(const SkewCertificate& cert, const Rational& beta);

}  // namespace pbound
