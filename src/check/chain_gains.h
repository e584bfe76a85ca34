#pragma once
// The gains of Theorem 1's feedback (end of Section 3.1 of the paper), derived by the checker
// from the problem alone: the saturations' 4-tuples, mu_1^max..mu_{n-1}^max, R_0 and lambda.
// A log's gains are accepted only if they equal these (the clamp of the tight domain and the
// feedback in an LTI plant's coordinates both rest on this structure).
//
//   c = alpha~ / lambda,  alpha~ = R_0 L_n alpha_n / sigma_n^max;
//   y = H x with y_i' = c sum_{l > i} y_l + u (eq. (S1)): the rows h_i are solved from that
//     equation itself (h_n = e_n; h_i' J = c sum_{l > i} h_l', h_i' e_n = 1), not from the
//     paper's binomial closed form;
//   L_{mu_i} = mu_i^max L_i alpha_i / sigma_i^max (i < n), L_{mu_n} = lambda;
//   k_i = (L_i / L_{mu_i}) h_i;  a_i = L_{i+1} mu_i^max / (L_{mu_{i+1}} sigma_i^max) (i < n),
//   a_n = R_0 / sigma_n^max.
#include <vector>

#include "check/saturation_membership.h"

namespace pbound::check {

struct ChainGains {
  std::vector<std::vector<Rational>> k;  // k[i-1] = k_i
  std::vector<Rational> a;
};

// Theorem 1's hypotheses on the parameters, checked (Mismatch otherwise): lambda >= 1,
// R_0 > 0, mu_i^max > 0, mu_{n-1}^max < 1/2 and mu_i^max < L_{mu_{i+1}} / 2 (Section 3.1).
// Precondition: sigma has n >= 1 entries, mu_max n - 1.
ChainGains theorem1_gains(const std::vector<SaturationTuple>& sigma, const std::vector<Rational>& mu_max, const Rational& R0,
                          const Rational& lambda);

}  // namespace pbound::check
