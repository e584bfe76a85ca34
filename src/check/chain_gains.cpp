#include "check/chain_gains.h"

#include "check/checker.h"
#include "check/read_exact.h"

namespace pbound::check {

ChainGains theorem1_gains(const std::vector<SaturationTuple>& sigma, const std::vector<Rational>& mu_max, const Rational& R0,
                          const Rational& lambda) {
  const std::size_t n = sigma.size();
  expect(n >= 1 && mu_max.size() + 1 == n, "mu_max must have n - 1 entries");
  expect(lambda >= 1, "lambda must be >= 1 (Theorem 1)");
  expect(R0 > 0, "R_0 must be positive");
  std::vector<Rational> L_mu(n);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    expect(mu_max[i] > 0, "mu_max must be positive");
    L_mu[i] = mu_max[i] * sigma[i].L * sigma[i].alpha / sigma[i].sigma_max;
  }
  L_mu[n - 1] = lambda;
  if (n >= 2) expect(mu_max[n - 2] < Rational(1, 2), "mu_{n-1}^max must be < 1/2 (Section 3.1)");
  for (std::size_t i = 0; i + 2 < n; ++i) expect(mu_max[i] < L_mu[i + 1] / 2, "mu_i^max must be < L_{mu_{i+1}}/2 (Section 3.1)");
  const SaturationTuple& top = sigma[n - 1];
  const Rational c = R0 * top.L * top.alpha / top.sigma_max / lambda;
  // Rows of H from y_i' = c sum_{l > i} y_l + u: with x' = J x + e_n u, y_i' = h_i' J x + h_i' e_n u,
  // so h_i' e_n = 1 and (h_i' J)_m = h_i[m - 1] (m >= 2), (h_i' J)_1 = 0 must equal c sum_{l > i} h_l.
  std::vector<std::vector<Rational>> H(n, std::vector<Rational>(n, Rational(0)));
  std::vector<Rational> above(n, Rational(0));  // sum_{l > i} h_l
  H[n - 1][n - 1] = 1;
  for (std::size_t i = n - 1; i-- > 0;) {
    for (std::size_t m = 0; m < n; ++m) above[m] += H[i + 1][m];
    expect(above[0] == 0, "no H solves eq. (S1)");  // the first column of h_i' J is 0
    for (std::size_t m = 0; m + 1 < n; ++m) H[i][m] = c * above[m + 1];
    H[i][n - 1] = 1;
  }
  ChainGains g;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Rational> k(n);
    for (std::size_t m = 0; m < n; ++m) k[m] = sigma[i].L / L_mu[i] * H[i][m];
    g.k.push_back(k);
    g.a.push_back(i + 1 < n ? Rational(sigma[i + 1].L * mu_max[i] / (L_mu[i + 1] * sigma[i].sigma_max)) : Rational(R0 / sigma[i].sigma_max));
  }
  return g;
}

}  // namespace pbound::check
