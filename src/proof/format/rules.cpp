#include "proof/format/rules.h"

namespace pbound {

const std::vector<RuleInfo>& rule_table() {
  static const std::vector<RuleInfo> table = {
      // Theorem 1: integrator chains (Section 3.1).
      {"chain.spec", "Theorem 1, input", "the problem: chain length, order, bounds, saturations",
       "n, p, R[0..p], mu_max[1..n-1], mu_max_defaulted, lambda (optional), against_min_R, saturations[i] = pieces {from, to, coefficients}"},
      {"chain.saturation", "Definition 2 (S(p))",
       "sigma_i is odd, C^p, alpha r on [0, L], sigma_max beyond S, 0 < sigma <= sigma_max in between",
       "level, sigma_max, L, S, alpha, breakpoints [{r, derivatives[0..p]}], transition pieces [{from, to}]"},
      {"chain.sigma_bar", "Lemma 2", "an upper bound on max_r |sigma_i^(a)(r)|, with an enclosure of the max",
       "level, order, value, enclosure [lo, hi], witness {kind: rational r | algebraic polynomial, interval | infinity}"},
      {"chain.mu_params", "Section 3.1", "L_mu_i = mu_i^max L_i alpha_i / sigma_i^max, S_mu_i = S_i L_mu_i / L_i, and the constraints on mu_i^max",
       "level, mu_max, L, S"},
      {"chain.mu_bar", "Section 3.1", "mu-bar_{i,a} = (mu_i^max / sigma_i^max) (L_i / L_mu_i)^a sigma-bar_{i,a}", "level, order, value"},
      {"chain.b_mu", "Section 3.1, eq. (si-sig)",
       "an upper bound on b_mu_i = max |r - mu_i(r)| over |r| <= S_mu_i + 2 mu_{i-1}^max",
       "level, T (in sigma_i's scale), scale = mu_i^max / sigma_i^max, extremum, extremum_enclosure, witness, value = scale * extremum"},
      {"chain.alpha_tilde", "Section 3.1", "alpha-tilde = R_0 L_n alpha_n / sigma_n^max", "value"},
      {"chain.mu_tilde", "Section 3.1, after Assertion 2", "mu-tilde_{n,q} = R_0 sigma-bar_{n,q} L_n^q / sigma_n^max", "order, value"},
      {"chain.b_under", "Section 3.1", "a lower bound on min sigma_n(r)/r over 0 < r <= S_n + 2 mu_{n-1}^max L_n",
       "T, value, enclosure, witness"},
      {"chain.b_over", "Section 3.1", "an upper bound on max sigma_n(r)/r over r > 0", "value, enclosure, witness"},
      {"chain.Delta", "Section 3.1, eq. (sn-sig)", "Delta = (b-over - b-under) L_n R_0 / sigma_n^max", "value"},
      {"chain.Y", "Assertion 2, P_1(i,j)", "sup |y_i^(j)| on I_i <= Y_{i,j}(s), s = 1/lambda", "level, order, s_coefficients"},
      {"chain.Z", "Assertion 2, P_2(i,j), with Lemma 2",
       "sup |z_i^(j)| on I_i <= Z_{i,j}(s) = Y_{i,j} + sum_a mu-bar_{i-1,a} B_{j,a}(Z_{i-1,1..j-a+1})", "level, order, s_coefficients"},
      {"chain.G", "Assertion 2", "G_{q,j}(s) = B_{j,q}(Z_{n,1..j-q+1})", "q, order, s_coefficients"},
      {"chain.P", "Assertion 2, P_3(j)", "sup_t |U^(j)(t)| <= P_j(1/lambda) = sum_q G_{q,j} mu-tilde_{n,q} s^q",
       "order, s_coefficients"},
      {"chain.amplitude", "Section 3.1 (mu_n^max = R_0)", "sup_t |U(t)| <= R_0 for every lambda", "R0"},
      {"chain.lambda_min", "Section 3.1, choice of lambda",
       "the smallest lambda >= 1 with P_j(1/lambda) <= R_j for every j: a root of a rational polynomial, and a rational upper approximation at which every order holds",
       "is_one, binding_order, polynomial_in_lambda, isolating_interval, upper"},
      {"chain.verdict", "Assertion 2 at a given lambda", "P_j(1/lambda) <= R_j holds or fails, exactly", "order, lambda, value, R, holds"},
      // Theorem 2: skew-symmetric systems (Section 3.2, docs/skew-certificate.md).
      {"skew.spec", "Theorem 2, input", "the problem: A, b, p, bounds, alpha, beta (optional)", "n, p, A, b, R, alpha, beta"},
      {"skew.skew_symmetry", "Theorem 2 hypothesis", "A' = -A, hence x'Ax = 0", "(none)"},
      {"skew.controllability", "Theorem 2 hypothesis", "the Kalman matrix [b, Ab, ..., A^(n-1) b] has rank n", "rank"},
      {"skew.field", "Section 3.2, hemisphere coordinates (docs/skew-certificate.md)",
       "the closed loop in w = x/sqrt(G), tau = G^(-1/(2q)) is the given polynomial field, u = -beta (b'w) tau^m",
       "q, m, variables, u, field (terms {exponents, beta_coefficients})"},
      {"skew.lie", "Assertion 2 (skew case) as Lie derivatives", "U^(j) = L U^(j-1) along the hemisphere field (U^(0) = u)",
       "order, terms"},
      {"skew.M", "Section 3.2, Step 2 made explicit (docs/skew-certificate.md)",
       "sup_t |U^(j)(t)| <= M_j(beta) for every beta > 0: per power of beta, a polynomial equal to the coefficient on the hemisphere and the weighted AM-GM sup of each monomial",
       "order, beta_coefficients, per_beta_power [{beta_power, method, bound, terms [{exponents, coefficient, sup_power, root, sup_upper, exact}]}]"},
      {"skew.amplitude", "Theorem 2, sup |nu| = c0 beta", "c0^(2q) = |b|^(2q) gamma^m / (1 + gamma)^(q+m), c0 <= c0_upper",
       "c0_power, root, c0_upper, exact"},
      {"skew.beta_root", "Section 3.2, choice of beta", "order j holds exactly for 0 < beta <= beta_j, the root of the polynomial in the interval",
       "order, polynomial, isolating_interval, lower"},
      {"skew.beta_max", "Section 3.2, choice of beta",
       "the largest beta with every inequality: the smallest beta_j, and a rational lower approximation at which every order holds",
       "binding_order, polynomial, isolating_interval, lower"},
      {"skew.verdict", "Theorem 2 at a given beta", "M_j(beta) <= R_j (or (c0 beta)^(2q) <= R_0^(2q)) holds or fails, exactly",
       "order, beta, value, R, holds"},
      // Tight certificates (docs/tight-bounds.md): interval branch-and-bound over the ChainBox.
      {"tight.spec", "Theorem 1 feedback, input", "the chain's feedback (saturations, gains k_i, a_i), p and R to bound tightly",
       "n, p, R, saturations, k, a, (shard)"},
      {"tight.domain", "docs/where-the-sup-lives.md (clamping)", "the sup of |U^(j)| over all states is its max over the box of saturation arguments",
       "reduction, S, domain_lo, domain_hi, lo, hi (the shard's slab)"},
      {"tight.leaf", "docs/tight-bounds.md", "|U^(j)| over the leaf box lies in the enclosure", "order, lo, hi, enclosure"},
      {"tight.witness", "docs/tight-bounds.md", "U^(j) at an exact state (a lower bound on the sup)", "order, w, x, value"},
      {"tight.bound", "docs/tight-bounds.md",
       "the leaves of the bisection tree cover the domain; the bound is the max of their enclosures; the status follows",
       "order, tree, upper, lower, R, status"},
      // Tight certificates of skew-symmetric systems (docs/tight-bounds.md): over the closed hemisphere.
      {"tight.skew.spec", "Theorem 2 feedback, input",
       "the closed loop x' = A x + b nu(x), nu = -beta b'x / (1 + |x|^2)^alpha, with the orders 0..p and R_j to bound tightly",
       "n, p, A, b, R[0..p], alpha, beta, q, m (2 alpha - 1 = m/q)"},
      {"tight.skew.domain", "Section 3.2, hemisphere coordinates (docs/tight-bounds.md)",
       "every state is a point (w, tau), tau > 0, of |w|^2 + tau^(2q) = 1, where U^(j) = P_j(w, tau) (tau = 0: the limit at infinity); the box [-1, 1]^n x [0, 1] contains it",
       "reduction, q, domain_lo, domain_hi, lo, hi (the shard's slab), (shard)"},
      {"tight.skew.leaf", "docs/tight-bounds.md", "P_j over the leaf box's points of the hemisphere lies in the enclosure (empty: the box misses the hemisphere)",
       "order, lo, hi, enclosure, (empty)"},
      {"tight.skew.witness", "docs/tight-bounds.md", "P_j at an exact rational point of the hemisphere (a lower bound on the sup); the state x = w / tau^q when tau > 0; "
       "for q > 1 and an irrational tau, a proven rational lower bound on |U^(j)| at the state x instead",
       "order, point (w, tau), x (null at tau = 0), value; or point null, x, tau [t_lo, t_hi], lower"},
      {"tight.skew.bound", "docs/tight-bounds.md",
       "the leaves of the bisection tree cover the domain; the bound is the max of their enclosures; the status follows",
       "order, tree, upper, lower, R, status"},
      // General LTI systems (docs/lti.md): the reduction to a certified chain or skew system.
      {"lti.spec", "Section 2.1, input", "the system x' = A x + b u", "A, b"},
      {"lti.reduction", "Section 2.1 and docs/lti.md",
       "chi_A = critical * stable with stable Hurwitz and critical of degree r; z = M x solves z' = F z + g u; Case 1: F = J_r, g = e_r; Case 2: F'D + DF = 0 with D > 0",
       "case, chi, critical, stable, Pi, A2, B2, T, M, F, g, D (Case 2)"},
      {"lti.link", "docs/lti.md", "the chain or skew certificate that follows is for the reduction's (F, g) (and metric D)", "(none)"},
      {"lti.feedback", "docs/lti.md", "the certified feedback in the original coordinates, nu(x) = nu_c(M x)", "formula"},
  };
  return table;
}

const RuleInfo* find_rule(const std::string& id) {
  for (const auto& r : rule_table())
    if (r.id == id) return &r;
  return nullptr;
}

}  // namespace pbound
