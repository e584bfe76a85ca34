#include "numeric/closed_loop.h"

namespace pbound {

ClosedLoop chain_closed_loop(const ChainFeedback& f, int p) {
  ClosedLoop c;
  c.n = f.n;
  c.p = p;
  c.A.assign(f.n, std::vector<Rational>(f.n));
  for (int i = 0; i + 1 < f.n; ++i) c.A[i][i + 1] = 1;
  c.b.assign(f.n, Rational(0));
  c.b[f.n - 1] = 1;
  c.law = NestedSaturationLaw{f.k, f.a, f.sigma};
  c.description = f.formula();
  return c;
}

ClosedLoop skew_closed_loop(const SkewProblem& pr, const Rational& beta) {
  ClosedLoop c;
  c.n = pr.n;
  c.p = pr.p;
  c.A = pr.A;
  c.b = pr.b;
  std::vector<Rational> form = pr.b;
  for (int i = 0; i < pr.n; ++i) form[i] *= metric_weight(pr.metric, i);
  c.law = RationalDecayLaw{beta, pr.alpha, form, {}, pr.metric};
  c.description = "nu(x) = -" + exact_string(beta) + " b'x / (1 + |x|^2)^(" + exact_string(pr.alpha) + ")";
  return c;
}

ClosedLoop lti_closed_loop(const LtiCertificate& cert) {
  const LtiReduction& R = cert.problem.reduction;
  ClosedLoop c;
  c.n = R.n;
  c.A = R.A;
  c.b = R.b;
  c.description = cert.feedback.formula;
  if (cert.chain) {
    c.p = cert.chain->problem.p;
    c.law = NestedSaturationLaw{cert.feedback.k, cert.chain->feedback.a, cert.chain->feedback.sigma};
  } else {
    c.p = cert.skew->problem.p;
    c.law = RationalDecayLaw{cert.skew->beta_used, cert.skew->problem.alpha, cert.feedback.form, R.M, R.D};
  }
  return c;
}

}  // namespace pbound
