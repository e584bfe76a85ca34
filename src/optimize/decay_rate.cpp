#include "optimize/decay_rate.h"

#include <Eigen/Eigenvalues>
#include <limits>

namespace pbound {

namespace {
double decay(const Eigen::MatrixXd& M) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < M.rows(); ++i) worst = std::max(worst, es.eigenvalues()[i].real());
  return -worst;
}
}  // namespace

double chain_decay_rate(const ChainFeedback& f) {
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
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) M(i, i + 1) = 1;
  for (int j = 0; j < n; ++j) M(n - 1, j) += Rational(out * g[static_cast<std::size_t>(j)]).get_d();
  return decay(M);
}

double skew_decay_rate(const SkewProblem& pr, const Rational& beta) {
  const int n = pr.n;
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Rational d = pr.metric.empty() ? Rational(1) : pr.metric[static_cast<std::size_t>(j)];
      M(i, j) = Rational(pr.A[i][j] - beta * pr.b[i] * d * pr.b[j]).get_d();
    }
  return decay(M);
}

double polynomial_decay_rate(const QPoly& p) {
  const int d = p.degree();
  if (d < 1) return std::numeric_limits<double>::infinity();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(d, d);  // companion matrix of p / lead
  const Rational lead = p.coefficient(d);
  for (int i = 0; i + 1 < d; ++i) C(i + 1, i) = 1;
  for (int i = 0; i < d; ++i) C(i, d - 1) = Rational(-p.coefficient(i) / lead).get_d();
  return decay(C);
}

}  // namespace pbound
