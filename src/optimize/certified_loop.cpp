#include "optimize/certified_loop.h"

#include "spec/gains.h"

#include "spec/failing_feedbacks.h"
#include "spec/spec.h"

namespace pbound {

namespace {
void certify_chain(const json& spec, const std::string& lambda, const std::string& beta, CertifiedLoop& c) {

  ChainProblem pr = parse_chain_problem(spec);
  apply_gain(pr, {lambda, beta});
  ChainCertificate cert = chain_certificate(pr);
  c.loop = chain_closed_loop(cert.feedback, pr.p);
  c.gain_name = "lambda";
  c.gain_value = exact_string(cert.lambda_used);
  c.R = pr.R;
  c.bound.push_back(pr.R[0]);  // |U| <= mu_n^max = R_0 by construction (Section 3.1)
  Rational s = Rational(1) / cert.lambda_used;
  for (const QPoly& P : cert.bounds.P) c.bound.push_back(P(s));
  std::vector<Rational> S;
  for (const auto& sp : cert.constants.sigma) S.push_back(sp.S);
  c.compact = ChainBox(cert.feedback, S);
  c.chain = std::move(cert);
}

void certify_skew(const json& spec, const std::string& lambda, const std::string& beta, CertifiedLoop& c) {

  SkewProblem pr = parse_skew_problem(spec);
  apply_gain(pr, {lambda, beta});
  SkewCertificate cert = skew_certificate(pr);
  const Rational& b = cert.beta_used;  // the given beta, or the largest certified one
  c.loop = skew_closed_loop(pr, b);
  c.gain_name = "beta";
  c.gain_value = exact_string(b);
  c.R = pr.R;
  for (int j = 0; j <= pr.p; ++j) c.bound.push_back(skew_bound(cert, j, b));
  c.compact = Compactified{c.loop.n};
  c.skew = std::move(cert);
}

void failing(ClosedLoop loop, const std::string& lambda, const std::string& beta, CertifiedLoop& c) {
  reject_gains({lambda, beta});
  c.loop = std::move(loop);
}
}  // namespace

CertifiedLoop certified_loop(const json& spec, const std::string& lambda, const std::string& beta) {
  CertifiedLoop c;
  c.system_type = system_type(spec);
  if (c.system_type == "integrator_chain") certify_chain(spec, lambda, beta, c);
  else if (c.system_type == "skew_symmetric") certify_skew(spec, lambda, beta, c);
  else if (c.system_type == "ssy_double_integrator") failing(parse_ssy_double_integrator(spec), lambda, beta, c);
  else if (c.system_type == "oscillator_saturated") failing(parse_oscillator_saturated(spec), lambda, beta, c);
  else if (c.system_type == "lti")
    throw InputError("system.type", "'lti' systems are certified and measured (pbound certify, pbound measure); simulate, report "
                                    "and export do not take them yet");
  else
    throw InputError("system.type", "unknown system type '" + c.system_type +
                                        "' (integrator_chain, skew_symmetric, ssy_double_integrator, oscillator_saturated)");
  return c;
}

}  // namespace pbound
