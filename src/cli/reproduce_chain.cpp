#include <fmt/format.h>

#include "certify/chain_certificate.h"
#include "cli/reproduce.h"

namespace pbound {

void reproduce_triple_integrator(std::ostream& out) {
  ChainProblem pr;
  pr.n = 3;
  pr.p = 2;
  pr.R = {Rational(2), Rational(20), Rational(18)};
  pr.sigma.assign(3, paper_quartic());
  pr.mu_max = {Rational(1, 12), Rational(2, 5)};
  pr.lambda = Rational(13, 2);
  ChainCertificate c = chain_certificate(pr);
  out << "== Section 4.1: triple integrator, R = (2, 20, 18), paper's sigma, mu^max = (1/12, 2/5), lambda = 6.5\n";
  for (int j = 1; j <= 2; ++j) {
    out << fmt::format("P_{}:", j);
    for (const auto& co : c.P[j - 1].coefficients()) out << " " << decimal_string(co, 8);
    out << "\n  value at 6.5: " << decimal_string(c.verdicts[j - 1].value, 8) << "\n";
  }
  out << "lambda_min = " << decimal_string(c.lambda_min.upper, 12) << "\n";
}

}  // namespace pbound
