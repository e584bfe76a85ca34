// Section 4.1 of the paper against the engine: the triple integrator with R = (2, 20, 18).
#include <fmt/format.h>

#include "certify/chain_certificate.h"
#include "catalog/examples.h"
#include "cli/reproduce.h"
#include "exact/rational_convert.h"

namespace pbound {

namespace {

// The coefficients printed in Section 4.1, index k multiplying (1/lambda)^k.
std::vector<Rational> printed(int j) {
  if (j == 1) return {Rational(0), parse_rational("4.35"), parse_rational("7.91")};
  return {Rational(0), parse_rational("26.2"), Rational(396), parse_rational("1147.2"), parse_rational("125.2")};
}

Rational eval(const std::vector<Rational>& c, const Rational& s) { return QPoly(c)(s); }
std::string d(const Rational& r, int digits = 6) { return readable_decimal(r, digits); }
}  // namespace

void reproduce_triple_integrator(std::ostream& out) {
  ChainProblem pr = paper_triple_integrator();
  ChainCertificate c = chain_certificate(pr);
  const auto& K = c.constants;
  const Rational s = Rational(2, 13);
  out << "== Section 4.1: triple integrator, a 2-bounded feedback by R = (2, 20, 18)\n"
      << "   paper's sigma (S(2), constants (2, 1, 2, 1)), mu^max = (1/12, 2/5), lambda = 6.5\n\n";
  out << "Bound polynomials in s = 1/lambda, coefficient by coefficient:\n";
  out << fmt::format("  {:<10} {:>12} {:>14} {:>9}\n", "term", "paper", "engine", "ratio");
  for (int j = 1; j <= 2; ++j) {
    auto pp = printed(j);
    for (int k = 1; k <= 2 * j; ++k) {
      Rational e = c.bounds.P[j - 1].coefficient(k);
      out << fmt::format("  {:<10} {:>12} {:>14} {:>9}\n", fmt::format("P_{} s^{}", j, k), d(pp[k]),
                         readable_decimal(e, 7, Rounding::Up), d(e / pp[k], 3));
    }
  }
  out << "\nAt lambda = 6.5:\n";
  for (int j = 1; j <= 2; ++j) {
    Rational paper_v = eval(printed(j), s), engine_v = c.verdicts[j - 1].value;
    out << fmt::format("  order {}: R_{} = {:<3}  paper's polynomial {:>8} ({})   engine {:>9} ({})\n", j, j,
                       exact_string(pr.R[j]), d(paper_v, 4), paper_v <= pr.R[j] ? "holds" : "fails",
                       readable_decimal(engine_v, 6, Rounding::Up), c.verdicts[j - 1].holds ? "holds" : "FAILS");
  }
  out << "  The paper states sup|U'| <= 0.9 and sup|U''| <= 18 at lambda = 6.5: its printed polynomials give\n"
      << "  that, but the recursion of Assertion 2 with the constants as the paper defines them does not:\n"
      << "  lambda = 6.5 is NOT certified. The smallest lambda the recursion certifies is "
      << readable_decimal(c.lambda_min.upper, 10, Rounding::Up) << " (order " << c.lambda_min.binding_order
      << " binds).\n";
  ChainProblem variant = pr;
  variant.against_min_R = true;
  ChainCertificate cv = chain_certificate(variant);
  out << "  With the paper's variant (every order against min(R_1, R_2) = 18): lambda_min = "
      << readable_decimal(cv.lambda_min.upper, 10, Rounding::Up) << ".\n\n";

  // Why they differ. P_1(s) = mu_tilde_1 s Z_{3,1} with Z_{3,1} = R_0 + mubar_{2,1}(Y_{2,1} + mubar_{1,1} Y_{1,1})
  // and the constant term of every Y_{i,1} (i < n) is Delta S_3/L_3. The s-coefficient of P_1 is
  // therefore affine in Delta: solving it for the printed 4.35 gives the Delta the paper used.
  Rational S_over_L = K.sigma[2].S / K.sigma[2].L;
  Rational mb21 = K.mu_bar[1][0], mb11 = K.mu_bar[0][0], mt1 = K.mu_tilde_n[0];
  Rational lin_per_delta = mt1 * mb21 * (1 + mb11) * S_over_L;
  Rational delta_paper = (printed(1)[1] - mt1 * pr.R[0]) / lin_per_delta;
  out << "Why they differ:\n";
  out << "  - The s-coefficient of P_1 is mu_tilde_1 (R_0 + mubar_21 (1 + mubar_11) Delta S_3/L_3) = "
      << exact_string(mt1 * pr.R[0]) << " + " << exact_string(lin_per_delta) << " Delta.\n"
      << "    The printed 4.35 needs Delta = " << exact_string(delta_paper) << " = " << d(delta_paper)
      << "; the paper's definition gives Delta = (b_over - b_under) L R_0 / sigma_max = " << d(K.Delta, 7) << ",\n"
      << "    with b_over = max sigma(r)/r ~ " << d(K.b_over->value, 7) << " (" << K.b_over->extremum.describe() << ")\n"
      << "    and b_under = " << exact_string(K.b_under->value) << " (" << K.b_under->extremum.describe() << ").\n"
      << "    Since b_over >= alpha = 1 and b_under <= 2/(S + 2 mu_2 L) = 5/7, no reading of the definitions gives "
      << "Delta < 2/7.\n";
  // Independent confirmation: the s-coefficient of P_2 depends on Delta alone (Y_{i,2} has no constant term).
  Rational p2_lin_per_delta2 = c.bounds.P[1].coefficient(1) / (K.Delta * K.Delta);
  out << "  - Confirmation: the s-coefficient of P_2 is " << exact_string(p2_lin_per_delta2)
      << " Delta^2 exactly; with Delta = " << exact_string(delta_paper) << " it is "
      << d(p2_lin_per_delta2 * delta_paper * delta_paper, 4) << ", the paper prints 26.2.\n"
      << "  - The printed s^2..s^4 coefficients are matched (to the printed digits) by the same recursion with\n"
      << "    Y_11 ~ 0.240 + 1.479 s and Y_21 ~ 0.240 + 1.298 s (an offline least-squares fit, docs/paper-comparison.md),\n"
      << "    where the definitions give Y_11 = " << d(c.bounds.Y[0][0].coefficient(0), 4) << " + "
      << d(c.bounds.Y[0][0].coefficient(1), 4) << " s and Y_21 = " << d(c.bounds.Y[1][0].coefficient(0), 4) << " + "
      << d(c.bounds.Y[1][0].coefficient(1), 4) << " s: the paper's s-parts are larger, its Delta smaller;\n"
      << "    no single constant of Section 3.1 explains the s-parts.\n\n";
  out << "The feedback at lambda = 6.5 (the paper's nu(x), in exact form):\n  " << c.feedback.formula() << "\n\n";
}

}  // namespace pbound
