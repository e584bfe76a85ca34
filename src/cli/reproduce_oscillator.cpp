// pbound reproduce, Section 4.2: the paper's harmonic oscillator beside the engine's certificate.
#include <fmt/format.h>

#include "exact/nth_root.h"
#include "certify/skew_certificate.h"
#include "cli/reproduce.h"
#include "catalog/examples.h"
#include "exact/rational_convert.h"

namespace pbound {

void reproduce_harmonic_oscillator(std::ostream& out) {
  SkewProblem pr = paper_harmonic_oscillator();
  SkewCertificate c = skew_certificate(pr);
  const QPoly& M1 = c.M[0];
  const Rational& low = c.beta_max.lower;

  out << "== Section 4.2: harmonic oscillator x1' = 5 x2, x2' = -5 x1 + u, u = -beta x2 / sqrt(1 + x1^2 + x2^2),\n"
      << "   p = 1, R = (2, 2)\n";
  out << "  bound on sup |U'|    paper: 5 beta + 2 beta^2\n";
  out << fmt::format("                       engine: {} beta + {} beta^2   (beta^2 coefficient exact: {})\n",
                     readable_decimal(M1.coefficient(1), 10, Rounding::Up), readable_decimal(M1.coefficient(2), 10, Rounding::Up),
                     exact_string(M1.coefficient(2)));
  out << "  bound on sup |U|     paper: beta;  engine: " << readable_decimal(c.amplitude.c0_upper, 10, Rounding::Up)
      << " beta\n";
  // The paper's beta solves 2 beta^2 + 5 beta = 2; it is <= a rational r > 0 iff (4 r + 5)^2 >= 41.
  Rational paper_up = (root_upper(Rational(41), 2, 80) - 5) / 4;
  Rational t = 4 * low + 5;
  bool certified = t * t >= 41;
  out << "  beta                 paper: (-5 + sqrt 41)/4 ~ " << readable_decimal(paper_up, 12, Rounding::Nearest)
      << "  (where 5 beta + 2 beta^2 = 2)\n";
  out << "                       engine's largest certified beta ~ " << readable_decimal(low, 12, Rounding::Down) << " ("
      << (c.beta_max.binding_order == 0 ? std::string("amplitude") : "order " + std::to_string(c.beta_max.binding_order))
      << " binds; certified rational " << exact_string(low) << ")\n";
  out << "  the paper's beta is " << (certified ? "" : "NOT ") << "certified by the engine"
      << " (exact check: (4 beta_max_lower + 5)^2 = " << readable_decimal(t * t, 12, Rounding::Down)
      << (certified ? " >= 41)" : " < 41)") << "\n";
  // M_1 is increasing, so M_1(paper's beta) <= M_1(paper_up).
  out << "  at the paper's beta: engine's bound on sup |U'| <= " << readable_decimal(M1(paper_up), 10, Rounding::Up)
      << " (paper: 2), sup |U| <= " << readable_decimal(c.amplitude.c0_upper * paper_up, 10, Rounding::Up) << "\n";
  out << "  why they differ: on the hemisphere (w = x/sqrt(G), s = 1/sqrt(G)) U' = " << c.U[1].to_string(c.field.names())
      << ",\n  and each power of beta is bounded by exact monomial sups on the circle w1^2 + w2^2 + s^2 = 1 (rounded up),\n"
      << "  after rewriting with that identity where it helps (here s w2 - s w2^3 = s w2 w1^2 + s^3 w2 on the circle);\n"
      << "  the paper's proof bounds the beta^2 part by 2.\n";
}

}  // namespace pbound
