#include "proof/format/rules.h"

namespace pbound {

namespace {
// Field lists are written compactly: "name:type", "name?:type" (optional), "name~:type"
// (informational, never read by a decision).
std::vector<FieldInfo> fields(std::initializer_list<const char*> specs) {
  std::vector<FieldInfo> out;
  for (const char* s : specs) {
    std::string t = s;
    FieldInfo f;
    std::size_t colon = t.find(':');
    f.name = t.substr(0, colon);
    f.type = t.substr(colon + 1);
    while (!f.name.empty() && (f.name.back() == '?' || f.name.back() == '~')) {
      (f.name.back() == '?' ? f.optional : f.informational) = true;
      f.name.pop_back();
    }
    out.push_back(f);
  }
  return out;
}
}  // namespace

const std::vector<RuleInfo>& rule_table() {
  static const std::vector<RuleInfo> table = {
      // Theorem 1: integrator chains (Section 3.1).
      {"chain.spec", "Theorem 1, input", "the problem: chain length, order, bounds, saturations",
       fields({"n:int", "p:int", "R:rational[]", "mu_max:rational[]", "mu_max_defaulted~:bool", "lambda?:rational", "against_min_R:bool",
               "saturations:list"}),
       "integrator chain of length $n, p = $p, R = $R"},
      {"chain.saturation", "Definition 2 (S(p))",
       "sigma_i is odd, C^p, alpha r on [0, L], sigma_max beyond S, 0 < sigma <= sigma_max in between",
       fields({"level:int", "sigma_max:rational", "L:rational", "S:rational", "alpha:rational", "breakpoints:list", "transition_pieces:list"}),
       "sigma_$level is in S(p) with (sigma_max, L, S, alpha) = ($sigma_max, $L, $S, $alpha), and |sigma| <= sigma_max"},
      {"chain.sigma_bar", "Lemma 2", "an upper bound on max_r |sigma_i^(a)(r)|, with an enclosure of the max",
       fields({"level:int", "order:int", "value:rational", "scale:rational", "extremum:rational", "enclosure:interval",
               "extremum_enclosure:interval", "witness:object"}),
       "max_r |sigma_$level^($order)(r)| <= $value"},
      {"chain.mu_params", "Section 3.1",
       "L_mu_i = mu_i^max L_i alpha_i / sigma_i^max, S_mu_i = S_i L_mu_i / L_i, and the constraints on mu_i^max",
       fields({"level:int", "mu_max:rational", "L:rational", "S:rational"}), "mu_$level^max = $mu_max, L = $L, S = $S"},
      {"chain.mu_bar", "Section 3.1", "mu-bar_{i,a} = (mu_i^max / sigma_i^max) (L_i / L_mu_i)^a sigma-bar_{i,a}",
       fields({"level:int", "order:int", "value:rational"}), "max |mu_$level^($order)| = $value"},
      {"chain.b_mu", "Section 3.1, eq. (si-sig)", "an upper bound on b_mu_i = max |r - mu_i(r)| over |r| <= S_mu_i + 2 mu_{i-1}^max",
       fields({"level:int", "T:rational", "scale:rational", "extremum:rational", "extremum_enclosure:interval", "enclosure:interval",
               "witness:object", "value:rational"}),
       "b_mu_$level <= $value"},
      {"chain.alpha_tilde", "Section 3.1", "alpha-tilde = R_0 L_n alpha_n / sigma_n^max", fields({"value:rational"}), "alpha-tilde = $value"},
      {"chain.mu_tilde", "Section 3.1, after Assertion 2", "mu-tilde_{n,q} = R_0 sigma-bar_{n,q} L_n^q / sigma_n^max",
       fields({"order:int", "value:rational"}), "mu-tilde_{n,$order} = $value"},
      {"chain.b_under", "Section 3.1", "a lower bound on min sigma_n(r)/r over 0 < r <= S_n + 2 mu_{n-1}^max L_n",
       fields({"T:rational", "scale:rational", "extremum:rational", "extremum_enclosure:interval", "enclosure:interval", "witness:object",
               "value:rational"}),
       "min_{0<r<=$T} sigma_n(r)/r >= $value"},
      {"chain.b_over", "Section 3.1", "an upper bound on max sigma_n(r)/r over r > 0",
       fields({"scale:rational", "extremum:rational", "extremum_enclosure:interval", "enclosure:interval", "witness:object", "value:rational"}),
       "max_{r>0} sigma_n(r)/r <= $value"},
      {"chain.Delta", "Section 3.1, eq. (sn-sig)", "Delta = (b-over - b-under) L_n R_0 / sigma_n^max", fields({"value:rational"}),
       "Delta = $value"},
      {"chain.Y", "Assertion 2, P_1(i,j)", "sup |y_i^(j)| on I_i <= Y_{i,j}(s), s = 1/lambda",
       fields({"level:int", "order:int", "s_coefficients:poly"}), "|y_$level^($order)| <= $poly(s_coefficients,s) on I_$level"},
      {"chain.Z", "Assertion 2, P_2(i,j), with Lemma 2",
       "sup |z_i^(j)| on I_i <= Z_{i,j}(s) = Y_{i,j} + sum_a mu-bar_{i-1,a} B_{j,a}(Z_{i-1,1..j-a+1})",
       fields({"level:int", "order:int", "s_coefficients:poly"}), "|z_$level^($order)| <= $poly(s_coefficients,s) on I_$level"},
      {"chain.G", "Assertion 2", "G_{q,j}(s) = B_{j,q}(Z_{n,1..j-q+1})", fields({"q:int", "order:int", "s_coefficients:poly"}),
       "G_{$q,$order} = $poly(s_coefficients,s)"},
      {"chain.P", "Assertion 2, P_3(j)", "sup_t |U^(j)(t)| <= P_j(1/lambda) = sum_q G_{q,j} mu-tilde_{n,q} s^q",
       fields({"order:int", "s_coefficients:poly"}), "sup_t |U^($order)(t)| <= P_$order(1/lambda), P_$order(s) = $poly(s_coefficients,s)"},
      {"chain.amplitude", "Section 3.1 (mu_n^max = R_0)", "sup_t |U(t)| <= R_0 for every lambda", fields({"R0:rational"}),
       "sup_t |U(t)| <= R_0 = $R0 for every lambda"},
      {"chain.lambda_min", "Section 3.1, choice of lambda",
       "the smallest lambda >= 1 with P_j(1/lambda) <= R_j for every j: a root of a rational polynomial (binding order >= 1), or 1 "
       "(binding order 0), and a rational upper approximation at which every order holds",
       fields({"is_one:bool", "binding_order:int", "polynomial_in_lambda?:poly", "isolating_interval?:interval", "upper:rational"}),
       "lambda_min <= $upper ~ $dec(upper) (binding order $binding_order; 0: lambda_min = 1)"},
      {"chain.verdict", "Assertion 2 at a given lambda", "P_j(1/lambda) <= R_j holds or fails, exactly",
       fields({"order:int", "lambda:rational", "value:rational", "R:rational", "holds:bool"}),
       "at lambda = $lambda: P_$order(1/lambda) = $dec(value) against R_$order = $R, holds: $holds"},
      // Theorem 2: skew-symmetric systems (Section 3.2, docs/skew-certificate.md).
      {"skew.spec", "Theorem 2, input", "the problem: A, b, p, bounds, alpha, beta (optional), metric D (optional, docs/lti.md)",
       fields({"n:int", "p:int", "A:matrix", "b:rational[]", "R:rational[]", "alpha:rational", "beta?:rational", "metric?:rational[]"}),
       "skew-symmetric system of dimension $n, p = $p, alpha = $alpha, R = $R"},
      {"skew.skew_symmetry", "Theorem 2 hypothesis", "A' = -A (A'D + DA = 0 in the metric D), hence x'Ax = 0", fields({}),
       "A' = -A in the spec's metric, hence x'Ax = 0 for every x"},
      {"skew.controllability", "Theorem 2 hypothesis", "the Kalman matrix [b, Ab, ..., A^(n-1) b] has rank n", fields({"rank:int"}),
       "rank [b, Ab, ..., A^(n-1) b] = $rank = n"},
      {"skew.field", "Section 3.2, hemisphere coordinates (docs/skew-certificate.md)",
       "the closed loop in w = x/sqrt(G), tau = G^(-1/(2q)) is the given polynomial field, u = -beta (b'w) tau^m",
       fields({"q:int", "m:int", "variables~:list", "u:list", "field:list"}),
       "2 alpha - 1 = $m/$q: the closed loop is a polynomial field on |w|^2 + tau^(2q) = 1"},
      {"skew.lie", "Assertion 2 (skew case) as Lie derivatives", "U^(j) = L U^(j-1) along the hemisphere field (U^(0) = u)",
       fields({"order:int", "terms:list"}), "U^($order) as a polynomial in (w, tau) with coefficients in Q[beta]"},
      {"skew.M", "Section 3.2, Step 2 made explicit (docs/skew-certificate.md)",
       "sup_t |U^(j)(t)| <= M_j(beta) for every beta > 0: per power of beta, a polynomial equal to the coefficient on the hemisphere "
       "and the weighted AM-GM sup of each monomial",
       fields({"order:int", "beta_coefficients:poly", "per_beta_power:list"}),
       "sup_t |U^($order)(t)| <= M_$order(beta) = $poly(beta_coefficients,beta) for every beta > 0"},
      {"skew.amplitude", "Theorem 2, sup |nu| = c0 beta", "c0^(2q) = |b|^(2q) gamma^m / (1 + gamma)^(q+m), c0 <= c0_upper",
       fields({"c0_power:rational", "root:int", "c0_upper:rational", "exact:bool"}),
       "sup |U| = c0 beta with c0^$root = $c0_power, c0 <= $c0_upper (exact: $exact)"},
      {"skew.beta_root", "Section 3.2, choice of beta",
       "order j holds exactly for 0 < beta <= beta_j, the root of the polynomial in the interval",
       fields({"order:int", "polynomial:poly", "isolating_interval:interval"}),
       "order $order holds exactly for 0 < beta <= beta_$order, the root of $poly(polynomial,beta) in $isolating_interval"},
      {"skew.beta_max", "Section 3.2, choice of beta",
       "the largest beta with every inequality: the smallest beta_j, and a rational lower approximation at which every order holds",
       fields({"binding_order:int", "polynomial:poly", "isolating_interval:interval", "lower:rational"}),
       "beta_max >= $lower ~ $dec(lower): the root of $poly(polynomial,beta) in $isolating_interval (order $binding_order binds)"},
      {"skew.verdict", "Theorem 2 at a given beta", "M_j(beta) <= R_j (or (c0 beta)^(2q) <= R_0^(2q)) holds or fails, exactly",
       fields({"order:int", "beta:rational", "value:rational", "R:rational", "holds:bool"}),
       "at beta = $beta, order $order: $dec(value) against R_$order = $R, holds: $holds"},
      // Tight certificates (docs/tight-bounds.md): interval branch-and-bound over the ChainBox.
      {"tight.spec", "Theorem 1 feedback, input",
       "the chain's feedback at lambda: saturations, R_0, mu^max, and the gains k_i, a_i of Section 3.1 derived from them; p and "
       "R_1..R_p to bound tightly",
       fields({"system:string", "n:int", "p:int", "lambda:rational", "R0:rational", "mu_max:rational[]", "R:rational[]", "sigma:list",
               "k:matrix", "a:rational[]"}),
       "the closed loop x_i' = x_{i+1}, x_n' = nu(x) with the nested saturations of Theorem 1 at lambda = $lambda, R_0 = $R0"},
      {"tight.domain", "docs/where-the-sup-lives.md (clamping)",
       "the sup of |U^(j)| over all states is its max over the box of saturation arguments",
       fields({"reduction:string", "doc~:string", "S:rational[]", "domain_lo:rational[]", "domain_hi:rational[]", "lo:rational[]",
               "hi:rational[]", "shard?:object"}),
       "sup over all states of |U^(j)| (j <= p) = max over the box |w_i| <= S_i of the saturation arguments; this log covers "
       "[$lo, $hi]"},
      {"tight.leaf", "docs/tight-bounds.md", "U^(j) over the leaf box lies in the enclosure",
       fields({"order:int", "lo:rational[]", "hi:rational[]", "enclosure:interval"}), "U^($order) over the leaf's box lies in its enclosure"},
      {"tight.witness", "docs/tight-bounds.md", "U^(j) at an exact state (a lower bound on the sup)",
       fields({"order:int", "w:rational[]", "x:rational[]", "value:rational"}), "U^($order) = $dec(value) at the witness state, exactly"},
      {"tight.bound", "docs/tight-bounds.md",
       "the leaves of the bisection tree cover the log's box; the bound is the max of their enclosures; lower <= upper; the status "
       "follows",
       fields({"order:int", "tree:list", "upper:rational", "lower:rational", "R:rational", "status:string"}),
       "max |U^($order)| over the log's box is in [$dec(lower), $dec(upper)]: $status against R_$order = $R"},
      // Tight certificates of skew-symmetric systems (docs/tight-bounds.md): over the closed hemisphere.
      {"tight.skew.spec", "Theorem 2 feedback, input",
       "the closed loop x' = A x + b nu(x), nu = -beta b'x / (1 + |x|^2)^alpha, with the orders 0..p and R_j to bound tightly",
       fields({"system:string", "n:int", "p:int", "A:matrix", "b:rational[]", "R:rational[]", "alpha:rational", "beta:rational", "q:int",
               "m:int"}),
       "the closed loop x' = A x + b nu(x), nu(x) = -beta b'x / (1 + |x|^2)^alpha of Theorem 2 at beta = $beta, alpha = $alpha"},
      {"tight.skew.domain", "Section 3.2, hemisphere coordinates (docs/tight-bounds.md)",
       "every state is a point (w, tau), tau > 0, of |w|^2 + tau^(2q) = 1, where U^(j) = P_j(w, tau) (tau = 0: the limit at infinity); "
       "the box [-1, 1]^n x [0, 1] contains it",
       fields({"reduction:string", "doc~:string", "q:int", "domain_lo:rational[]", "domain_hi:rational[]", "lo:rational[]", "hi:rational[]",
               "shard?:object"}),
       "sup over all states of |U^(j)| (j <= p) = max of |P_j(w, tau)| over the closed hemisphere |w|^2 + tau^(2q) = 1, tau >= 0; "
       "this log covers [$lo, $hi]"},
      {"tight.skew.leaf", "docs/tight-bounds.md",
       "P_j over the leaf box's points of the hemisphere lies in the enclosure (empty: the box misses the hemisphere)",
       fields({"order:int", "lo:rational[]", "hi:rational[]", "enclosure:interval", "empty?:bool"}),
       "U^($order) over the hemisphere's points of the leaf's box lies in its enclosure"},
      {"tight.skew.witness", "docs/tight-bounds.md",
       "P_j at an exact rational point of the hemisphere (a lower bound on the sup); the state x = w / tau^q when tau > 0; for q > 1 "
       "and an irrational tau, a proven rational lower bound on |U^(j)| at the state x instead",
       fields({"order:int", "point:rational[]|null", "x:rational[]|null", "value?:rational", "tau?:interval", "lower?:rational"}),
       "U^($order) at the witness (its value, or a proven lower bound on its absolute value)"},
      {"tight.skew.bound", "docs/tight-bounds.md",
       "the leaves of the bisection tree cover the log's box; the bound is the max of their enclosures; lower <= upper; the status "
       "follows",
       fields({"order:int", "tree:list", "upper:rational", "lower:rational", "R:rational", "status:string"}),
       "max |U^($order)| over the log's box is in [$dec(lower), $dec(upper)]: $status against R_$order = $R"},
      // General LTI systems (docs/lti.md): the reduction to a certified chain or skew system.
      {"lti.spec", "Section 2.1, input", "the system x' = A x + b u", fields({"A:matrix", "b:rational[]"}),
       "single-input LTI system x' = A x + b u of dimension $dim(b)"},
      {"lti.reduction", "Section 2.1 and docs/lti.md",
       "chi_A = critical * stable with stable Hurwitz and critical of degree r; z = M x solves z' = F z + g u; Case 1: F = J_r, g = e_r; "
       "Case 2: F'D + DF = 0 with D > 0",
       fields({"case:string", "chi:poly", "critical:poly", "stable:poly", "Pi:matrix", "A2:matrix", "B2:rational[]", "T:matrix", "M:matrix",
               "F:matrix", "g:rational[]", "D?:rational[]"}),
       "chi_A = ($poly(critical,s)) ($poly(stable,s)); z = M x solves z' = F z + g u, case $case"},
      {"lti.link", "docs/lti.md", "the chain or skew certificate that follows is for the reduction's (F, g) (and metric D)", fields({}),
       "the certified system is the reduction's (F, g): its bounds on U^(j) are those of the LTI system"},
      {"lti.feedback", "docs/lti.md",
       "the certified feedback in the original coordinates, nu(x) = nu_c(M x): Case 1, the gains k_i' M of x and a_i (the saturations "
       "are the certificate's); Case 2, nu(x) = -beta (form'x) / (1 + sum_i D_i (M_i x)^2)^alpha with form = M' D g",
       fields({"case:string", "k?:matrix", "a?:rational[]", "beta?:rational", "alpha?:rational", "form?:rational[]"}),
       "the certified feedback in the original coordinates x ($case)"},
  };
  return table;
}

const RuleInfo* find_rule(const std::string& id) {
  for (const auto& r : rule_table())
    if (r.id == id) return &r;
  return nullptr;
}

std::string fields_text(const RuleInfo& r) {
  if (r.fields.empty()) return "(none)";
  std::string s;
  for (const auto& f : r.fields) {
    s += (s.empty() ? "" : ", ") + f.name + (f.optional ? "?" : "") + ": " + f.type;
    if (f.informational) s += " (informational)";
  }
  return s;
}

}  // namespace pbound
