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
      {"chain.spec", fields({"n:int", "p:int", "R:rational[]", "mu_max:rational[]", "mu_max_defaulted~:bool", "lambda?:rational", "against_min_R:bool",
               "saturations:list"}),
       "integrator chain of length $n, p = $p, R = $R"},
      {"chain.saturation", fields({"level:int", "sigma_max:rational", "L:rational", "S:rational", "alpha:rational", "breakpoints:list", "transition_pieces:list"}),
       "sigma_$level is in S(p) with (sigma_max, L, S, alpha) = ($sigma_max, $L, $S, $alpha), and |sigma| <= sigma_max"},
      {"chain.sigma_bar", fields({"level:int", "order:int", "value:rational", "scale:rational", "extremum:rational", "enclosure:interval",
               "extremum_enclosure:interval", "witness:object"}),
       "max_r |sigma_$level^($order)(r)| <= $value"},
      {"chain.mu_params", fields({"level:int", "mu_max:rational", "L:rational", "S:rational"}),
       "mu_$level^max = $mu_max, L = $L, S = $S"},
      {"chain.mu_bar", fields({"level:int", "order:int", "value:rational"}),
       "max |mu_$level^($order)| = $value"},
      {"chain.b_mu", fields({"level:int", "T:rational", "scale:rational", "extremum:rational", "extremum_enclosure:interval", "enclosure:interval",
               "witness:object", "value:rational"}),
       "b_mu_$level <= $value"},
      {"chain.alpha_tilde", fields({"value:rational"}),
       "alpha-tilde = $value"},
      {"chain.mu_tilde", fields({"order:int", "value:rational"}),
       "mu-tilde_{n,$order} = $value"},
      {"chain.b_under", fields({"T:rational", "scale:rational", "extremum:rational", "extremum_enclosure:interval", "enclosure:interval", "witness:object",
               "value:rational"}),
       "min_{0<r<=$T} sigma_n(r)/r >= $value"},
      {"chain.b_over", fields({"scale:rational", "extremum:rational", "extremum_enclosure:interval", "enclosure:interval", "witness:object", "value:rational"}),
       "max_{r>0} sigma_n(r)/r <= $value"},
      {"chain.Delta", fields({"value:rational"}),
       "Delta = $value"},
      {"chain.Y", fields({"level:int", "order:int", "s_coefficients:poly"}),
       "|y_$level^($order)| <= $poly(s_coefficients,s) on I_$level"},
      {"chain.Z", fields({"level:int", "order:int", "s_coefficients:poly"}),
       "|z_$level^($order)| <= $poly(s_coefficients,s) on I_$level"},
      {"chain.G", fields({"q:int", "order:int", "s_coefficients:poly"}),
       "G_{$q,$order} = $poly(s_coefficients,s)"},
      {"chain.P", fields({"order:int", "s_coefficients:poly"}),
       "sup_t |U^($order)(t)| <= P_$order(1/lambda), P_$order(s) = $poly(s_coefficients,s)"},
      {"chain.amplitude", fields({"R0:rational"}),
       "sup_t |U(t)| <= R_0 = $R0 for every lambda"},
      {"chain.lambda_min", fields({"is_one:bool", "binding_order:int", "polynomial_in_lambda?:poly", "isolating_interval?:interval", "upper:rational"}),
       "lambda_min <= $upper ~ $dec(upper) (binding order $binding_order; 0: lambda_min = 1)"},
      {"chain.verdict", fields({"order:int", "lambda:rational", "value:rational", "R:rational", "holds:bool"}),
       "at lambda = $lambda: P_$order(1/lambda) ~ $dec(value) against the bound $R, holds: $holds"},
      // Theorem 2: skew-symmetric systems (Section 3.2, docs/skew-certificate.md).
      {"skew.spec", fields({"n:int", "p:int", "A:matrix", "b:rational[]", "R:rational[]", "alpha:rational", "beta?:rational", "metric?:rational[]"}),
       "skew-symmetric system of dimension $n, p = $p, alpha = $alpha, R = $R"},
      {"skew.skew_symmetry", fields({}),
       "A' = -A in the spec's metric, hence x'Ax = 0 for every x"},
      {"skew.controllability", fields({"rank:int"}),
       "rank [b, Ab, ..., A^(n-1) b] = $rank = n"},
      {"skew.field", fields({"q:int", "m:int", "variables~:list", "u:list", "field:list"}),
       "2 alpha - 1 = $m/$q: the closed loop is a polynomial field on |w|^2 + tau^(2q) = 1"},
      {"skew.lie", fields({"order:int", "terms:list"}),
       "U^($order) as a polynomial in (w, tau) with coefficients in Q[beta]"},
      {"skew.M", fields({"order:int", "beta_coefficients:poly", "per_beta_power:list"}),
       "sup_t |U^($order)(t)| <= M_$order(beta) = $poly(beta_coefficients,beta) for every beta > 0"},
      {"skew.amplitude", fields({"c0_power:rational", "root:int", "c0_upper:rational", "exact:bool"}),
       "sup |U| = c0 beta with c0^$root = $c0_power, c0 <= $c0_upper (exact: $exact)"},
      {"skew.beta_root", fields({"order:int", "polynomial:poly", "isolating_interval:interval"}),
       "order $order holds exactly for 0 < beta <= beta_$order, the root of $poly(polynomial,beta) in $isolating_interval"},
      {"skew.beta_max", fields({"binding_order:int", "polynomial:poly", "isolating_interval:interval", "lower:rational"}),
       "beta_max >= $lower ~ $dec(lower): the root of $poly(polynomial,beta) in $isolating_interval (order $binding_order binds)"},
      {"skew.verdict", fields({"order:int", "beta:rational", "value:rational", "R:rational", "holds:bool"}),
       "at beta = $beta, order $order: value ~ $dec(value) against R_$order = $R, holds: $holds"},
      // Tight certificates (docs/tight-bounds.md): interval branch-and-bound over the ChainBox.
      {"tight.spec", fields({"system:string", "n:int", "p:int", "lambda:rational", "R0:rational", "mu_max:rational[]", "R:rational[]", "sigma:list",
               "k:matrix", "a:rational[]"}),
       "the closed loop x_i' = x_{i+1}, x_n' = nu(x) with the nested saturations of Theorem 1 at lambda = $lambda, R_0 = $R0"},
      {"tight.domain", fields({"reduction:string", "doc~:string", "S:rational[]", "domain_lo:rational[]", "domain_hi:rational[]", "lo:rational[]",
               "hi:rational[]", "shard?:object"}),
       "sup over all states of |U^(j)| (j <= p) = max over the box |w_i| <= S_i of the saturation arguments; this log covers " "[$lo, $hi]"},
      {"tight.leaf", fields({"order:int", "lo:rational[]", "hi:rational[]", "enclosure:interval"}),
       "U^($order) over the leaf's box lies in its enclosure"},
      {"tight.witness", fields({"order:int", "w:rational[]", "x:rational[]", "value:rational"}),
       "U^($order) ~ $dec(value) at the witness state (exact in the data)"},
      {"tight.bound", fields({"order:int", "tree:list", "upper:rational", "lower:rational", "R:rational", "status:string"}),
       "max |U^($order)| over the log's box is in [$dec_down(lower), $dec_up(upper)]: $status against R_$order = $R"},
      // Tight certificates of skew-symmetric systems (docs/tight-bounds.md): over the closed hemisphere.
      {"tight.skew.spec", fields({"system:string", "n:int", "p:int", "A:matrix", "b:rational[]", "R:rational[]", "alpha:rational", "beta:rational", "q:int",
               "m:int", "metric?:rational[]"}),
       "the closed loop x' = A x + b nu(x), nu(x) = -beta b'D x / (1 + |x|_D^2)^alpha of Theorem 2 at beta = $beta, alpha = $alpha"},
      {"tight.skew.domain", fields({"reduction:string", "doc~:string", "q:int", "domain_lo:rational[]", "domain_hi:rational[]", "lo:rational[]", "hi:rational[]",
               "shard?:object"}),
       "sup over all states of |U^(j)| (j <= p) = max of |P_j(w, tau)| over the closed hemisphere |w|_D^2 + tau^(2q) = 1, tau >= 0; " "this log covers [$lo, $hi]"},
      {"tight.skew.leaf", fields({"order:int", "lo:rational[]", "hi:rational[]", "enclosure:interval", "empty?:bool", "narrowed_lo?:rational[]",
                                  "narrowed_hi?:rational[]"}),
       "U^($order) over the hemisphere's points of the leaf's box lies in its enclosure"},
      {"tight.skew.witness", fields({"order:int", "point:rational[]|null", "x:rational[]|null", "value?:rational", "tau?:interval", "lower?:rational"}),
       "U^($order) at the witness (its value, or a proven lower bound on its absolute value)"},
      {"tight.skew.bound", fields({"order:int", "tree:list", "upper:rational", "lower:rational", "R:rational", "status:string"}),
       "max |U^($order)| over the log's box is in [$dec_down(lower), $dec_up(upper)]: $status against R_$order = $R"},
      // General LTI systems (docs/lti.md): the reduction to a certified chain or skew system.
      {"lti.spec", fields({"A:matrix", "b:rational[]"}),
       "single-input LTI system x' = A x + b u of dimension $dim(b)"},
      {"lti.reduction", fields({"case:string", "chi:poly", "critical:poly", "stable:poly", "Pi:matrix", "A2:matrix", "B2:rational[]", "T:matrix", "M:matrix",
               "F:matrix", "g:rational[]", "D?:rational[]"}),
       "chi_A = ($poly(critical,s)) ($poly(stable,s)); z = M x solves z' = F z + g u, case $case"},
      {"lti.link", fields({}),
       "the certified system is the reduction's (F, g): its bounds on U^(j) are those of the LTI system"},
      {"lti.feedback", fields({"case:string", "k?:matrix", "a?:rational[]", "beta?:rational", "alpha?:rational", "form?:rational[]"}),
       "the certified feedback in the original coordinates x ($case)"},
  };
  return table;
}

const RuleInfo* find_rule(const std::string& id) {
  for (const auto& r : rule_table())
    if (r.id == id) return &r;
  return nullptr;
}

}  // namespace pbound
