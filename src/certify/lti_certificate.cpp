#include "certify/lti_certificate.h"

#include <stdexcept>

#include "exact/exact_json.h"

namespace pbound {

namespace {
using nlohmann::json;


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

void log_reduction(ProofLog& log, const LtiReduction& R) {
  log.add({"lti_spec", "input", "single-input LTI system of dimension " + std::to_string(R.n), {},
           {{"A", exact_json(R.A)}, {"b", exact_json(R.b)}}});
  log.add({"lti_spectrum",
           "exact split of chi_A: critical = gcd(chi(s), chi(-s)), stable = chi / critical; Routh array of stable, "
           "real-root count of critical(sqrt(t)) on t <= 0",
           "chi_A = " + R.chi.to_string("s") + " = (" + R.critical.to_string("s") + ") (" + R.stable.to_string("s") +
               "); no eigenvalue has Re > 0, the " + std::to_string(R.r) + " critical ones have Re = 0",
           {"lti_spec"},
           {{"chi", R.chi.exact_coefficients()}, {"critical", R.critical.exact_coefficients()},
            {"stable", R.stable.exact_coefficients()}}});
  log.add({"lti_projection", "Section 2.1: x2 = Pi x, rows of Pi a basis of ker critical(A') (annihilates ker stable(A))",
           "Pi A = A2 Pi and B2 = Pi b (exact), so x2' = A2 x2 + B2 u does not depend on the stable part",
           {"lti_spectrum"}, {{"Pi", exact_json(R.Pi)}, {"A2", exact_json(R.A2)}, {"B2", exact_json(R.B2)}}});
  log.add({"lti_stabilizable", "exact Kalman rank of (A2, B2)",
           "(A2, B2) is controllable, hence (A, b) is stabilizable", {"lti_projection"}, {{"rank", R.r}}});
  if (R.kind == LtiCase::IntegratorChain) {
    log.add({"lti_coordinates", "Case 1: all critical eigenvalues zero; z = T x2 with T rows c'A2^(i-1), c' the last row of K^-1",
             "T A2 = J T and T B2 = e_" + std::to_string(R.r) + " (exact): z is an integrator chain of dimension " +
                 std::to_string(R.r) + "; z = M x, M = T Pi",
             {"lti_stabilizable"}, {{"T", exact_json(R.T)}, {"M", exact_json(R.M)}}});
  } else {
    log.add({"lti_coordinates",
             "Case 2: simple critical eigenvalues on the imaginary axis; Q > 0 with A2'Q + Q A2 = 0, Q = L D L', y = L' x2",
             "A2'Q + Q A2 = 0, L D L' = Q with D > 0, F = L' A2 L'^-1 satisfies F'D + D F = 0 (exact); "
             "x2'Q x2 = |y|_D^2; y = M x, M = L' Pi",
             {"lti_stabilizable"},
             {{"Q", exact_json(R.Q)}, {"D", exact_json(R.D)}, {"T", exact_json(R.T)}, {"F", exact_json(R.F)},
              {"g", exact_json(R.g)}, {"M", exact_json(R.M)}}});
  }
}

// The sub-certificate's facts; its input fact also rests on the change of coordinates.
void append(ProofLog& log, const ProofLog& sub) {
  for (Fact f : sub.facts()) {
    if (f.id == "spec") f.cites.push_back("lti_coordinates");
    log.add(f);
  }
}
}  // namespace

LtiCertificate lti_certificate(const LtiProblem& pr) {
  LtiCertificate c;
  c.problem = pr;
  const LtiReduction& R = pr.reduction;
  log_reduction(c.log, R);
  if (R.kind == LtiCase::IntegratorChain) {
    if (!pr.chain || pr.skew) throw std::logic_error("lti_certificate: Case 1 needs a chain problem");
    if (pr.chain->n != R.r) throw std::logic_error("lti_certificate: chain dimension differs from r");
    c.chain = chain_certificate(*pr.chain);
    append(c.log, c.chain->log);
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
    append(c.log, c.skew->log);
    std::vector<Rational> Dg = R.g;
    for (std::size_t i = 0; i < Dg.size(); ++i) Dg[i] *= R.D[i];
    c.feedback.form = multiply(transpose(R.M), Dg);
    std::string G = "1";
    for (int i = 0; i < R.r; ++i)
      G += " + " + exact_string(R.D[i]) + " (" + linear_form(R.M[i]) + ")^2";
    c.feedback.formula = "nu(x) = -(" + exact_string(c.skew->beta_used) + ") (" + linear_form(c.feedback.form) + ") / (" +
                         G + ")^(" + exact_string(pr.skew->alpha) + ")";
  }
  c.log.add({"lti_feedback", "the certified feedback in the original coordinates: nu(x) = nu_c(M x)",
             c.feedback.formula + "; its U^(j) along (A, b) equals that of the certified system (z = M x solves it)",
             {"lti_coordinates"}, {{"formula", c.feedback.formula}}});
  return c;
}

}  // namespace pbound
