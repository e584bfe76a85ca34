#include "certify/skew_certificate.h"

#include "exact/input_error.h"

#include <algorithm>
#include <stdexcept>

#include "exact/nth_root.h"
#include "certify/hemisphere_bound.h"
#include "certify/sphere_sup.h"

namespace pbound {

namespace {
constexpr std::size_t kLieProductBudget = 5000000;

using nlohmann::json;

json mpoly_json(const MPoly& P) {
  json terms = json::array();
  for (const auto& [e, c] : P.terms()) terms.push_back({{"exponents", e}, {"beta_coefficients", c.exact_coefficients()}});
  return terms;
}

std::vector<std::string> rat_list(const std::vector<Rational>& v) {
  std::vector<std::string> s;
  for (const auto& r : v) s.push_back(exact_string(r));
  return s;
}

Rational ipow(const Rational& a, int k) {
  Rational r;
  mpz_pow_ui(r.get_num_mpz_t(), a.get_num_mpz_t(), static_cast<unsigned long>(k));
  mpz_pow_ui(r.get_den_mpz_t(), a.get_den_mpz_t(), static_cast<unsigned long>(k));
  r.canonicalize();
  return r;
}

// The unique positive root of Q, where Q(0) < 0 and Q - Q(0) has nonnegative coefficients and
// is not zero (so Q is strictly increasing on [0, inf)).
RealRoot positive_root(const QPoly& Q) {
  Rational hi = 1;
  while (Q(hi) <= 0) hi *= 2;
  auto roots = isolate_roots(Q, Rational(0), hi, 64);
  if (roots.size() != 1) throw std::logic_error("positive_root: expected exactly one root in (0, hi)");
  return roots.front();
}

// The largest decimal with 16 significant digits that is <= x (x > 0): floor(x 10^k) / 10^k.
Rational decimal_floor(const Rational& x) {
  Integer p10 = 1;
  long k = 0;
  // k = 15 - floor(log10 x), found by scaling x into [10^15, 10^16).
  Rational y = x;
  while (y >= Rational(Integer("10000000000000000"))) { y /= 10; --k; }
  while (y < Rational(Integer("1000000000000000"))) { y *= 10; ++k; }
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), y.get_num_mpz_t(), y.get_den_mpz_t());
  mpz_ui_pow_ui(p10.get_mpz_t(), 10, static_cast<unsigned long>(k < 0 ? -k : k));
  Rational d = k >= 0 ? Rational(f, p10) : Rational(f * p10);
  d.canonicalize();
  return d;
}

// A rational <= the root within 1e-15 relative (the isolating interval has width <= 2^-64
// relative, the decimal truncation loses < 1e-15 relative).
Rational lower_of(const RealRoot& r) {
  if (r.lo == r.hi || r.lo <= 0) return r.lo;
  return decimal_floor(r.lo);
}

std::string order_name(int j) { return j == 0 ? "amplitude" : "order " + std::to_string(j); }
}  // namespace

bool skew_bound_holds(const SkewCertificate& c, int j, const Rational& beta) {
  if (j == 0) {
    const auto& a = c.amplitude;
    return a.c0_power * ipow(beta, a.root) <= ipow(c.problem.R[0], a.root);
  }
  return c.M.at(static_cast<std::size_t>(j - 1))(beta) <= c.problem.R.at(static_cast<std::size_t>(j));
}

Rational skew_bound(const SkewCertificate& c, int j, const Rational& beta) {
  if (j == 0) return c.amplitude.c0_upper * beta;
  return c.M.at(static_cast<std::size_t>(j - 1))(beta);
}

double skew_bound(const SkewCertificate& c, int j, double beta) {
  if (j == 0) return c.amplitude.c0_upper.get_d() * beta;
  double v = 0;
  const auto& cf = c.M.at(static_cast<std::size_t>(j - 1)).coefficients();
  for (std::size_t k = cf.size(); k-- > 0;) v = v * beta + cf[k].get_d();
  return v;
}

SkewCertificate skew_certificate(const SkewProblem& pr) {
  SkewCertificate cert;
  cert.problem = pr;
  ProofLog& log = cert.log;
  const int n = pr.n, p = pr.p;

  {
    json A = json::array();
    for (const auto& row : pr.A) A.push_back(rat_list(row));
    json spec = {{"n", n}, {"p", p}, {"A", A}, {"b", rat_list(pr.b)}, {"R", rat_list(pr.R)}, {"alpha", exact_string(pr.alpha)}};
    if (pr.beta) spec["beta"] = exact_string(*pr.beta);
    if (!pr.metric.empty()) spec["metric"] = rat_list(pr.metric);
    log.add({"spec", "input", "skew-symmetric system of dimension " + std::to_string(n) + ", p = " + std::to_string(p) +
                                  ", alpha = " + exact_string(pr.alpha),
             {}, spec});
  }
  // The hypotheses of Theorem 2, checked exactly again (the parser already rejected bad input).
  const auto& D = pr.metric;
  if (!D.empty() && static_cast<int>(D.size()) != n) throw std::logic_error("skew_certificate: metric of the wrong size");
  for (const auto& d : D)
    if (d <= 0) throw std::logic_error("skew_certificate: the metric is not positive definite");
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      if (metric_weight(D, i) * pr.A[i][k] != -metric_weight(D, k) * pr.A[k][i])
        throw std::logic_error("skew_certificate: A is not skew-symmetric (in the metric D)");
  if (D.empty())
    log.add({"skew_symmetry", "Theorem 2 hypothesis: A' = -A (exact comparison of all entries)",
             "A[i][k] = -A[k][i] for all i, k, hence x'Ax = 0 for every x", {"spec"}, json::object()});
  else
    log.add({"skew_symmetry", "Theorem 2 hypothesis in the metric |x|_D^2 = sum D_i x_i^2: A'D + DA = 0 (exact comparison)",
             "D_i A[i][k] = -D_k A[k][i] for all i, k, hence x'DAx = 0 for every x; D = (" +
                 [&] {
                   std::string s;
                   for (std::size_t i = 0; i < D.size(); ++i) s += (i ? ", " : "") + exact_string(D[i]);
                   return s;
                 }() + "), all > 0",
             {"spec"}, {{"metric", rat_list(D)}}});
  int rk = rank(kalman_matrix(pr.A, pr.b));
  if (rk < n) throw std::logic_error("skew_certificate: (A, b) is not controllable");
  log.add({"controllability", "Theorem 2 hypothesis: (A, b) controllable (exact rank of the Kalman matrix)",
           "rank [b, Ab, ..., A^(n-1) b] = " + std::to_string(rk) + " = n", {"spec"}, {{"rank", rk}}});

  // The closed loop on the hemisphere (see hemisphere_field.cpp for the derivation).
  HemisphereField& f = cert.field;
  f = hemisphere_field(pr.A, pr.b, pr.alpha, pr.metric);
  const auto names = f.names();
  {
    json comps = json::array();
    for (const auto& c : f.field) comps.push_back(mpoly_json(c));
    log.add({"hemisphere_field",
             "Section 3.2, change of variables w = x/sqrt(G), s = 1/sqrt(G), tau = s^(1/q) (uses x'Ax = 0)",
             "2 alpha - 1 = " + std::to_string(f.m) + "/" + std::to_string(f.q) + "; u = " + f.u.to_string(names) +
                 "; variables (" + [&] {
                   std::string s;
                   for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
                   return s;
                 }() + ") on |w|^2 + tau^(2q) = 1",
             {"spec", "skew_symmetry"},
             {{"q", f.q}, {"m", f.m}, {"variables", names}, {"u", mpoly_json(f.u)}, {"field", comps}}});
  }

  // U^(j) = L^j u (replaces the paper's Assertion 2 formula by its hemisphere form).
  cert.U.push_back(f.u);
  auto uid = [](int j) { return "U[" + std::to_string(j) + "]"; };
  log.add({uid(0), "Theorem 2, feedback (Yfeed) on the hemisphere", "U = " + f.u.to_string(names), {"hemisphere_field"},
           {{"terms", mpoly_json(f.u)}}});
  // Budget: the number of products a Lie derivative forms (terms of U^(j-1) times terms of the
  // field). Past it the exact expansion would run for minutes and use gigabytes: refuse instead.
  std::size_t field_terms = 0;
  for (const auto& c : f.field) field_terms += c.size();
  for (int j = 1; j <= p; ++j) {
    std::size_t products = cert.U.back().size() * field_terms;
    if (products > kLieProductBudget)
      throw InputError("p", "U^(" + std::to_string(j) + ") would take about " + std::to_string(products) +
                                " term products, beyond the budget of " + std::to_string(kLieProductBudget) +
                                " for the exact expansion (n = " + std::to_string(pr.n) + "); lower p");
    cert.U.push_back(lie_derivative(cert.U.back(), f.field));
    const MPoly& Uj = cert.U.back();
    log.add({uid(j), "Lie derivative along the hemisphere field: U^(j) = L U^(j-1)",
             "U^(" + std::to_string(j) + ") is a polynomial with " + std::to_string(Uj.size()) + " terms, degree " +
                 std::to_string(Uj.total_degree()) + " in (w, tau), degree " + std::to_string(Uj.beta_degree()) + " in beta",
             {uid(j - 1), "hemisphere_field"}, {{"terms", mpoly_json(Uj)}}});
  }

  // M_j(beta) = sum_k beta^k B_{j,k}, where U^(j) = sum_k beta^k P_{j,k}(w, tau) and B_{j,k} >= sup_H |P_{j,k}|
  // (hemisphere_bound.h: triangle inequality over monomials, after the lift that leaves P unchanged on
  // the hemisphere when it is smaller). Valid for every beta > 0 since |U^(j)| <= sum_k beta^k |P_{j,k}|.
  for (int j = 1; j <= p; ++j) {
    const MPoly& Uj = cert.U[j];
    std::vector<Rational> coef(static_cast<std::size_t>(std::max(Uj.beta_degree() + 1, 0)));
    json parts = json::array();
    for (int k = 0; k <= Uj.beta_degree(); ++k) {
      RationalTerms Pk = beta_coefficient(Uj, k);
      if (Pk.empty()) continue;
      HemisphereBound hb = hemisphere_sup_bound(Pk, f.q, pr.metric);
      coef[static_cast<std::size_t>(k)] = hb.upper;
      json monos = json::array();
      for (const auto& [e, c] : hb.rewritten) {
        MonomialSup ms = hemisphere_monomial_sup(e, f.q, pr.metric);
        monos.push_back({{"exponents", e},
                         {"coefficient", exact_string(c)},
                         {"sup_power", exact_string(ms.power)},
                         {"root", ms.root},
                         {"sup_upper", exact_string(ms.upper)},
                         {"exact", ms.exact}});
      }
      parts.push_back({{"beta_power", k}, {"method", hb.method}, {"bound", exact_string(hb.upper)}, {"terms", monos}});
    }
    QPoly Mj(coef);
    cert.M.push_back(Mj);
    log.add({"M[" + std::to_string(j) + "]",
             "Triangle inequality per power of beta; sup over the hemisphere of |w^a tau^c| = prod (e_i/E)^(e_i) "
             "(weighted AM-GM), rounded up; optional lift by (|w|^2 + tau^(2q))^r = 1",
             "sup_t |U^(" + std::to_string(j) + ")(t)| <= M_" + std::to_string(j) + "(beta) = " + Mj.to_string("beta") +
                 " for every beta > 0",
             {uid(j)}, {{"beta_coefficients", Mj.exact_coefficients()}, {"per_beta_power", parts}}});
  }

  // Amplitude: sup_x |b'x| / G^alpha = sup |b'w| s^gamma = |b| sup_{r^2 + s^2 = 1} r s^gamma
  // (Cauchy-Schwarz, equality for x parallel to b) = |b| gamma^(gamma/2) / (1+gamma)^((1+gamma)/2).
  AmplitudeBound& amp = cert.amplitude;
  {
    Rational b2;  // |b|_D^2: b'D x <= |b|_D |x|_D (Cauchy-Schwarz in the metric D)
    for (int i = 0; i < n; ++i) b2 += metric_weight(D, i) * pr.b[i] * pr.b[i];
    Rational gamma(f.m, f.q);
    gamma.canonicalize();
    amp.root = 2 * f.q;
    amp.c0_power = ipow(b2, f.q) * ipow(gamma, f.m) / ipow(1 + gamma, f.q + f.m);
    auto ex = exact_root(amp.c0_power, amp.root);
    amp.c0_exact = ex.has_value();
    amp.c0_upper = ex ? *ex : root_upper(amp.c0_power, amp.root, 64);
    log.add({"amplitude", "Theorem 2: sup_x |nu(x)| = c0 beta, c0 = |b| gamma^(gamma/2) / (1+gamma)^((1+gamma)/2), gamma = 2 alpha - 1",
             "sup |U| = c0 beta with c0^" + std::to_string(amp.root) + " = " + exact_string(amp.c0_power) + ", c0 <= " +
                 exact_string(amp.c0_upper) + (amp.c0_exact ? " (exact)" : " (rounded up)"),
             {"hemisphere_field"},
             {{"c0_power", exact_string(amp.c0_power)}, {"root", amp.root}, {"c0_upper", exact_string(amp.c0_upper)},
              {"exact", amp.c0_exact}}});
  }

  // Largest beta: each M_j has nonnegative coefficients and M_j(0) = 0, so M_j(beta) <= R_j exactly
  // on (0, beta_j] with beta_j the unique positive root of M_j - R_j; likewise c0 beta <= R_0 on
  // (0, beta_0], beta_0 the positive root of c0^(2q) beta^(2q) - R_0^(2q).
  BetaMax& bm = cert.beta_max;
  std::vector<std::string> bc;
  bool first = true;
  for (int j = 0; j <= p; ++j) {
    QPoly Q = j == 0 ? QPoly::monomial(amp.c0_power, amp.root) - QPoly::constant(ipow(pr.R[0], amp.root))
                     : cert.M[j - 1] - QPoly::constant(pr.R[j]);
    if (j > 0 && cert.M[j - 1].is_zero()) continue;  // U^(j) = 0: no constraint
    RealRoot r = positive_root(Q);
    Rational lo = lower_of(r);
    std::string id = "beta_root[" + std::to_string(j) + "]";
    bc.push_back(log.add({id, "exact root isolation: " + order_name(j) + " holds exactly for 0 < beta <= beta_" + std::to_string(j),
                          "beta_" + std::to_string(j) + " is the root of " + Q.to_string("beta") + " in [" +
                              exact_string(r.lo) + ", " + exact_string(r.hi) + "]",
                          {j == 0 ? std::string("amplitude") : "M[" + std::to_string(j) + "]"},
                          {{"polynomial", Q.exact_coefficients()},
                           {"isolating_interval", json::array({exact_string(r.lo), exact_string(r.hi)})},
                           {"lower", exact_string(lo)}}}));
    if (first || lo < bm.lower) {
      bm.binding_order = j;
      bm.exact = r;
      bm.lower = lo;
      first = false;
    }
  }
  for (int j = 0; j <= p; ++j)
    if (!skew_bound_holds(cert, j, bm.lower))
      throw std::logic_error("beta_max: the rational lower approximation fails " + order_name(j));
  log.add({"beta_max", "largest beta with every inequality: the smallest beta_j; verified exactly at the rational lower approximation",
           "beta_max is the root of " + bm.exact.poly.to_string("beta") + " in [" + decimal_string(bm.exact.lo, 16, Rounding::Down) +
               ", " + decimal_string(bm.exact.hi, 16, Rounding::Up) + "] (" + order_name(bm.binding_order) +
               " binds); every inequality holds exactly at beta = " + exact_string(bm.lower),
           bc,
           {{"binding_order", bm.binding_order},
            {"polynomial", bm.exact.poly.exact_coefficients()},
            {"isolating_interval", json::array({exact_string(bm.exact.lo), exact_string(bm.exact.hi)})},
            {"lower", exact_string(bm.lower)}}});

  cert.beta_used = pr.beta ? *pr.beta : bm.lower;
  for (int j = 0; j <= p; ++j) {
    SkewVerdict v{j, pr.R[j], skew_bound(cert, j, cert.beta_used), skew_bound_holds(cert, j, cert.beta_used)};
    cert.verdicts.push_back(v);
    log.add({"verdict[" + std::to_string(j) + "]",
             j == 0 ? "exact comparison (c0 beta)^(2q) <= R_0^(2q)" : "exact evaluation of M_j at beta",
             "at beta = " + exact_string(cert.beta_used) + ": " +
                 (j == 0 ? "c0 beta <= " + decimal_string(v.value, 12, Rounding::Up) + "; (c0 beta)^" + std::to_string(amp.root) +
                               (v.holds ? " <= " : " > ") + "R_0^" + std::to_string(amp.root) + ", R_0 = " + exact_string(v.R)
                         : "M_" + std::to_string(j) + " = " + decimal_string(v.value, 12, Rounding::Up) + (v.holds ? " <= " : " > ") +
                               exact_string(v.R)) +
                 (v.holds ? " (holds)" : " (FAILS)"),
             {j == 0 ? std::string("amplitude") : "M[" + std::to_string(j) + "]"},
             {{"beta", exact_string(cert.beta_used)}, {"value", exact_string(v.value)}, {"R", exact_string(v.R)}, {"holds", v.holds}}});
  }
  return cert;
}

}  // namespace pbound
