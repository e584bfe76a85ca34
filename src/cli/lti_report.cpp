#include "cli/lti_report.h"

#include <iostream>

#include "cli/chain_report.h"
#include "json/exact_field.h"
#include "cli/skew_report.h"
#include "input/spec.h"

namespace pbound {

using nlohmann::json;

namespace {
std::string vec_text(const std::vector<Rational>& v) {
  std::string s = "(";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + exact_string(v[i]);
  return s + ")";
}
std::string matrix_text(const RationalMatrix& M) {
  std::string s = "[";
  for (std::size_t i = 0; i < M.size(); ++i) s += (i ? ", " : "") + vec_text(M[i]);
  return s + "]";
}
bool is_chain(const LtiCertificate& c) { return c.problem.reduction.kind == LtiCase::IntegratorChain; }
}  // namespace

json lti_report_json(const LtiCertificate& c) {
  const LtiReduction& R = c.problem.reduction;
  json j;
  json sys = {{"type", "lti"}, {"n", R.n}};
  put_exact(sys, "A", R.A);
  put_exact(sys, "b", R.b);
  j["system"] = sys;
  j["case"] = is_chain(c) ? "integrator_chain" : "skew_symmetric";
  json red = {{"critical_dimension", R.r}};
  put_exact(red, "characteristic_polynomial", R.chi.coefficients());
  put_exact(red, "critical_factor", R.critical.coefficients());
  put_exact(red, "stable_factor", R.stable.coefficients());
  put_exact(red, "Pi", R.Pi);
  put_exact(red, "A2", R.A2);
  put_exact(red, "B2", R.B2);
  put_exact(red, "T", R.T);
  put_exact(red, "M", R.M);
  put_exact(red, "F", R.F);
  put_exact(red, "g", R.g);
  if (!is_chain(c)) {
    put_exact(red, "Q", R.Q);
    put_exact(red, "metric_D", R.D);
  }
  j["reduction"] = red;
  json sub = is_chain(c) ? chain_report_json(*c.chain) : skew_report_json(*c.skew);
  // The verdict and the bounds are the original system's (docs/lti.md): shown at the top level.
  for (const std::string key : {"status", "lambda_min", "lambda_min_root", "lambda", "beta_max", "beta_max_root", "beta", "bounds", "amplitude"})
    for (const std::string& k : std::vector<std::string>{key, key + kFloatSuffix})
      if (sub.contains(k)) j[k] = sub[k];
  j["certificate_in_reduced_coordinates"] = sub;
  json fb = {{"formula", c.feedback.formula}};
  put_exact(fb, "coordinates_M", R.M);
  if (is_chain(c)) {
    put_exact(fb, "k", c.feedback.k);
    put_exact(fb, "a", c.chain->feedback.a);
  } else {
    put_exact(fb, "form", c.feedback.form);
    put_exact(fb, "metric_D", R.D);
    put_exact(fb, "beta", c.skew->beta_used);
    put_exact(fb, "alpha", c.skew->problem.alpha);
  }
  j["feedback"] = fb;
  return j;
}

void print_lti_report(std::ostream& out, const LtiCertificate& c) {
  const LtiReduction& R = c.problem.reduction;
  out << "LTI system x' = A x + b u, n = " << R.n << "\n  A = " << matrix_text(R.A) << "\n  b = " << vec_text(R.b) << "\n";
  out << "Exact reduction (docs/lti.md):\n";
  out << "  chi_A(s) = " << R.chi.to_string("s") << "\n";
  out << "  critical factor (Re = 0): " << R.critical.to_string("s") << "; stable factor (Re < 0): " << R.stable.to_string("s")
      << "\n";
  out << "  x2 = Pi x, Pi = " << matrix_text(R.Pi) << "\n  A2 = " << matrix_text(R.A2) << ", B2 = " << vec_text(R.B2)
      << "  ((A2, B2) controllable: (A, b) stabilizable)\n";
  if (is_chain(c)) {
    out << "  Case 1 (every critical eigenvalue is 0): z = M x is an integrator chain of dimension " << R.r
        << ", M = " << matrix_text(R.M) << "\n";
  } else {
    out << "  Case 2 (simple imaginary critical eigenvalues): Q = " << matrix_text(R.Q) << " > 0, A2'Q + Q A2 = 0\n";
    out << "  y = M x, M = " << matrix_text(R.M) << ": y' = F y + g u with F'D + D F = 0, D = " << vec_text(R.D) << "\n";
    out << "  F = " << matrix_text(R.F) << ", g = " << vec_text(R.g) << "\n";
  }
  out << "\nCertificate of the reduced system (the bounds on U^(j) are the same for the original system; its\n"
         "\"original coordinates\" below are the certified coordinates " << (is_chain(c) ? "z" : "y") << " = M x):\n\n";
  if (is_chain(c))
    print_chain_report(out, *c.chain);
  else
    print_skew_report(out, *c.skew);
  out << "\nFeedback in the original coordinates:\n  " << c.feedback.formula << "\n";
}

std::string lti_reduction_note(const LtiCertificate& c) {
  const LtiReduction& R = c.problem.reduction;
  const std::string z = c.chain ? "z" : "y";
  return std::string("These are the bounds of the reduced ") + (c.chain ? "integrator chain" : "skew-symmetric system") + " " + z +
         " = M x (dimension " + std::to_string(R.r) + " of n = " + std::to_string(R.n) +
         "); they hold for the original system exactly: U(t) = nu_c(M x(t)) with M x(t) a trajectory of the reduced loop "
         "whatever the stable part does, and M is onto (docs/lti.md). Witnesses are shown as states x = E " + z + " (M E = I)" +
         (c.chain ? "." : "; a hemisphere point (w, tau) is the reduced system's, in the metric D.");
}

}  // namespace pbound
