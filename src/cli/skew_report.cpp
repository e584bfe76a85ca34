#include "cli/skew_report.h"

#include <fmt/format.h>

#include <iostream>

#include "spec/spec.h"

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
    s += (s.empty() ? "" : " + ") + decimal_string(cf[k], 8, Rounding::Up) +
         (k == 0 ? "" : k == 1 ? " " + var : " " + var + "^" + std::to_string(k));
  }
  return s.empty() ? "0" : s;
}

json skew_report_json(const SkewCertificate& c) {
  const auto& pr = c.problem;
  json j;
  json A = json::array();
  for (const auto& row : pr.A) {
    std::vector<std::string> r;
    for (const auto& x : row) r.push_back(exact_string(x));
    A.push_back(r);
  }
  std::vector<std::string> b, R;
  for (const auto& x : pr.b) b.push_back(exact_string(x));
  for (const auto& x : pr.R) R.push_back(exact_string(x));
  j["system"] = {{"type", "skew_symmetric"}, {"n", pr.n}, {"A", A}, {"b", b}};
  if (!pr.metric.empty()) {
    std::vector<std::string> D;
    for (const auto& x : pr.metric) D.push_back(exact_string(x));
    j["system"]["metric_D"] = D;
  }
  j["p"] = pr.p;
  j["R"] = R;
  j["alpha"] = exact_string(pr.alpha);
  j["hemisphere"] = {{"q", c.field.q}, {"m", c.field.m}, {"variables", c.field.names()}, {"u", c.field.u.to_string(c.field.names())}};
  const auto& a = c.amplitude;
  j["amplitude"] = {{"R", exact_string(pr.R[0])},
                    {"c0_power", exact_string(a.c0_power)},
                    {"c0_root", a.root},
                    {"c0_upper", exact_string(a.c0_upper)},
                    {"c0_exact", a.c0_exact},
                    {"why", "sup |nu| = c0 beta, c0^root = c0_power"}};
  if (pr.beta) {
    j["amplitude"]["value"] = decimal_string(c.verdicts[0].value, 12, Rounding::Up);
    j["amplitude"]["holds"] = c.verdicts[0].holds;
  }
  json bounds = json::array();
  for (int o = 1; o <= pr.p; ++o) {
    json bo = {{"order", o},
               {"R", exact_string(pr.R[o])},
               {"variable", "beta"},
               {"coefficients", c.M[o - 1].exact_coefficients()},
               {"terms_on_hemisphere", c.U[o].size()}};
    if (pr.beta) {
      const auto& v = c.verdicts[o];
      bo["value"] = decimal_string(v.value, 12, Rounding::Up);
      bo["value_exact"] = exact_string(v.value);
      bo["holds"] = v.holds;
    }
    bounds.push_back(bo);
  }
  j["bounds"] = bounds;
  const auto& bm = c.beta_max;
  j["beta_max"] = decimal_string(bm.lower, 15, Rounding::Down);
  j["beta_max_lower"] = exact_string(bm.lower);
  j["beta_max_exact"] = {{"polynomial", bm.exact.poly.exact_coefficients()},
                         {"variable", "beta"},
                         {"isolating_interval", json::array({exact_string(bm.exact.lo), exact_string(bm.exact.hi)})},
                         {"binding_order", bm.binding_order}};
  bool all = true;
  for (const auto& v : c.verdicts) all = all && v.holds;
  if (pr.beta) j["beta"] = exact_string(*pr.beta);
  j["status"] = all ? "CERTIFIED" : "NOT_CERTIFIED";
  j["feedback"] = {{"beta", exact_string(c.beta_used)},
                   {"alpha", exact_string(pr.alpha)},
                   {"b", b},
                   {"formula", feedback_formula(pr, c.beta_used)}};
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
      << " ~ " << decimal_string(a.c0_upper, 10, Rounding::Up) << "\n";
  for (int j = 1; j <= pr.p; ++j)
    out << fmt::format("  sup |U^({})| <= M_{}(beta) = {}   ({} monomials on the hemisphere)\n", j, j,
                       poly_decimal(c.M[j - 1], "beta"), c.U[j].size());
  const auto& bm = c.beta_max;
  out << "\nLargest beta with every bound <= R_j:\n";
  out << "  beta_max ~ " << decimal_string(bm.lower, 15, Rounding::Down) << " ("
      << (bm.binding_order == 0 ? std::string("the amplitude binds") : "order " + std::to_string(bm.binding_order) + " binds") << ")\n";
  out << "  exact: the root of " << (bm.exact.poly.degree() <= 8 ? bm.exact.poly.to_string("beta") : "a degree-" + std::to_string(bm.exact.poly.degree()) + " polynomial (see --json)")
      << "\n         in [" << decimal_string(bm.exact.lo, 16, Rounding::Down) << ", " << decimal_string(bm.exact.hi, 16, Rounding::Up) << "]\n";
  out << "  certified rational lower approximation: beta = " << exact_string(bm.lower) << "\n";
  out << "\nVerdict at beta = " << (pr.beta ? exact_string(*pr.beta) : exact_string(c.beta_used) + " (beta_max, rounded down)") << ":\n";
  for (const auto& v : c.verdicts) {
    if (v.order == 0) {  // the value shown is an upper bound; the verdict is exact
      out << fmt::format("  amplitude: c0 beta <= {}, R_0 = {}   {} (exact: (c0 beta)^{} {} R_0^{})\n",
                         decimal_string(v.value, 10, Rounding::Up), exact_string(v.R), v.holds ? "holds" : "FAILS",
                         c.amplitude.root, v.holds ? "<=" : ">", c.amplitude.root);
      continue;
    }
    out << fmt::format("  {}: {} = {} {} R_{} = {}   {}\n", fmt::format("order {}  ", v.order),
                       fmt::format("M_{}(beta)    ", v.order), decimal_string(v.value, 10, Rounding::Up), v.holds ? "<=" : ">", v.order, exact_string(v.R),
                       v.holds ? "holds" : "FAILS");
  }
  out << "\nFeedback (Theorem 2):\n  " << feedback_formula(pr, c.beta_used) << "\n";
}

}  // namespace pbound
