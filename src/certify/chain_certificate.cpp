#include "certify/chain_certificate.h"

#include <algorithm>

#include "exact/algebraic.h"
#include "exact/bell.h"
#include "exact/input_error.h"
#include "exact/rational_convert.h"

namespace pbound {

namespace {
// `scale` (> 0, so the safe direction is kept) times a certified extremum.
Constant scaled_constant(const CertifiedExtremum& e, const Rational& scale) {
  return {e.bound * scale, {e.enclosure.lo * scale, e.enclosure.hi * scale}, e, scale};
}

// Size of the exact coefficients: the work of the recursion grows with it (README, Numbers).
constexpr std::size_t kExpansionBitBudget = 32000000;

std::size_t coefficient_bits(const QPoly& p) {
  std::size_t b = 0;
  for (const auto& c : p.coefficients()) b += mpz_sizeinbase(c.get_num_mpz_t(), 2) + mpz_sizeinbase(c.get_den_mpz_t(), 2);
  return b;
}

bool same_pieces(const Saturation& a, const Saturation& b) {
  if (a.pieces().size() != b.pieces().size()) return false;
  for (std::size_t i = 0; i < a.pieces().size(); ++i) {
    const auto &x = a.pieces()[i], &y = b.pieces()[i];
    if (x.from != y.from || x.to != y.to || x.poly != y.poly) return false;
  }
  return true;
}
}  // namespace

int earlier_level_with_same_saturation(const ChainProblem& pr, int i) {
  for (int k = 0; k < i; ++k)
    if (same_pieces(pr.sigma[k], pr.sigma[i])) return k;
  return -1;
}

Rational bound_for_order(const ChainProblem& problem, int j) {
  if (!problem.against_min_R || problem.R.size() < 2) return problem.R[static_cast<std::size_t>(j)];
  return *std::min_element(problem.R.begin() + 1, problem.R.end());
}

std::vector<Rational> default_mu_max(const std::vector<SaturationParams>& sp) {
  const int n = static_cast<int>(sp.size());
  std::vector<Rational> mu(static_cast<std::size_t>(std::max(n - 1, 0)));
  if (n < 2) return mu;
  mu[n - 2] = Rational(2, 5);
  for (int i = n - 3; i >= 0; --i) {
    Rational L_next = scaled_linear_zone(mu[i + 1], sp[i + 1]);
    mu[i] = Rational(5, 12) * L_next;
  }
  return mu;
}

void check_mu_constraints(const std::vector<Rational>& mu, const std::vector<SaturationParams>& sp) {
  const int n = static_cast<int>(sp.size());
  if (static_cast<int>(mu.size()) != n - 1)
    throw InputError("mu_max", "needs n - 1 = " + std::to_string(n - 1) + " entries, got " + std::to_string(mu.size()));
  for (int i = 0; i + 1 < n; ++i) {
    std::string f = "mu_max[" + std::to_string(i) + "] (mu_" + std::to_string(i + 1) + "^max)";
    if (mu[i] <= 0) throw InputError(f, "must be positive");
    if (i == n - 2) {
      if (mu[i] >= Rational(1, 2)) throw InputError(f, "must be < 1/2 (Section 3.1)");
    } else {
      Rational L_next = scaled_linear_zone(mu[i + 1], sp[i + 1]);
      if (mu[i] >= L_next / 2)
        throw InputError(f, "must be < L_{mu_" + std::to_string(i + 2) + "}/2 = " + exact_string(L_next / 2) +
                                " (Section 3.1)");
    }
  }
}

std::vector<Membership> chain_memberships(const ChainProblem& pr) {
  std::vector<Membership> out;
  std::vector<SaturationParams> params;
  for (int i = 0; i < pr.n; ++i) {
    int same = earlier_level_with_same_saturation(pr, i);  // decide a shared saturation once
    out.push_back(same >= 0 ? out[same] : check_membership(pr.sigma[i], pr.p, "saturation[" + std::to_string(i) + "]"));
    params.push_back(out.back().params);
  }
  check_mu_constraints(pr.mu_max, params);
  return out;
}

ChainConstants section31_constants(const ChainProblem& pr, const std::vector<Membership>& membership) {
  const int n = pr.n, p = pr.p;
  const Rational& R0 = pr.R[0];
  ChainConstants K;
  for (const auto& m : membership) K.sigma.push_back(m.params);
  // sigma-bar_{i,a} = max |sigma_i^(a)| (Lemma 2); a saturation shared by several levels once.
  for (int i = 0; i < n; ++i) {
    int same = earlier_level_with_same_saturation(pr, i);
    std::vector<Constant> row;
    for (int a = 1; a <= p; ++a)
      row.push_back(same >= 0 ? K.sigma_bar[same][a - 1] : scaled_constant(max_abs_derivative(pr.sigma[i], a), Rational(1)));
    K.sigma_bar.push_back(row);
  }
  // The inner saturations mu_i(s) = mu_i^max sigma_i(s L_i / L_mu_i) / sigma_i^max (Section 3.1).
  for (int i = 0; i + 1 < n; ++i) {
    const auto& sp = K.sigma[i];
    Rational L_mu = scaled_linear_zone(pr.mu_max[i], sp);
    Rational S_mu = sp.S * L_mu / sp.L;
    K.L_mu.push_back(L_mu);
    K.S_mu.push_back(S_mu);
    std::vector<Rational> bars;
    Rational ratio = sp.L / L_mu, ratio_a(1);
    for (int a = 1; a <= p; ++a) {
      ratio_a *= ratio;
      bars.push_back(pr.mu_max[i] / sp.sigma_max * ratio_a * K.sigma_bar[i][a - 1].value);
    }
    K.mu_bar.push_back(bars);
    // b_mu_i = max_{|r| <= S_mu_i + 2 mu_{i-1}^max} |r - mu_i(r)|; with r = t L_mu/L it is
    // (mu_i^max / sigma_i^max) max_{0 <= t <= T} |alpha t - sigma_i(t)|.
    Rational mu_prev = i == 0 ? Rational(0) : pr.mu_max[i - 1];
    Rational T = (S_mu + 2 * mu_prev) * sp.L / L_mu;
    K.b_mu_range.push_back(T);
    K.b_mu.push_back(scaled_constant(max_abs_linear_gap(pr.sigma[i], sp.alpha, T), pr.mu_max[i] / sp.sigma_max));
  }
  // The outer level: alpha_tilde, mu-tilde_{n,q}, and Delta of eq. (sn-sig).
  const auto& spn = K.sigma[n - 1];
  K.alpha_tilde = scaled_linear_zone(R0, spn);
  Rational Lq(1);
  for (int q = 1; q <= p; ++q) {
    Lq *= spn.L;
    K.mu_tilde_n.push_back(R0 * K.sigma_bar[n - 1][q - 1].value * Lq / spn.sigma_max);
  }
  K.Delta = 0;
  if (n >= 2) {
    K.b_under_range = spn.S + 2 * pr.mu_max[n - 2] * spn.L;
    K.b_under = scaled_constant(min_slope(pr.sigma[n - 1], K.b_under_range), Rational(1));
    K.b_over = scaled_constant(max_slope(pr.sigma[n - 1]), Rational(1));
    K.Delta = (K.b_over->value - K.b_under->value) * spn.L * R0 / spn.sigma_max;
  }
  return K;
}

Assertion2 expand_assertion2(const ChainProblem& pr, const ChainConstants& K) {
  const int n = pr.n, p = pr.p;
  const auto& spn = K.sigma[n - 1];
  const QPoly s = QPoly::monomial(Rational(1), 1);
  Assertion2 A;
  auto& Y = A.Y;
  auto& Z = A.Z;
  Y.assign(n, std::vector<QPoly>(p));
  Z.assign(n, std::vector<QPoly>(p));
  A.G.assign(p, {});
  A.P.assign(p, QPoly());
  std::vector<BellRows<QPoly>> bell(n);
  std::size_t expansion_bits = 0;
  for (int j = 1; j <= p; ++j) {
    for (int i = 1; i <= n; ++i) {
      QPoly y;
      if (j == 1) {
        if (i == n) {
          y = QPoly::constant(pr.R[0]);  // Y_{n,1} = mu_n^max = R_0
        } else {
          Rational sum_b = pr.mu_max[i - 1];
          for (int l = i + 1; l <= n - 1; ++l) sum_b += K.b_mu[l - 1].value;
          y = QPoly::constant(K.Delta * spn.S / spn.L) + s * (2 * K.Delta * pr.mu_max[n - 2] + K.alpha_tilde * sum_b);
        }
      } else {
        QPoly sum;
        for (int b = i + 1; b <= n; ++b) sum += Y[b - 1][j - 2];
        y = s * sum * K.alpha_tilde + A.P[j - 2];
      }
      Y[i - 1][j - 1] = y;
      QPoly z = y;
      if (i >= 2)
        for (int a = 1; a <= j; ++a) z += bell[i - 2](j, a) * K.mu_bar[i - 2][a - 1];
      Z[i - 1][j - 1] = z;
      expansion_bits += coefficient_bits(z);
      if (expansion_bits > kExpansionBitBudget)
        throw InputError("p", "the exact expansion of Assertion 2 outgrew its budget of " + std::to_string(kExpansionBitBudget) +
                                  " coefficient bits at Z[" + std::to_string(i) + "," + std::to_string(j) + "] (n = " +
                                  std::to_string(n) + ", p = " + std::to_string(p) + "): lower p or n");
      bell[i - 1].push(z);
    }
    QPoly P;
    for (int q = 1; q <= j; ++q) {
      A.G[j - 1].push_back(bell[n - 1](j, q));
      P += A.G[j - 1].back() * QPoly::monomial(K.mu_tilde_n[q - 1], q);
    }
    A.P[j - 1] = P;
  }
  return A;
}

LambdaMin smallest_lambda(const ChainProblem& pr, const std::vector<QPoly>& P) {
  // P_j(s) <= R_j with s = 1/lambda in (0, 1]: monotone constraints P_j(s) - R_j <= 0.
  std::vector<QPoly> constraints;
  for (int j = 1; j <= pr.p; ++j) constraints.push_back(P[j - 1] - QPoly::constant(bound_for_order(pr, j)));
  // The rational lambda is a 15-digit decimal at or above 1/lo >= lambda_min, s = 1/lambda.
  auto pick = [](const RealRoot& r) {
    Rational lambda = r.lo == r.hi ? Rational(1 / r.lo) : decimal_round(1 / r.lo, 15, Rounding::Up);
    return Rational(1 / std::max(lambda, Rational(1)));
  };
  AdmissibleThreshold t = largest_admissible(constraints, Rational(1), pick, 60);
  LambdaMin lm;
  lm.is_one = t.capped;
  lm.upper = 1 / t.safe;
  if (!t.capped) {
    const RealRoot& r = t.root;
    lm.binding_order = t.binding + 1;
    lm.exact = RealRoot{r.poly.reversed(r.poly.degree()), 1 / r.hi, 1 / r.lo, r.multiplicity};
  }
  return lm;
}

std::vector<OrderVerdict> chain_verdicts(const ChainProblem& pr, const std::vector<QPoly>& P, const Rational& lambda) {
  std::vector<OrderVerdict> out;
  for (int j = 1; j <= pr.p; ++j) {
    OrderVerdict v{j, bound_for_order(pr, j), P[j - 1](1 / lambda), false};
    v.holds = v.value <= v.R;
    out.push_back(v);
  }
  return out;
}

ChainCertificate chain_certificate(const ChainProblem& pr) {
  ChainCertificate cert;
  cert.problem = pr;
  cert.membership = chain_memberships(pr);
  cert.constants = section31_constants(pr, cert.membership);
  cert.bounds = expand_assertion2(pr, cert.constants);
  cert.lambda_min = smallest_lambda(pr, cert.bounds.P);
  cert.lambda_used = pr.lambda ? *pr.lambda : cert.lambda_min.upper;
  cert.verdicts = chain_verdicts(pr, cert.bounds.P, cert.lambda_used);
  cert.feedback = chain_feedback(pr.sigma, cert.constants.sigma, pr.mu_max, pr.R[0], cert.lambda_used);
  return cert;
}

}  // namespace pbound
