#pragma once
// The feedback of Theorem 1 in the original coordinates x of the chain x_i' = x_{i+1}, x_n' = u:
//   nu(x) = -a_n sigma_n(k_n'x + a_{n-1} sigma_{n-1}(k_{n-1}'x + ... + a_1 sigma_1(k_1'x)))
// (paper, eq. (nested_com_th)), with the gains of the proof of Theorem 1 (end of Section 3.1).
#include <string>
#include <vector>

#include "certify/saturation.h"

namespace pbound {

// m L alpha / sigma_max for a saturation with parameters sp (Section 3.1): with m = mu_i^max it
// is L_{mu_i}, the end of the linear zone of mu_i = m sigma_i(. L_i / L_{mu_i}) / sigma_i^max;
// with m = R_0 and the outer saturation it is alpha-tilde.
Rational scaled_linear_zone(const Rational& m, const SaturationParams& sp);

struct ChainFeedback {
  int n = 0;
  Rational lambda;
  std::vector<std::vector<Rational>> H;  // y = H x (rows y_1..y_n), upper triangular
  std::vector<std::vector<Rational>> k;  // k[i-1] = k_i
  std::vector<Rational> a;               // a[i-1] = a_i
  std::vector<Saturation> sigma;         // sigma_1..sigma_n

  // nu(x), exact. Precondition: x.size() == n.
  Rational operator()(const std::vector<Rational>& x) const;
  // The law written out like the paper's nu(x) in Section 4.1, and the h_i rows.
  std::string formula() const;
};

// The gains for the given saturations, mu^max, R_0 and lambda.
// Preconditions: as for chain_certificate.
ChainFeedback chain_feedback(const std::vector<Saturation>& sigma, const std::vector<SaturationParams>& params,
                             const std::vector<Rational>& mu_max, const Rational& R0, const Rational& lambda);

}  // namespace pbound
