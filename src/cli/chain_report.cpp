#include "cli/chain_report.h"

#include <fmt/format.h>

#include "exact/rational_convert.h"
#include "json/exact_field.h"

namespace pbound {

using nlohmann::json;

namespace {
// A constant of Section 3.1: its exact value (rounded to the safe side when irrational, see
// `how`), the enclosure of the true value, and how it was found.
json constant_json(const Constant& c, Rounding dir) {
  json j;
  put_exact(j, "value", c.value, dir);
  put_exact(j, "enclosure", c.enclosure);
  j["how"] = c.extremum.describe();
  return j;
}

// The S(p) checks that passed, as (name, detail) lines for the report.
std::vector<std::pair<std::string, std::string>> membership_checks(const Membership& m, const Saturation& sigma, int p) {
  const auto& sp = m.params;
  std::vector<std::pair<std::string, std::string>> out = {
      {"odd", "given on r >= 0 and extended by sigma(-r) = -sigma(r)"},
      {"linear zone", "sigma(r) = " + exact_string(sp.alpha) + " r for 0 <= r <= " + exact_string(sp.L)},
      {"saturation zone", "sigma(r) = " + exact_string(sp.sigma_max) + " for r >= " + exact_string(sp.S)}};
  for (const auto& b : m.breakpoints) {
    std::string agree;
    for (std::size_t k = 0; k < b.derivatives.size(); ++k) agree += (k ? ", " : "") + exact_string(b.derivatives[k]);
    out.push_back({"C^" + std::to_string(p) + " at breakpoint",
                   "r = " + exact_string(b.r) + ": derivatives 0.." + std::to_string(p) + " agree (" + agree + ")"});
  }
  for (std::size_t i : m.transition_pieces) {
    const auto& pc = sigma.pieces()[i];
    out.push_back({"sign and bound", "0 < sigma(r) <= " + exact_string(sp.sigma_max) + " on the piece [" + exact_string(pc.from) + ", " +
                                         exact_string(*pc.to) + "] (exact root isolation)"});
  }
  return out;
}
json rational_json(const Rational& r, Rounding dir) {
  json j;
  put_exact(j, "value", r, dir);
  return j;
}
std::string dec(const Rational& r) { return readable_decimal(r, 10); }
// A gain written exactly, followed by its readable form when that needs an exponent (a lambda
// of 1e22 is 23 digits long): "= " when the readable form is the same number, "~ " otherwise.
std::string exact_gain(const Rational& r) {
  const std::string readable = readable_decimal(r, 15);
  if (readable.find('e') == std::string::npos) return exact_string(r);
  return exact_string(r) + " (" + (parse_rational(readable) == r ? "= " : "~ ") + readable + ")";
}
}  // namespace

json chain_report_json(const ChainCertificate& c) {
  const auto& pr = c.problem;
  const auto& K = c.constants;
  json j;
  j["system"] = {{"type", "integrator_chain"}, {"n", pr.n}, {"p", pr.p}};
  put_exact(j, "R", pr.R);
  put_exact(j, "mu_max", pr.mu_max);
  j["mu_max_defaulted"] = pr.mu_max_defaulted;
  j["against_min_R"] = pr.against_min_R;

  json sat = json::array();
  for (int i = 0; i < pr.n; ++i) {
    const auto& m = c.membership[i];
    json checks = json::array();
    for (const auto& [name, detail] : membership_checks(m, pr.sigma[i], pr.p)) checks.push_back({{"check", name}, {"detail", detail}});
    json s = {{"description", pr.sigma[i].description()}};
    put_exact(s, "sigma_max", m.params.sigma_max);
    put_exact(s, "L", m.params.L);
    put_exact(s, "S", m.params.S);
    put_exact(s, "alpha", m.params.alpha);
    s["checks"] = checks;
    sat.push_back(s);
  }
  j["saturations"] = sat;

  // Upper bounds (maxima, rounded up when irrational) except b_under, a lower bound.
  const Rounding up = Rounding::Up;
  json cs;
  for (int i = 0; i < pr.n; ++i)
    for (int a = 1; a <= pr.p; ++a)
      cs[fmt::format("sigma_bar[{},{}]", i + 1, a)] = constant_json(K.sigma_bar[i][a - 1], up);
  for (int i = 0; i + 1 < pr.n; ++i) {
    cs[fmt::format("L_mu[{}]", i + 1)] = rational_json(K.L_mu[i], Rounding::Nearest);
    cs[fmt::format("S_mu[{}]", i + 1)] = rational_json(K.S_mu[i], Rounding::Nearest);
    for (int a = 1; a <= pr.p; ++a) cs[fmt::format("mu_bar[{},{}]", i + 1, a)] = rational_json(K.mu_bar[i][a - 1], up);
    cs[fmt::format("b_mu[{}]", i + 1)] = constant_json(K.b_mu[i], up);
  }
  if (K.b_under) cs["b_under"] = constant_json(*K.b_under, Rounding::Down);
  if (K.b_over) cs["b_over"] = constant_json(*K.b_over, up);
  cs["Delta"] = rational_json(K.Delta, up);
  cs["alpha_tilde"] = rational_json(K.alpha_tilde, up);
  for (int q = 1; q <= pr.p; ++q) cs[fmt::format("mu_tilde[{}]", q)] = rational_json(K.mu_tilde_n[q - 1], up);
  j["constants"] = cs;

  json bounds = json::array();
  for (int jj = 1; jj <= pr.p; ++jj) {
    json b = {{"order", jj}, {"variable", "1/lambda"}};
    put_exact(b, "R", bound_for_order(pr, jj));
    // Nonnegative coefficients: rounded up, the polynomial stays an upper bound for s >= 0.
    put_exact(b, "coefficients", c.bounds.P[jj - 1].coefficients(), up);
    if (pr.lambda) {
      const auto& v = c.verdicts[jj - 1];
      put_exact(b, "value", v.value, up);
      b["holds"] = v.holds;
    }
    bounds.push_back(b);
  }
  j["bounds"] = bounds;
  j["amplitude"] = {{"holds", true}, {"why", "|mu_n| <= R_0 by construction"}};
  put_exact(j["amplitude"], "R", pr.R[0]);
  const auto& lm = c.lambda_min;
  // Every lambda above lambda_min is certified too (P_j increasing in 1/lambda), so the float
  // rounded up is certified as well.
  put_exact(j, "lambda_min", lm.upper, up);
  if (lm.is_one) {
    j["lambda_min_root"] = {{"why", "every inequality holds at lambda = 1"}};
    put_exact(j["lambda_min_root"], "value", Rational(1));
  } else {
    j["lambda_min_root"] = {{"variable", "lambda"}, {"binding_order", lm.binding_order}};
    put_exact(j["lambda_min_root"], "polynomial", lm.exact.poly.coefficients());
    put_exact(j["lambda_min_root"], "isolating_interval", QInterval{lm.exact.lo, lm.exact.hi});
  }
  if (pr.lambda) {
    put_exact(j, "lambda", *pr.lambda);
    bool all = true;
    for (const auto& v : c.verdicts) all = all && v.holds;
    j["status"] = all ? "CERTIFIED" : "NOT_CERTIFIED";
  } else {
    j["status"] = "CERTIFIED";
  }
  const auto& f = c.feedback;
  json fb = {{"formula", f.formula()}};
  put_exact(fb, "lambda", f.lambda);
  put_exact(fb, "H", f.H);
  put_exact(fb, "k", f.k);
  put_exact(fb, "a", f.a);
  j["feedback"] = fb;
  return j;
}

void print_chain_report(std::ostream& out, const ChainCertificate& c) {
  const auto& pr = c.problem;
  const auto& K = c.constants;
  out << fmt::format("Integrator chain, n = {}, p = {}\n", pr.n, pr.p);
  out << "  bounds R_0..R_p: ";
  for (std::size_t j = 0; j < pr.R.size(); ++j) out << (j ? ", " : "") << exact_string(pr.R[j]);
  out << (pr.against_min_R ? "  (paper's variant: every order against min R_1..R_p)" : "") << "\n";
  out << "  mu^max: ";
  for (std::size_t i = 0; i < pr.mu_max.size(); ++i) out << (i ? ", " : "") << exact_string(pr.mu_max[i]);
  out << (pr.mu_max_defaulted ? "  (default)" : "") << "\n\nSaturations (S(p) membership, exact):\n";
  for (int i = 0; i < pr.n; ++i) {
    const auto& m = c.membership[i];
    out << fmt::format("  sigma_{}: {}\n    (sigma_max, L, S, alpha) = ({}, {}, {}, {})\n", i + 1, pr.sigma[i].description(),
                       exact_string(m.params.sigma_max), exact_string(m.params.L), exact_string(m.params.S),
                       exact_string(m.params.alpha));
    for (const auto& [name, detail] : membership_checks(m, pr.sigma[i], pr.p)) out << "    ok  " << name << ": " << detail << "\n";
  }
  out << "\nConstants (Section 3.1):\n";
  auto line = [&](const std::string& name, const Rational& v, const std::string& how) {
    out << fmt::format("  {:<16} = {:<28} ~ {}{}\n", name, exact_string(v).size() > 28 ? "(long rational)" : exact_string(v),
                       dec(v), how.empty() ? "" : "  [" + how + "]");
  };
  for (int i = 0; i < pr.n; ++i)
    for (int a = 1; a <= pr.p; ++a)
      line(fmt::format("sigma_bar[{},{}]", i + 1, a), K.sigma_bar[i][a - 1].value, K.sigma_bar[i][a - 1].extremum.describe());
  for (int i = 0; i + 1 < pr.n; ++i) {
    line(fmt::format("L_mu[{}]", i + 1), K.L_mu[i], "");
    line(fmt::format("S_mu[{}]", i + 1), K.S_mu[i], "");
    for (int a = 1; a <= pr.p; ++a) line(fmt::format("mu_bar[{},{}]", i + 1, a), K.mu_bar[i][a - 1], "");
    line(fmt::format("b_mu[{}]", i + 1), K.b_mu[i].value, K.b_mu[i].extremum.describe());
  }
  if (K.b_under) line("b_under", K.b_under->value, K.b_under->extremum.describe());
  if (K.b_over) line("b_over", K.b_over->value, K.b_over->extremum.describe());
  line("Delta", K.Delta, "");
  line("alpha_tilde", K.alpha_tilde, "");
  for (int q = 1; q <= pr.p; ++q) line(fmt::format("mu_tilde[{}]", q), K.mu_tilde_n[q - 1], "");

  out << "\nBound polynomials (Assertion 2), s = 1/lambda: sup |U^(j)| <= P_j(s)\n";
  out << "  amplitude: sup |U| <= R_0 = " << exact_string(pr.R[0]) << " by construction\n";
  for (int j = 1; j <= pr.p; ++j) {
    out << fmt::format("  P_{}(s) =", j);
    const auto& cf = c.bounds.P[j - 1].coefficients();
    bool first = true;
    for (std::size_t k = 0; k < cf.size(); ++k) {
      if (cf[k] == 0) continue;
      out << (first ? " " : " + ") << readable_decimal(cf[k], 6, Rounding::Up) << (k == 1 ? " s" : fmt::format(" s^{}", k));
      first = false;
    }
    out << "   (coefficients rounded up for display; exact in --json)\n";
  }
  const auto& lm = c.lambda_min;
  out << (pr.against_min_R ? "\nSmallest lambda >= 1 with P_j(1/lambda) <= min(R_1..R_p) for every j >= 1:\n"
                           : "\nSmallest lambda >= 1 with P_j(1/lambda) <= R_j for every j:\n");
  if (lm.is_one) {
    out << "  lambda_min = 1 (every inequality holds at lambda = 1)\n";
  } else {
    out << "  lambda_min ~ " << readable_decimal(lm.exact.lo, 15, Rounding::Down) << " (order " << lm.binding_order
        << " binds)\n"
        << "  exact: the root of " << (lm.exact.poly.degree() <= 6 ? lm.exact.poly.to_string("lambda") : "a degree-" + std::to_string(lm.exact.poly.degree()) + " polynomial (see --json)")
        << "\n         in [" << readable_decimal(lm.exact.lo, 16, Rounding::Down) << ", "
        << readable_decimal(lm.exact.hi, 16, Rounding::Up) << "]\n";
    out << "  certified rational upper approximation: lambda = " << exact_gain(lm.upper) << "\n";
  }
  out << "\nVerdict at lambda = " << (pr.lambda ? exact_gain(*pr.lambda) : exact_gain(c.lambda_used) + " (lambda_min, rounded up)")
      << ":\n";
  for (const auto& v : c.verdicts)
    out << fmt::format("  order {}: P_{}(1/lambda) = {} {} R = {}   {}\n", v.order, v.order,
                       readable_decimal(v.value, 10, Rounding::Up), v.holds ? "<=" : ">", exact_string(v.R),
                       v.holds ? "holds" : "FAILS");
  out << "\nFeedback (Theorem 1, original coordinates), lambda = " << exact_gain(c.feedback.lambda) << ":\n  "
      << c.feedback.formula() << "\n";
  for (int i = 0; i < c.feedback.n; ++i) {
    out << "  h_" << i + 1 << " = (";
    for (int col = 0; col < c.feedback.n; ++col) out << (col ? ", " : "") << exact_string(c.feedback.H[i][col]);
    out << ")   (y = Hx)\n";
  }
  for (int i = 1; i <= c.feedback.n; ++i)
    out << "  sigma" << i << "(r) = " << pr.sigma[i - 1].formula() << "\n";
}

}  // namespace pbound
