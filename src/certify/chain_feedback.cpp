#include "certify/chain_feedback.h"

#include "exact/feedback_text.h"

namespace pbound {

namespace {
Rational binomial(int n, int k) {
  Integer r;
  mpz_bin_uiui(r.get_mpz_t(), static_cast<unsigned long>(n), static_cast<unsigned long>(k));
  return Rational(r);
}

}  // namespace

Rational scaled_linear_zone(const Rational& m, const SaturationParams& sp) { return m * sp.L * sp.alpha / sp.sigma_max; }

ChainFeedback chain_feedback(const std::vector<Saturation>& sigma, const std::vector<SaturationParams>& sp,
                             const std::vector<Rational>& mu_max, const Rational& R0, const Rational& lambda) {
  const int n = static_cast<int>(sigma.size());
  ChainFeedback f;
  f.n = n;
  f.lambda = lambda;
  f.sigma = sigma;
  const SaturationParams& last = sp[n - 1];
  Rational c = scaled_linear_zone(R0, last) / lambda;  // alpha_tilde / lambda
  f.H.assign(n, std::vector<Rational>(n));
  for (int i = 0; i < n; ++i) {  // row y_{n-i} = sum_k C(i,k) c^k x_{n-k}
    Rational ck(1);
    for (int k = 0; k <= i; ++k) {
      f.H[n - 1 - i][n - 1 - k] = binomial(i, k) * ck;
      ck *= c;
    }
  }
  // L_{mu_i} = mu_i^max L_i alpha_i / sigma_i^max (i < n), L_{mu_n} = lambda.
  std::vector<Rational> L_mu(n);
  for (int i = 0; i + 1 < n; ++i) L_mu[i] = scaled_linear_zone(mu_max[i], sp[i]);
  L_mu[n - 1] = lambda;
  f.k.assign(n, std::vector<Rational>(n));
  f.a.assign(n, Rational(0));
  for (int i = 0; i < n; ++i) {
    Rational scale = sp[i].L / L_mu[i];
    for (int col = 0; col < n; ++col) f.k[i][col] = scale * f.H[i][col];
    f.a[i] = i + 1 < n ? Rational(sp[i + 1].L * mu_max[i] / (L_mu[i + 1] * sp[i].sigma_max)) : Rational(R0 / sp[i].sigma_max);
  }
  return f;
}

Rational ChainFeedback::operator()(const std::vector<Rational>& x) const {
  Rational inner(0);
  for (int i = 0; i < n; ++i) {
    Rational arg = inner;
    for (int c = 0; c < n; ++c) arg += k[i][c] * x[c];
    inner = a[i] * sigma[i](arg);
  }
  return -inner;
}

std::string ChainFeedback::formula() const { return nested_saturation_text(k, a); }

}  // namespace pbound
