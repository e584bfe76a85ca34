#include "optimize/decay_rate.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "exact/half_plane.h"
#include "exact/matrix_poly.h"
#include "exact/rational_convert.h"

namespace pbound {

double spectral_decay(const Eigen::MatrixXd& M) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  if (es.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < M.rows(); ++i) worst = std::max(worst, es.eigenvalues()[i].real());
  return -worst;
}

Eigen::MatrixXd to_eigen(const RationalMatrix& A) {
  const int n = static_cast<int>(A.size());
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = A[i][j].get_d();
  return M;
}

namespace {
// Every root of p has Re < -a.
bool decays_faster_than(const QPoly& p, const Rational& a) { return is_hurwitz(p.compose_affine(Rational(1), -a)); }

// -max Re of the roots of p by Eigen on its companion matrix: not finite when a coefficient
// ratio leaves the doubles (or Eigen fails).
double companion_decay(const QPoly& p) {
  const int d = p.degree();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(d, d);  // companion matrix of p / lead
  const Rational lead = p.coefficient(d);
  for (int i = 0; i + 1 < d; ++i) C(i + 1, i) = 1;
  for (int i = 0; i < d; ++i) C(i, d - 1) = Rational(-p.coefficient(i) / lead).get_d();
  return spectral_decay(C);
}

// Cauchy's bound, exact: every root z of p has |z| < 1 + max_i |p_i / p_d|.
Rational root_modulus_bound(const QPoly& p) {
  const int d = p.degree();
  Rational m;
  for (int i = 0; i < d; ++i) m = std::max(m, abs_q(Rational(p.coefficient(i) / p.coefficient(d))));
  return m + 1;
}
}  // namespace

RationalMatrix chain_linearization(const ChainFeedback& f) {
  // Near 0 each sigma_i(r) = alpha_i r, so the argument of level i is linear in x:
  // g_1 = k_1, g_i = k_i + a_{i-1} alpha_{i-1} g_{i-1}, and nu = -a_n alpha_n g_n' x.
  const int n = f.n;
  std::vector<Rational> g(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::vector<Rational> next = f.k[static_cast<std::size_t>(i)];
    if (i > 0) {
      Rational c = f.a[static_cast<std::size_t>(i - 1)] * f.sigma[static_cast<std::size_t>(i - 1)].pieces().front().poly.coefficient(1);
      for (int j = 0; j < n; ++j) next[static_cast<std::size_t>(j)] += c * g[static_cast<std::size_t>(j)];
    }
    g = next;
  }
  Rational out = -f.a.back() * f.sigma.back().pieces().front().poly.coefficient(1);
  RationalMatrix M(static_cast<std::size_t>(n), std::vector<Rational>(static_cast<std::size_t>(n)));
  for (int i = 0; i + 1 < n; ++i) M[i][i + 1] = 1;
  for (int j = 0; j < n; ++j) M[n - 1][j] += out * g[static_cast<std::size_t>(j)];
  return M;
}

RationalMatrix skew_linearization(const SkewProblem& pr, const Rational& beta) {
  RationalMatrix M = pr.A;
  for (int i = 0; i < pr.n; ++i)
    for (int j = 0; j < pr.n; ++j) M[i][j] -= beta * pr.b[i] * metric_weight(pr.metric, j) * pr.b[j];
  return M;
}

double chain_decay_rate(const ChainFeedback& f) { return spectral_decay(to_eigen(chain_linearization(f))); }

double skew_decay_rate(const SkewProblem& pr, const Rational& beta) { return spectral_decay(to_eigen(skew_linearization(pr, beta))); }

DecayEnclosure polynomial_decay_enclosure(const QPoly& p, double rel_width) {
  // The guess only says where to start: both ends are decided exactly below. Beyond the
  // doubles, start from 0 with Cauchy's bound as the step.
  const double guess = companion_decay(p);
  const Rational tiny = Rational(1) / Rational(mpz_class(1) << 40);
  const bool finite = std::isfinite(guess);
  Rational step = finite ? round_dyadic(Rational(std::max(std::fabs(guess), 1e-12) * 1e-7), 60, Rounding::Up)
                         : root_modulus_bound(p);
  const Rational centre = finite ? round_dyadic(Rational(guess), 60, Rounding::Nearest) : Rational(0);
  Rational lo = centre - step, hi = centre + step;
  for (Rational s = step; !decays_faster_than(p, lo); s *= 2) lo -= s;  // Re < -lo for every root
  for (Rational s = step; decays_faster_than(p, hi); s *= 2) hi += s;   // some root has Re >= -hi
  const Rational width(rel_width);
  while (true) {
    Rational mag = abs(hi) > tiny ? abs(hi) : tiny;
    if (Rational(hi - lo) <= width * mag) break;
    Rational mid = round_dyadic(Rational((lo + hi) / 2), 80, Rounding::Nearest);
    if (!(lo < mid && mid < hi)) break;
    (decays_faster_than(p, mid) ? lo : hi) = mid;
  }
  return {lo, hi};
}

DecayEnclosure decay_rate_enclosure(const RationalMatrix& M, double rel_width) {
  return polynomial_decay_enclosure(characteristic_polynomial(M), rel_width);
}

double polynomial_decay_rate(const QPoly& p) {
  if (p.degree() < 1) return std::numeric_limits<double>::infinity();
  const double rate = companion_decay(p);
  return std::isfinite(rate) ? rate : nearest_double(polynomial_decay_enclosure(p, 1e-6).upper);
}

}  // namespace pbound
