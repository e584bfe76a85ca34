#include "cli/skew_report.h"

#include <fmt/format.h>

#include <iostream>

#include "exact/rational_convert.h"
#include "json/exact_field.h"
#include "input/spec.h"

namespace pbound {

using nlohmann::json;

namespace {
std::string vec_string(const std::vector<Rational>& v) {
  std::string s = "(";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + exact_string(v[i]);
  return s + ")";
}

// nu(x) = -beta (b'x) / (1 + |x|^2)^alpha with b'x written out (b'D x and |x|_D^2 with a metric).
std::string feedback_formula(const SkewProblem& pr, const Rational& beta) {
  std::string bx;
  for (int i = 0; i < pr.n; ++i) {
    const Rational c = pr.b[i] * metric_weight(pr.metric, i);
    if (c == 0) continue;
    std::string term = (c == 1 ? "" : c == -1 ? "-" : exact_string(c) + " ") + "x" + std::to_string(i + 1);
    bx += bx.empty() ? term : (term[0] == '-' ? " - " + term.substr(1) : " + " + term);
  }
  std::string G = "1";
  for (int i = 1; i <= pr.n; ++i) {
    const Rational d = metric_weight(pr.metric, i - 1);
    G += " + " + (d == 1 ? std::string() : exact_string(d) + " ") + "x" + std::to_string(i) + "^2";
  }
  std::string den = pr.alpha == Rational(1, 2) ? "sqrt(" + G + ")" : "(" + G + ")^(" + exact_string(pr.alpha) + ")";
  return "nu(x) = -(" + exact_string(beta) + ") (" + bx + ") / " + den;
}

}  // namespace

std::string poly_decimal(const QPoly& P, const std::string& var) {
  std::string s;
  const auto& cf = P.coefficients();
  for (std::size_t k = 0; k < cf.size(); ++k) {
    if (cf[k] == 0) continue;
    s += (s.empty() ? "" : " + ") + readable_decimal(cf[k], 8, Rounding::Up) +
         (k == 0 ? "" : k == 1 ? " " + var : " " + var + "^" + std::to_string(k));
  }
  return s.empty() ? "0" : s;
}

json skew_report_json(const SkewCertificate& c) {
  const auto& pr = c.problem;
  const Rounding up = Rounding::Up;
  json j;
  json sys = {{"type", "skew_symmetric"}, {"n", pr.n}};
  put_exact(sys, "A", pr.A);
  put_exact(sys, "b", pr.b);
  if (!pr.metric.empty()) put_exact(sys, "metric_D", pr.metric);
  j["system"] = sys;
  j["p"] = pr.p;
  put_exact(j, "R", pr.R);
  put_exact(j, "alpha", pr.alpha);
  j["hemisphere"] = {{"q", c.field.q}, {"m", c.field.m}, {"variables", c.field.names()}, {"u", c.field.u.to_string(c.field.names())}};
  const auto& a = c.amplitude;
  json amp = {{"c0_root", a.root}, {"c0_rational", a.c0_exact}, {"why", "sup |nu| = c0 beta, c0^c0_root = c0_power"}};
  put_exact(amp, "R", pr.R[0]);
  put_exact(amp, "c0_power", a.c0_power, up);
  put_exact(amp, "c0_upper", a.c0_upper, up);
  if (pr.beta) {
    put_exact(amp, "value", c.verdicts[0].value, up);
    amp["holds"] = c.verdicts[0].holds;
  }
  j["amplitude"] = amp;
  json bounds = json::array();
  for (int o = 1; o <= pr.p; ++o) {
    json bo = {{"order", o}, {"variable", "beta"}, {"terms_on_hemisphere", c.U[o].size()}};
    put_exact(bo, "R", pr.R[o]);
    put_exact(bo, "coefficients", c.M[o - 1].coefficients(), up);  // nonnegative: still a bound for beta > 0
    if (pr.beta) {
      const auto& v = c.verdicts[o];
      put_exact(bo, "value", v.value, up);
      bo["holds"] = v.holds;
    }
    bounds.push_back(bo);
  }
  j["bounds"] = bounds;
  const auto& bm = c.beta_max;
  // Every beta below beta_max is certified too, so the float rounded down is certified as well.
  put_exact(j, "beta_max", bm.lower, Rounding::Down);
  j["beta_max_root"] = {{"variable", "beta"}, {"binding_order", bm.binding_order}};
  put_exact(j["beta_max_root"], "polynomial", bm.exact.poly.coefficients());
  put_exact(j["beta_max_root"], "isolating_interval", QInterval{bm.exact.lo, bm.exact.hi});
  bool all = true;
  for (const auto& v : c.verdicts) all = all && v.holds;
  if (pr.beta) put_exact(j, "beta", *pr.beta);
  j["status"] = all ? "CERTIFIED" : "NOT_CERTIFIED";
  json fb = {{"formula", feedback_formula(pr, c.beta_used)}};
  put_exact(fb, "beta", c.beta_used);
  put_exact(fb, "alpha", pr.alpha);
  put_exact(fb, "b", pr.b);
  j["feedback"] = fb;
  return j;
}

void print_skew_report(std::ostream& out, const SkewCertificate& c) {
  const auto& pr = c.problem;
  out << fmt::format("Skew-symmetric system, n = {}, p = {}, alpha = {}\n", pr.n, pr.p, exact_string(pr.alpha));
  out << "  A = ";
  for (int i = 0; i < pr.n; ++i) out << (i ? ", " : "[") << vec_string(pr.A[i]);
  out << "]\n  b = " << vec_string(pr.b) << "\n  bounds R_0..R_p: " << vec_string(pr.R) << "\n";
  if (pr.metric.empty())
    out << "  checks: A' = -A (exact); (A, b) controllable (Kalman rank n, exact)\n\n";
  else
    out << "  metric |x|_D^2 = sum D_i x_i^2, D = " << vec_string(pr.metric)
        << "\n  checks: A'D + D A = 0 (exact); (A, b) controllable (Kalman rank n, exact)\n"
        << "  (below, w = x/sqrt(1+|x|_D^2), b'w means b'D w, and |w| is |w|_D)\n\n";
  const auto names = c.field.names();
  out << "Hemisphere coordinates (Section 3.2): w = x/sqrt(1+|x|^2), s = 1/sqrt(1+|x|^2)";
  if (c.field.q > 1) out << ", tau = s^(1/" << c.field.q << ")";
  out << "\n  u = " << c.field.u.to_string(names) << "\n";
  for (int i = 0; i <= pr.n; ++i) out << "  " << names[i] << "' = " << c.field.field[i].to_string(names) << "\n";
  const auto& a = c.amplitude;
  out << "\nCertified bounds, valid for every beta > 0 (coefficients rounded up for display; exact in --json):\n";
  out << "  sup |U|      = c0 beta, c0 = " << (a.c0_exact ? exact_string(a.c0_upper) : "(" + exact_string(a.c0_power) + ")^(1/" + std::to_string(a.root) + ")")
      << " ~ " << readable_decimal(a.c0_upper, 10, Rounding::Up) << "\n";
  for (int j = 1; j <= pr.p; ++j)
    out << fmt::format("  sup |U^({})| <= M_{}(beta) = {}   ({} monomials on the hemisphere)\n", j, j,
                       poly_decimal(c.M[j - 1], "beta"), c.U[j].size());
  const auto& bm = c.beta_max;
  out << "\nLargest beta with every bound <= R_j:\n";
  out << "  beta_max ~ " << readable_decimal(bm.lower, 15, Rounding::Down) << " ("
      << (bm.binding_order == 0 ? std::string("the amplitude binds") : "order " + std::to_string(bm.binding_order) + " binds") << ")\n";
  out << "  exact: the root of " << (bm.exact.poly.degree() <= 8 ? bm.exact.poly.to_string("beta") : "a degree-" + std::to_string(bm.exact.poly.degree()) + " polynomial (see --json)")
      << "\n         in [" << readable_decimal(bm.exact.lo, 16, Rounding::Down) << ", " << readable_decimal(bm.exact.hi, 16, Rounding::Up) << "]\n";
  out << "  certified rational lower approximation: beta = " << exact_string(bm.lower) << "\n";
  out << "\nVerdict at beta = " << (pr.beta ? exact_string(*pr.beta) : exact_string(c.beta_used) + " (beta_max, rounded down)") << ":\n";
  for (const auto& v : c.verdicts) {
    if (v.order == 0) {  // the value shown is an upper bound; the verdict is exact
      out << fmt::format("  amplitude: c0 beta <= {}, R_0 = {}   {} (exact: (c0 beta)^{} {} R_0^{})\n",
                         readable_decimal(v.value, 10, Rounding::Up), exact_string(v.R), v.holds ? "holds" : "FAILS",
                         c.amplitude.root, v.holds ? "<=" : ">", c.amplitude.root);
      continue;
    }
    out << fmt::format("  {}: {} = {} {} R_{} = {}   {}\n", fmt::format("order {}  ", v.order),
                       fmt::format("M_{}(beta)    ", v.order), readable_decimal(v.value, 10, Rounding::Up), v.holds ? "<=" : ">", v.order, exact_string(v.R),
                       v.holds ? "holds" : "FAILS");
  }
  out << "\nFeedback (Theorem 2):\n  " << feedback_formula(pr, c.beta_used) << "\n";
}

}  // namespace pbound
