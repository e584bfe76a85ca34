#include "optimize/exact_bounds.h"

namespace pbound {

std::vector<ExactOrderBound> chain_exact_bounds(const ChainCertificate& cert, const Rational& lambda) {
  const ChainProblem& pr = cert.problem;
  std::vector<ExactOrderBound> out;
  out.push_back({pr.R[0], true, "construction"});
  const Rational s = Rational(1) / lambda;
  for (int j = 1; j <= pr.p; ++j) {
    Rational u = cert.bounds.P[j - 1](s);
    out.push_back({u, u <= bound_for_order(pr, j), "recursion"});
  }
  return out;
}

std::vector<ExactOrderBound> skew_exact_bounds(const SkewCertificate& cert, const Rational& beta) {
  std::vector<ExactOrderBound> out;
  for (int j = 0; j <= cert.problem.p; ++j)
    out.push_back({skew_bound(cert, j, beta), skew_bound_holds(cert, j, beta), "hemisphere"});
  return out;
}

}  // namespace pbound
