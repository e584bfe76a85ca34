#include "certify/lti_certificate.h"

#include <stdexcept>

#include "exact/feedback_text.h"
#include "exact/matrix_algebra.h"


namespace pbound {

namespace {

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
    for (int i = 0; i < f.n; ++i) c.feedback.k.push_back(row_times(f.k[i], R.M));
    c.feedback.formula = nested_saturation_text(c.feedback.k, f.a);
  } else {
    if (!pr.skew || pr.chain) throw std::logic_error("lti_certificate: Case 2 needs a skew problem");
    c.skew = skew_certificate(*pr.skew);
    std::vector<Rational> Dg = R.g;
    for (std::size_t i = 0; i < Dg.size(); ++i) Dg[i] *= R.D[i];
    c.feedback.form = multiply(transpose(R.M), Dg);
    c.feedback.formula = skew_feedback_text(c.skew->beta_used, c.feedback.form, R.M, R.D, pr.skew->alpha);
  }
  return c;
}

}  // namespace pbound
