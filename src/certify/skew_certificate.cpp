#include "certify/skew_certificate.h"

#include "exact/input_error.h"

#include <algorithm>
#include <stdexcept>

#include "exact/algebraic.h"
#include "exact/nth_root.h"
#include "certify/hemisphere_bound.h"
#include "certify/sphere_sup.h"
#include "exact/poly_producer.h"
#include "exact/rational_convert.h"

namespace pbound {

namespace {
constexpr std::size_t kLieProductBudget = 5000000;

Rational ipow(const Rational& a, int k) {
  Rational r;
  mpz_pow_ui(r.get_num_mpz_t(), a.get_num_mpz_t(), static_cast<unsigned long>(k));
  mpz_pow_ui(r.get_den_mpz_t(), a.get_den_mpz_t(), static_cast<unsigned long>(k));
  r.canonicalize();
  return r;
}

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
  return c.M.at(static_cast<std::size_t>(j - 1)).approximate(beta);
}

void check_skew_hypotheses(const SkewProblem& pr) {
  // With a diagonal metric D (skew_problem.h), "skew-symmetric" means A'D + DA = 0.
  const auto& D = pr.metric;
  if (!D.empty() && static_cast<int>(D.size()) != pr.n) throw std::logic_error("skew_certificate: metric of the wrong size");
  for (const auto& d : D)
    if (d <= 0) throw std::logic_error("skew_certificate: the metric is not positive definite");
  for (int i = 0; i < pr.n; ++i)
    for (int k = 0; k < pr.n; ++k)
      if (metric_weight(D, i) * pr.A[i][k] != -metric_weight(D, k) * pr.A[k][i])
        throw std::logic_error("skew_certificate: A is not skew-symmetric (in the metric D)");
  if (rank(kalman_matrix(pr.A, pr.b)) < pr.n) throw std::logic_error("skew_certificate: (A, b) is not controllable");
}

std::vector<MPoly> skew_derivatives(const SkewProblem& pr, const HemisphereField& f) {
  // U^(j) = L^j u (the hemisphere form of the paper's Assertion 2 in Section 3.2).
  std::vector<MPoly> U{f.u};
  // Budget: the number of products a Lie derivative forms (terms of U^(j-1) times terms of the
  // field). Past it the exact expansion would run for minutes and use gigabytes: refuse instead.
  std::size_t field_terms = 0;
  for (const auto& c : f.field) field_terms += c.size();
  for (int j = 1; j <= pr.p; ++j) {
    std::size_t products = U.back().size() * field_terms;
    if (products > kLieProductBudget)
      throw InputError("p", "U^(" + std::to_string(j) + ") would take about " + std::to_string(products) +
                                " term products, beyond the budget of " + std::to_string(kLieProductBudget) +
                                " for the exact expansion (n = " + std::to_string(pr.n) + "); lower p");
    U.push_back(lie_derivative(U.back(), f.field));
  }
  return U;
}

// M_j(beta) = sum_k beta^k B_{j,k}, where U^(j) = sum_k beta^k P_{j,k}(w, tau) and B_{j,k} >= sup_H |P_{j,k}|
// (hemisphere_bound.h). Valid for every beta > 0 since |U^(j)| <= sum_k beta^k |P_{j,k}|.
std::vector<BetaPowerBound> order_bound(const MPoly& Uj, int q, const std::vector<Rational>& metric) {
  std::vector<BetaPowerBound> parts;
  for (int k = 0; k <= Uj.beta_degree(); ++k) {
    RationalTerms Pk = beta_coefficient(Uj, k);
    if (!Pk.empty()) parts.push_back({k, hemisphere_sup_bound(Pk, q, metric)});
  }
  return parts;
}

// sup_x |b'x| / G^alpha = sup |b'w| s^gamma = |b| sup_{r^2 + s^2 = 1} r s^gamma (Cauchy-Schwarz,
// equality for x parallel to b) = |b| gamma^(gamma/2) / (1+gamma)^((1+gamma)/2).
AmplitudeBound skew_amplitude(const SkewProblem& pr, const HemisphereField& f) {
  AmplitudeBound amp;
  Rational b2;
  for (int i = 0; i < pr.n; ++i) b2 += metric_weight(pr.metric, i) * pr.b[i] * pr.b[i];  // |b|_D^2 (Cauchy-Schwarz in D)
  Rational gamma(f.m, f.q);
  gamma.canonicalize();
  amp.root = 2 * f.q;
  amp.c0_power = ipow(b2, f.q) * ipow(gamma, f.m) / ipow(1 + gamma, f.q + f.m);
  auto ex = exact_root(amp.c0_power, amp.root);
  amp.c0_exact = ex.has_value();
  amp.c0_upper = ex ? *ex : root_upper(amp.c0_power, amp.root, 64);
  return amp;
}

SkewCertificate skew_certificate(const SkewProblem& pr) {
  SkewCertificate cert;
  cert.problem = pr;
  const int p = pr.p;
  check_skew_hypotheses(pr);
  cert.field = hemisphere_field(pr.A, pr.b, pr.alpha, pr.metric);
  cert.U = skew_derivatives(pr, cert.field);
  for (int j = 1; j <= p; ++j) {
    cert.M_parts.push_back(order_bound(cert.U[j], cert.field.q, pr.metric));
    std::vector<Rational> coef(static_cast<std::size_t>(std::max(cert.U[j].beta_degree() + 1, 0)));
    for (const auto& part : cert.M_parts.back()) coef[static_cast<std::size_t>(part.beta_power)] = part.bound.upper;
    cert.M.push_back(QPoly(coef));
  }
  cert.amplitude = skew_amplitude(pr, cert.field);
  const AmplitudeBound& amp = cert.amplitude;

  // Largest beta: every M_j has nonnegative coefficients and M_j(0) = 0, and the amplitude reads
  // c0^(2q) beta^(2q) <= R_0^(2q): monotone constraints whose smallest root is beta_max.
  std::vector<QPoly> constraints;
  constraints.push_back(QPoly::monomial(amp.c0_power, amp.root) - QPoly::constant(ipow(pr.R[0], amp.root)));
  for (int j = 1; j <= p; ++j) constraints.push_back(cert.M[j - 1] - QPoly::constant(pr.R[j]));
  // The rational beta is a 16-digit decimal at or below the root's lower end.
  auto pick = [](const RealRoot& r) { return r.lo == r.hi ? r.lo : decimal_round(r.lo, 16, Rounding::Down); };
  AdmissibleThreshold t = largest_admissible(constraints, std::nullopt, pick);
  cert.order_roots = t.roots;
  BetaMax& bm = cert.beta_max;
  bm.binding_order = t.binding;
  bm.exact = t.root;
  bm.lower = t.safe;

  cert.beta_used = pr.beta ? *pr.beta : bm.lower;
  for (int j = 0; j <= p; ++j)
    cert.verdicts.push_back({j, pr.R[j], skew_bound(cert, j, cert.beta_used), skew_bound_holds(cert, j, cert.beta_used)});
  return cert;
}

}  // namespace pbound
