#include "proof/emit/rule_docs.h"

#include <stdexcept>

#include "proof/format/rules.h"

namespace pbound {

const std::vector<RuleDoc>& rule_docs() {
  static const std::vector<RuleDoc> table = {
      // Theorem 1: integrator chains (Section 3.1).
      {"chain.spec", "Theorem 1, input",
       "the problem: chain length, order, bounds, saturations",
       "none (the first fact of a chain log, or the third after lti.spec and lti.reduction)",
       "n >= 1, p >= 0; R has p + 1 entries, all > 0; mu_max has n - 1 entries; lambda, when given, >= 1; saturations: n lists of pieces {from, to, coefficients} (from a rational, to a rational or \"inf\", coefficients a poly), each number exact; whether a list is a saturation in S(p) is decided at sigma<i>."},
      {"chain.saturation", "Definition 2 (S(p))",
       "sigma_i is odd, C^p, alpha r on [0, L], sigma_max beyond S, 0 < sigma <= sigma_max in between",
       "spec",
       "the pieces of saturations[level - 1] are in S(p): contiguous from 0 (each piece's from the previous one's to, from < to), only the last unbounded (to \"inf\"); the first piece alpha r with alpha > 0; the last a positive constant; derivatives 0..p equal from both sides at every breakpoint (every piece boundary but 0). The linear run is the longest run of pieces from the first that equal alpha r, the constant run the longest run at the end that equal the last piece's constant; they must not overlap. On every piece strictly between them, sigma > 0 on (from, to] and sigma <= sigma_max on [from, to] (Sturm sequences). sigma_max (the constant), L (the linear run's end), S (the constant run's start), alpha equal these; breakpoints: a list of {r, derivatives}, one per breakpoint in increasing order, derivatives the values of sigma^(0..p) at r; transition_pieces: a list of {from, to}, the pieces between the two runs in order."},
      {"chain.sigma_bar", "Lemma 2",
       "an upper bound on max_r |sigma_i^(a)(r)|, with an enclosure of the max",
       "sigma<level> (chain.saturation of that level)",
       "1 <= order <= p, level the cited saturation's; scale = 1; value = scale extremum; enclosure = scale extremum_enclosure; with [lo, hi] = extremum_enclosure: on every piece (r >= 0) hi - sigma^(order) >= 0 and hi + sigma^(order) >= 0 (Sturm); value >= hi; the witness, a point r >= 0 of the domain, reaches |sigma^(order)(r)| >= lo: a rational r; an algebraic r (its polynomial has exactly one root in the isolating interval, and some rational point of that interval reaches lo: pbound's checker tries midpoints, bisecting towards the root up to 400 times); or infinity (an unbounded constant last piece, where sigma^(order) tends to its constant for order 0 and to 0 above)."},
      {"chain.mu_params", "Section 3.1",
       "L_mu_i = mu_i^max L_i alpha_i / sigma_i^max, S_mu_i = S_i L_mu_i / L_i, and the constraints on mu_i^max",
       "spec, sigma<level>, and mu<level+1> when level < n - 1",
       "mu_max equals the spec's mu_level^max, > 0; L = mu_max L_i alpha_i / sigma_max_i; S = S_i L / L_i (the 4-tuple of the cited saturation); mu_{n-1}^max < 1/2, or mu_i^max < L / 2 of the cited mu<level+1>."},
      {"chain.mu_bar", "Section 3.1",
       "mu-bar_{i,a} = (mu_i^max / sigma_i^max) (L_i / L_mu_i)^a sigma-bar_{i,a}",
       "mu<level>, sigma<level>, sigma<level>.bar<order>",
       "value = (mu_max / sigma_max) (L_i / L_mu)^order times the cited sigma-bar's value."},
      {"chain.b_mu", "Section 3.1, eq. (si-sig)",
       "an upper bound on b_mu_i = max |r - mu_i(r)| over |r| <= S_mu_i + 2 mu_{i-1}^max",
       "mu<level>, sigma<level>, and mu<level-1> when level > 1",
       "T = (S_mu + 2 mu_{level-1}^max) L_i / L_mu (mu_0^max = 0); scale = mu_max / sigma_max; the extremum of |alpha_i r - sigma_i(r)| over [0, T] (the pieces clipped to [0, T], unscaled) checked as for chain.sigma_bar against extremum_enclosure, with extremum in the role of value (extremum >= hi); value = scale extremum, enclosure = scale extremum_enclosure."},
      {"chain.alpha_tilde", "Section 3.1",
       "alpha-tilde = R_0 L_n alpha_n / sigma_n^max",
       "spec, sigma<n>",
       "value = R_0 L_n alpha_n / sigma_n^max."},
      {"chain.mu_tilde", "Section 3.1, after Assertion 2",
       "mu-tilde_{n,q} = R_0 sigma-bar_{n,q} L_n^q / sigma_n^max",
       "spec, sigma<n>, sigma<n>.bar<order>",
       "value = R_0 (sigma-bar value) L_n^order / sigma_n^max."},
      {"chain.b_under", "Section 3.1",
       "a lower bound on min sigma_n(r)/r over 0 < r <= S_n + 2 mu_{n-1}^max L_n",
       "spec, sigma<n> (n >= 2)",
       "n >= 2; T = S_n + 2 mu_{n-1}^max L_n; scale = 1, value = extremum, enclosure = extremum_enclosure = [lo, hi]; on every piece of sigma_n clipped to [0, T], sigma_n(r) - lo r >= 0; value <= lo; the witness (as for chain.sigma_bar, within [0, T]) reaches sigma_n(r)/r <= hi, the ratio at r = 0 being sigma_n'(0) and at infinity 0."},
      {"chain.b_over", "Section 3.1",
       "an upper bound on max sigma_n(r)/r over r > 0",
       "sigma<n> (n >= 2)",
       "n >= 2; scale = 1, value = extremum, enclosure = extremum_enclosure = [lo, hi]; on every piece hi r - sigma_n(r) >= 0; value >= hi; the witness (as for chain.sigma_bar) reaches sigma_n(r)/r >= lo, the ratio at r = 0 being sigma_n'(0) and at infinity 0."},
      {"chain.Delta", "Section 3.1, eq. (sn-sig)",
       "Delta = (b-over - b-under) L_n R_0 / sigma_n^max",
       "b_under, b_over, spec, sigma<n>",
       "value = (b_over - b_under) L_n R_0 / sigma_n^max with the cited values."},
      {"chain.Y", "Assertion 2, P_1(i,j)",
       "sup |y_i^(j)| on I_i <= Y_{i,j}(s), s = 1/lambda",
       "order 1: spec, and for level < n: Delta, alpha_tilde, sigma<n>, mu<n-1>, b_mu<l> for level < l < n; order j >= 2: Y[b,j-1] for b > level, alpha_tilde, P[j-1]",
       "in s = 1/lambda: Y_{n,1} = R_0; Y_{i,1} = Delta S_n / L_n + s (2 Delta mu_{n-1}^max + alpha~ (mu_i^max + sum_{i<l<n} b_mu_l)); Y_{i,j} = alpha~ s sum_{b>i} Y_{b,j-1} + P_{j-1}."},
      {"chain.Z", "Assertion 2, P_2(i,j), with Lemma 2",
       "sup |z_i^(j)| on I_i <= Z_{i,j}(s) = Y_{i,j} + sum_a mu-bar_{i-1,a} B_{j,a}(Z_{i-1,1..j-a+1})",
       "Y[level,order]; for level >= 2 also mu<level-1>.bar<a> and Z[level-1,a] for a = 1..order",
       "Z_{1,j} = Y_{1,j}; Z_{i,j} = Y_{i,j} + sum_{a=1..j} mu-bar_{i-1,a} B_{j,a}(Z_{i-1,1}, ..., Z_{i-1,j-a+1}), the Bell polynomials summed over the tuples of eq. (bell)."},
      {"chain.G", "Assertion 2",
       "G_{q,j}(s) = B_{j,q}(Z_{n,1..j-q+1})",
       "Z[n,k] for k = 1..order-q+1",
       "G_{q,j} = B_{j,q}(Z_{n,1}, ..., Z_{n,j-q+1})."},
      {"chain.P", "Assertion 2, P_3(j)",
       "sup_t |U^(j)(t)| <= P_j(1/lambda) = sum_q G_{q,j} mu-tilde_{n,q} s^q",
       "G[q,order] and mu_tilde<q> for q = 1..order",
       "P_j(s) = sum_q G_{q,j}(s) mu-tilde_q s^q."},
      {"chain.amplitude", "Section 3.1 (mu_n^max = R_0)",
       "sup_t |U(t)| <= R_0 for every lambda",
       "spec, sigma<n>",
       "R0 is the spec's R_0 (|sigma_n| <= sigma_n^max was decided at sigma<n>, so |mu_n| <= R_0)."},
      {"chain.lambda_min", "Section 3.1, choice of lambda",
       "the smallest lambda >= 1 with P_j(1/lambda) <= R_j for every j: a root of a rational polynomial (binding order >= 1), or 1 " "(binding order 0), and a rational upper approximation at which every order holds",
       "spec, P[1..p]",
       "every P_j has P_j(0) = 0 and nonnegative coefficients (so P_j(1/lambda) decreases in lambda); upper >= 1 and every order holds at lambda = upper (against R_j, or with against_min_R against min(R_1..R_p), R_0 excluded: this R_j is the one used below and in chain.verdict); is_one: binding_order 0, upper = 1, no polynomial_in_lambda and no isolating_interval; else binding_order b in 1..p, polynomial_in_lambda = lambda^d (P_b(1/lambda) - R_b) with d = deg P_b (compared as polynomials), isolating_interval [lo, hi] with 1 <= lo <= hi holding exactly one of its roots (as P_b(1/lambda) decreases, exactly when P_b(1/lo) >= R_b >= P_b(1/hi)), upper - lo <= 10^-12 upper, and every other order j with P_j(1) > R_j has its threshold (the lambda > 1 with P_j(1/lambda) = R_j) below b's root, or equal to it with j > b."},
      {"chain.verdict", "Assertion 2 at a given lambda",
       "P_j(1/lambda) <= R_j holds or fails, exactly",
       "spec, P[order]",
       "1 <= order <= p; lambda >= 1; value = P_order(1/lambda); R = R_order (or min(R_1..R_p) with against_min_R); holds = (value <= R)."},
      // Theorem 2: skew-symmetric systems (Section 3.2, docs/skew-certificate.md).
      {"skew.spec", "Theorem 2, input",
       "the problem: A, b, p, bounds, alpha, beta (optional), metric D (optional, docs/lti.md)",
       "none (the first fact, or the third after an LTI prefix)",
       "n >= 1, p >= 0; A n x n, b of n entries; R has p + 1 entries, all > 0; alpha >= 1/2; beta > 0 when given; metric, when given, n positive entries, and only after an LTI prefix (a fact lti_reduction of rule lti.reduction earlier in the log, whose lti.link checks that the metric is its D): a skew system of its own is certified in the Euclidean norm."},
      {"skew.skew_symmetry", "Theorem 2 hypothesis",
       "A' = -A (A'D + DA = 0 in the metric D), hence x'Ax = 0",
       "spec",
       "A'D + DA = 0 entry by entry (D the metric, or I)."},
      {"skew.controllability", "Theorem 2 hypothesis",
       "the Kalman matrix [b, Ab, ..., A^(n-1) b] has rank n",
       "spec",
       "rank [b, Ab, ..., A^(n-1) b] = n, exactly; rank = n."},
      {"skew.field", "Section 3.2, hemisphere coordinates (docs/skew-certificate.md)",
       "the closed loop in w = x/sqrt(G), tau = G^(-1/(2q)) is the given polynomial field, u = -beta (b'w) tau^m",
       "spec, skew_symmetry",
       "2 alpha - 1 = m / q in lowest terms, 0 <= m / q <= 64, q <= 1024; u and the n + 1 field components equal the checker's own field, built from A, b, alpha: u = -beta (b'Dw) tau^m, w' = A w + tau^q u (b - w (b'Dw)), tau' = (beta/q) (b'Dw)^2 tau^(q+1+m) (docs/skew-certificate.md)."},
      {"skew.lie", "Assertion 2 (skew case) as Lie derivatives",
       "U^(j) = L U^(j-1) along the hemisphere field (U^(0) = u)",
       "hemisphere_field; U[order-1] for order >= 1",
       "terms equal u (order 0) or the Lie derivative of the cited U^(order-1) along the checker's field."},
      {"skew.M", "Section 3.2, Step 2 made explicit (docs/skew-certificate.md)",
       "sup_t |U^(j)(t)| <= M_j(beta) for every beta > 0: per power of beta, a polynomial equal to the coefficient on the hemisphere " "and the weighted AM-GM sup of each monomial",
       "U[order], hemisphere_field",
       "for each power beta^k of U^(order): the polynomial (lifted by |w|_D^2 + tau^(2q) = 1 to its top weighted degree in each class mod 2q when method is homogenized) term by term, each monomial's sup^(2q) = prod (q a_i / N)^(q a_i) (c / N)^c prod D_i^(-q a_i) (N = q|a| + c), sup_upper^(2q) >= it (equal when exact), bound = sum |coefficient| sup_upper; beta_coefficients = the bounds; every power of beta present exactly once. per_beta_power: a list of {beta_power: int, method: \"monomial\" or \"homogenized\", terms, bound: rational}, one per power of beta that U^(order) has, in any order; either method is accepted, whichever bound is smaller; terms: a list of {exponents, coefficient, sup_power, sup_upper, root: 2q, exact: bool}, one per monomial of the (lifted) polynomial, in increasing lexicographic order of exponents; 0^0 = 1 in the sup formula; exact: false is accepted for any sup_upper that bounds."},
      {"skew.amplitude", "Theorem 2, sup |nu| = c0 beta",
       "c0^(2q) = |b|^(2q) gamma^m / (1 + gamma)^(q+m), c0 <= c0_upper",
       "spec, hemisphere_field",
       "c0_power = |b|_D^(2q) gamma^m / (1 + gamma)^(q+m), gamma = m/q; root = 2q; c0_upper >= 0 with c0_upper^(2q) >= c0_power (equal when exact)."},
      {"skew.beta_root", "Section 3.2, choice of beta",
       "order j holds exactly for 0 < beta <= beta_j, the root of the polynomial in the interval",
       "spec, M[order] (order >= 1) or amplitude (order 0)",
       "polynomial = M_j(beta) - R_j, or c0^(2q) beta^(2q) - R_0^(2q); negative at 0 with nonnegative coefficients above (so it increases on beta > 0); the interval is positive and isolates one root."},
      {"skew.beta_max", "Section 3.2, choice of beta",
       "the largest beta with every inequality: the smallest beta_j, and a rational lower approximation at which every order holds",
       "spec, beta_root[j] and M[j] (or amplitude) for j = 0..p",
       "binding_order b in 0..p; polynomial and interval equal beta_root[b]'s; lower > 0 and every order holds at lower; every other order's root is above b's, or equal with a larger order; root.hi - lower <= 10^-12 lower."},
      {"skew.verdict", "Theorem 2 at a given beta",
       "M_j(beta) <= R_j (or (c0 beta)^(2q) <= R_0^(2q)) holds or fails, exactly",
       "spec, M[order] (or amplitude for order 0)",
       "beta > 0; value = M_order(beta), or c0_upper beta for order 0; R = R_order; holds = (value <= R), or (c0_power beta^(2q) <= R_0^(2q)) for order 0."},
      // Tight certificates (docs/tight-bounds.md): interval branch-and-bound over the ChainBox.
      {"tight.spec", "Theorem 1 feedback, input",
       "the chain's feedback at lambda: saturations, R_0, mu^max, and the gains k_i, a_i of Section 3.1 derived from them; p and " "R_1..R_p to bound tightly",
       "none (the first fact, or the third after an LTI prefix)",
       "system integrator_chain; 1 <= n <= 8, 0 <= p <= 16; R has p entries (orders 1..p), all > 0; every saturation in S(p) as for chain.saturation; lambda >= 1, R0 > 0, mu_max of n - 1 entries > 0, mu_{n-1}^max < 1/2, mu_i^max < L_{mu_{i+1}}/2; k (n rows, row i the gain vector k_i of sigma_i's argument k_i'x) and a equal Theorem 1's gains derived from lambda, R0, mu_max and the saturations' 4-tuples (rows of H solved from eq. (S1): h_n = e_n, h_i'J = c sum_{l>i} h_l', h_i'e_n = 1, c = alpha~/lambda; k_i = (L_i / L_mu_i) h_i, L_mu_n = lambda; a_i = L_{i+1} mu_i^max / (L_mu_{i+1} sigma_i^max), a_n = R0 / sigma_n^max)."},
      {"tight.domain", "docs/where-the-sup-lives.md (clamping)",
       "the sup of |U^(j)| over all states is its max over the box of saturation arguments",
       "tight.spec",
       "reduction chain.clamp; S_i >= the start of sigma_i's last piece; domain_lo_i <= -S_i and S_i <= domain_hi_i; K A K^-1 strictly upper triangular (the clamp's premise); domain_lo <= lo < hi <= domain_hi in every coordinate, [lo, hi] the whole domain unless a shard is named."},
      {"tight.leaf", "docs/tight-bounds.md",
       "U^(j) over the leaf box lies in the enclosure",
       "tight.spec",
       "0 <= order <= p; lo <= hi; the claimed enclosure contains the checker's own enclosure of U^(order) over the box (its jets on outward-rounded dyadic intervals: mean-value forms at Baumann's centers and on monotone faces, the natural extension; where these do not fit in the claim and every saturation argument stays in one polynomial piece over the box, intersected with the range of the checker's second-order dyadic Taylor model); where the enclosure of the whole box does not fit, the box is bisected at the middle of its widest side (absolute widths; the lowest coordinate on ties), up to 64 pieces, and the claim must contain the enclosure of every piece (docs/tight-bounds.md, slack policy). A leaf this does not confirm fails: the checker does not prove such a claim false, it does not confirm it. pbound's checker holds binary exponents within +-10^6 (box ends, and every intermediate of its enclosures): a leaf whose check leaves that range is not confirmed either (\"cannot be re-derived\")."},
      {"tight.witness", "docs/tight-bounds.md",
       "U^(j) at an exact state (a lower bound on the sup)",
       "tight.spec",
       "x is the state whose saturation arguments are w, and value = U^(order)(x), both in exact rationals."},
      {"tight.bound", "docs/tight-bounds.md",
       "the leaves of the bisection tree cover the log's box; the bound is the max of their enclosures; lower <= upper; the status " "follows",
       "tight.domain, the tree's leaves (tight.leaf; among the cites, in the order of the tree's preorder: here the order of cites matters), exactly one tight.witness of the same order",
       "1 <= order <= p; the tree (\"L\" or [coordinate, split point] in preorder) replayed from the domain fact's [lo, hi] with every split point strictly inside its box, at most 4000 splits deep, has exactly the cited leaves, in order, as its leaf boxes, all of this order; chain logs only: the root's lower child may be \"M\" (a mirror leaf, no fact cited), accepted when the root splits at 0 and the log's box [lo, hi] is symmetric about 0 (lo = -hi): every saturation, given by its pieces on r >= 0 and extended as an odd function, has sigma(0) = 0 (its first piece is alpha r), so U^(order) is odd; upper = max over them of |enclosure|; the witness's point w lies in the domain fact's [lo, hi] (a shard's slab); lower = |witness value|; lower <= upper; R = R_order; status CERTIFIED if upper <= R, VIOLATED if lower > R, else UNDECIDED."},
      // Tight certificates of skew-symmetric systems (docs/tight-bounds.md): over the closed hemisphere.
      {"tight.skew.spec", "Theorem 2 feedback, input; metric D: docs/lti.md",
       "the closed loop x' = A x + b nu(x), nu = -beta b'D x / (1 + |x|_D^2)^alpha (|x|_D^2 = sum D_i x_i^2; no metric: D = I), with the " "orders 0..p and R_j to bound tightly",
       "none (the first fact, or the third after an LTI prefix)",
       "system skew_symmetric; R has p + 1 entries (orders 0..p), all > 0; alpha >= 1/2; beta > 0; metric, when given, n positive entries (D; absent: D = I), and only after an LTI prefix, as for skew.spec; D_i A_ij = -D_j A_ji exactly (A'D + DA = 0); (A, b) controllable; q, m from 2 alpha - 1 = m / q (0 <= m / q <= 64, q <= 1024); the checker derives the hemisphere field (with b'D w and |w|_D^2) and U^(0..p) = P_j(w, tau) itself; this checker refuses p > 16, a U^(j) whose derivation would form more than 10^7 term products (decided before it derives U^(j)) and a U^(j) of more than 2*10^5 terms: limits of this checker, not disproofs (the producer writes p <= 12 and forms at most 5*10^6 products)."},
      {"tight.skew.domain", "Section 3.2, hemisphere coordinates (docs/tight-bounds.md)",
       "every state is a point (w, tau), tau > 0, of |w|_D^2 + tau^(2q) = 1, where U^(j) = P_j(w, tau) (tau = 0: the limit at infinity); " "the box prod_i [-c_i, c_i] x [0, 1] contains it",
       "tight.skew.spec",
       "reduction skew.hemisphere; q is the spec's; the domain is [-c_i, c_i] in each w_i with c_i > 0 and c_i^2 D_i >= 1 exactly (D_i w_i^2 <= 1 on the hemisphere; c_i = 1 holds it for D = I), and [0, 1] in tau; the slab as for tight.domain."},
      {"tight.skew.leaf", "docs/tight-bounds.md",
       "P_j over the leaf box's points of the hemisphere lies in the enclosure (empty: the box misses the hemisphere)",
       "tight.skew.spec",
       "0 <= order <= p; lo <= hi; the box is off the hemisphere when the exact range of |w|_D^2 + tau^(2q) = sum D_i w_i^2 + tau^(2q) over it misses 1; if empty: the box is off the hemisphere, and there is no narrowed_lo or narrowed_hi; else, with narrowed_lo and narrowed_hi (both or neither: the box the producer enclosed, narrowed to the hemisphere), lo <= narrowed_lo <= narrowed_hi <= hi and, in each coordinate where an end moved, the closed slab of the box below narrowed_lo (above narrowed_hi) is off the hemisphere, and the claim is judged on the narrowed box instead of the box; if the box (without narrowed fields) is off the hemisphere, any claim holds; else the claimed enclosure contains the checker's own enclosure of P_order over that box narrowed to the hemisphere (each |w_i|, and tau, between the roots of 1 minus the exact range of the other terms, rounded outward), or, where that does not fit, those of the pieces of it bisected on its widest side, up to 64 pieces, each narrowed the same way and holding any claim when off the hemisphere (docs/tight-bounds.md, slack policy). A leaf this does not confirm fails, as in tight.leaf (binary exponents within +-10^6 included)."},
      {"tight.skew.witness", "docs/tight-bounds.md",
       "P_j at an exact rational point of the hemisphere (a lower bound on the sup); the state x = w / tau^q when tau > 0; for q > 1 " "and an irrational tau, a proven rational lower bound on |U^(j)| at the state x instead",
       "tight.skew.spec",
       "a rational point (w, tau) with 0 <= tau <= 1 and |w|_D^2 + tau^(2q) = 1 exactly, value = P_order there exactly, x = w / tau^q (null at tau = 0), no tau and no lower; or point null, the state x, tau = [t_lo, t_hi] with 0 < t_lo <= t_hi <= 1 and (1 + |x|_D^2) t^(2q) - 1 <= 0 at t_lo and >= 0 at t_hi, and lower >= 0 with |U^(order)(x)| >= lower proven by exact bisection of the tau interval (at most 512 halvings)."},
      {"tight.skew.bound", "docs/tight-bounds.md",
       "the leaves of the bisection tree cover the log's box; the bound is the max of their enclosures; lower <= upper; the status " "follows",
       "tight.skew.domain, the tree's leaves (tight.skew.leaf), one tight.skew.witness of the same order",
       "as tight.bound, the witness's point being (w, tau), or for a witness with a tau interval every (x tau^q, tau) with tau in it (the box spanned by its two ends); lower is the witness's |value|, or its proven lower."},
      // General LTI systems (docs/lti.md): the reduction to a certified chain or skew system.
      {"lti.spec", "Section 2.1, input",
       "the system x' = A x + b u",
       "none (the first fact of an LTI log)",
       "A is n x n and b has n >= 1 entries, exact."},
      {"lti.reduction", "Section 2.1 and docs/lti.md",
       "chi_A = critical * stable with stable Hurwitz and critical of degree r; z = M x solves z' = F z + g u; Case 1: F = J_r, g = e_r; " "Case 2: F'D + DF = 0 with D > 0",
       "lti_spec",
       "chi = det(sI - A) (Faddeev-LeVerrier); critical stable = chi; stable Hurwitz (Routh array); critical's roots on the imaginary axis, decided as: critical(-s) = +-critical(s), and writing critical(s) = s^k h(s^2) with h(0) != 0 (k the lowest power present), h has deg h roots in (-inf, 0], counted with multiplicity (Sturm counts on the square-free factors); r = deg critical in 1..n; Pi (r x n) A = A2 Pi, Pi b = B2, rank Pi = r, chi_A2 = critical, (A2, B2) controllable; T r x r of rank r, M = T Pi, F T = T A2, T B2 = g; case integrator_chain: F = J_r, g = e_r, no D; case skew_symmetric: D > 0 of r entries, D_i F_ij = -D_j F_ji, critical square-free."},
      {"lti.link", "docs/lti.md",
       "the chain or skew certificate that follows is for the reduction's (F, g) (and metric D)",
       "lti_reduction and the certified system's spec (the fact spec, tight.spec or tight.skew.spec)",
       "Case 1: the spec is a chain (chain.spec or tight.spec, system integrator_chain) of length r; Case 2: a skew spec (skew.spec or tight.skew.spec) with A = F, b = g and its metric (absent: I) = D, exactly."},
      {"lti.feedback", "docs/lti.md",
       "the certified feedback in the original coordinates, nu(x) = nu_c(M x): Case 1, the gains k_i' M of x and a_i (the saturations " "are the certificate's); Case 2, nu(x) = -beta (form'x) / (1 + sum_i D_i (M_i x)^2)^alpha with form = M' D g",
       "lti_reduction, lti_link",
       "case is the reduction's; Case 1: only k and a, with k = the certified chain's gains (tight.spec's k, or Theorem 1's derived at the recursion's lambda, the spec's, else lambda_min's upper, from the facts sigma<1..n> and the spec's mu_max by the formulas in the checks of tight.spec) times M, row by row, and a the chain's; Case 2: only beta, alpha and form, with beta = the spec's beta, else beta_max's lower; alpha the spec's; form = M' D g (D absent: I). The facts sigma<i>, lambda_min and beta_max are read by id without being cited."},
  };
  return table;
}

const std::vector<LogClaimInfo>& log_claim_table() {
  static const std::vector<LogClaimInfo> table = {
      {"chain.spec",
       "Theorem 1's hypotheses, whether or not a bound cites them: a chain.saturation fact sigma<i> of level i for i = 1..n and a chain.mu_params fact mu<i> of level i for i = 1..n-1; exactly one chain.lambda_min and at least one chain.amplitude; exactly one chain.verdict for each order 1..p, and it is at the lambda used (the spec's, else lambda_min's upper)."},
      {"skew.spec",
       "Theorem 2's hypotheses, whether or not a bound cites them: at least one skew.skew_symmetry and one skew.controllability fact; exactly one skew.beta_max; exactly one skew.verdict for each order 0..p, and it is at the beta used (the spec's, else beta_max's lower)."},
      {"tight.spec",
       "exactly one tight.bound for each order 1..p (the amplitude R_0 holds by construction with the checked gains)."},
      {"tight.skew.spec",
       "exactly one tight.skew.bound for each order 0..p."},
      {"lti.spec",
       "after lti.spec and lti.reduction, a certificate of one of the families above (its own end checks apply), and at least one lti.link and one lti.feedback."},
  };
  return table;
}

const RuleDoc& rule_doc(const std::string& id) {
  for (const auto& d : rule_docs())
    if (d.id == id) return d;
  throw std::logic_error("rule " + id + " has no documentation");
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

std::string rules_markdown() {
  std::string out = "## Rules\n";
  std::string family;
  for (const auto& r : rule_table()) {
    const RuleDoc& d = rule_doc(r.id);
    const std::string f = r.id.substr(0, r.id.rfind('.'));
    if (f != family) {
      family = f;
      out += "\n### Rules " + family + ".*\n";
    }
    out += "\n#### `" + r.id + "`\n\n";
    out += "- claims: " + d.claim + " (" + d.reference + ")\n";
    out += "- cites: " + d.premises + "\n";
    out += "- fields: " + fields_text(r) + "\n";
    out += "- checks: " + d.checks + "\n";
    out += "- statement: `" + r.statement + "`\n";
  }
  out += "\n## Claims at the end of a log\n\n";
  for (const auto& c : log_claim_table()) out += "- a log whose problem is a `" + c.family + "`: " + c.checks + "\n";
  return out;
}

}  // namespace pbound
