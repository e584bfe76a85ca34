#include "certify/lti_certificate.h"

#include <stdexcept>


namespace pbound {

namespace {

std::string linear_form(const std::vector<Rational>& c) {
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] == 0) continue;
    std::string term = (c[i] == 1 ? "" : c[i] == -1 ? "-" : exact_string(c[i]) + " ") + "x" + std::to_string(i + 1);
    s += s.empty() ? term : (term[0] == '-' ? " - " + term.substr(1) : " + " + term);
  }
  return s.empty() ? "0" : s;
}

std::vector<Rational> row_times(const std::vector<Rational>& row, const RationalMatrix& M) {
  return multiply(transpose(M), row);  // (row' M)'
}

}  // namespace

LtiCertificate lti_certificate(const LtiProblem& pr) {
  LtiCertificate c;
  c.problem = pr;
  const LtiReduction& R = pr.reduction;
  if (R.kind == LtiCase::IntegratorChain) {
    if (!pr.chain || pr.skew) throw std::logic_error("lti_certificate: Case 1 needs a chain problem");
    if (pr.chain->n != R.r) throw std::logic_error("lti_certificate: chain dimension differs from r");
    c.chain = chain_certificate(*pr.chain);
    const ChainFeedback& f = c.chain->feedback;
    std::string inner;
    for (int i = 0; i < f.n; ++i) {
      c.feedback.k.push_back(row_times(f.k[i], R.M));
      std::string arg = linear_form(c.feedback.k.back());
      inner = i == 0 ? "sigma_1(" + arg + ")"
                     : "sigma_" + std::to_string(i + 1) + "(" + arg + " + " + exact_string(f.a[i - 1]) + " " + inner + ")";
    }
    c.feedback.formula = "nu(x) = -" + exact_string(f.a.back()) + " " + inner;
  } else {
    if (!pr.skew || pr.chain) throw std::logic_error("lti_certificate: Case 2 needs a skew problem");
    c.skew = skew_certificate(*pr.skew);
    std::vector<Rational> Dg = R.g;
    for (std::size_t i = 0; i < Dg.size(); ++i) Dg[i] *= R.D[i];
    c.feedback.form = multiply(transpose(R.M), Dg);
    std::string G = "1";
    for (int i = 0; i < R.r; ++i)
      G += " + " + exact_string(R.D[i]) + " (" + linear_form(R.M[i]) + ")^2";
    c.feedback.formula = "nu(x) = -(" + exact_string(c.skew->beta_used) + ") (" + linear_form(c.feedback.form) + ") / (" +
                         G + ")^(" + exact_string(pr.skew->alpha) + ")";
  }
  return c;
}

}  // namespace pbound
