// Re-derivation of every rule of a skew-symmetric certificate (Theorem 2; the hemisphere method
// of docs/skew-certificate.md), from the spec and the cited facts only.
#include <algorithm>
#include <map>

#include "check/checker.h"
#include "check/read_exact.h"
#include "check/skew_field.h"
#include "exact/linear_algebra.h"

namespace pbound::check {

namespace {
using nlohmann::json;

SkewSpec spec_of(const Earlier& E) {
  const Fact& spec = E.get("spec");
  expect(spec.rule == "skew.spec", "the fact spec is not a skew.spec");
  return read_skew_spec(spec.data);
}

void expect_same(const MPoly& claimed, const MPoly& derived, const std::string& what) {
  if (claimed == derived) return;
  for (const auto& [e, c] : derived.terms()) {
    auto it = claimed.terms().find(e);
    expect(it != claimed.terms().end() && it->second == c, what + " differs from the rule's at a term");
  }
  throw Mismatch(what + " has a term the rule does not give");
}

// --- bounds on the hemisphere ---------------------------------------------------------
using Terms = std::map<Exponents, Rational>;

void add_term(Terms& P, const Exponents& e, const Rational& c) {
  if (c == 0) return;
  Rational& slot = P[e];
  slot += c;
  if (slot == 0) P.erase(e);
}

// The lift of docs/skew-certificate.md: terms whose weighted degree q|a| + c agree modulo 2q are
// multiplied by (sum D_i w_i^2 + tau^(2q))^r (equal to 1 on the hemisphere) up to the largest in their class.
Terms lift(const Terms& P, int q, const SkewSpec& s) {
  if (P.empty()) return P;
  const int n = static_cast<int>(P.begin()->first.size()) - 1;
  auto degree = [&](const Exponents& e) {
    long d = e.back();
    for (int i = 0; i < n; ++i) d += static_cast<long>(q) * e[static_cast<std::size_t>(i)];
    return d;
  };
  std::map<long, long> top;
  for (const auto& kv : P) {
    long d = degree(kv.first);
    top[d % (2L * q)] = std::max(top.count(d % (2L * q)) ? top[d % (2L * q)] : d, d);
  }
  Terms out;
  for (const auto& [e, c] : P) {
    long d = degree(e);
    long r = (top[d % (2L * q)] - d) / (2L * q);
    Terms term_power{{e, c}};
    for (long k = 0; k < r; ++k) {
      Terms next;
      for (const auto& [g, cg] : term_power)
        for (int i = 0; i <= n; ++i) {
          Exponents h = g;
          h[static_cast<std::size_t>(i)] += i < n ? 2 : 2 * q;
          add_term(next, h, i < n ? cg * s.weight(i) : cg);
        }
      term_power.swap(next);
    }
    for (const auto& [g, cg] : term_power) add_term(out, g, cg);
  }
  return out;
}

// sup over the hemisphere of |w^a tau^c|, to the power 2q: prod (q a_i / N)^(q a_i) (c / N)^c, N = q|a| + c,
// times prod D_i^(-q a_i) in the metric D (w_i^2 = y_i / D_i).
Rational monomial_sup_power(const Exponents& e, int q, const SkewSpec& s) {
  const std::size_t n = e.size() - 1;
  long N = e.back();
  for (std::size_t i = 0; i < n; ++i) N += static_cast<long>(q) * e[i];
  if (N == 0) return Rational(1);  // the constant monomial
  Rational r(1);
  for (std::size_t i = 0; i < n; ++i)
    if (e[i] > 0) r *= power(Rational(static_cast<long>(q) * e[i], N), q * e[i]);
  if (e.back() > 0) r *= power(Rational(e.back(), N), e.back());
  for (std::size_t i = 0; i < n; ++i)
    if (e[i] > 0) r *= power(1 / s.weight(static_cast<int>(i)), q * e[i]);
  return r;
}

void spec_rule(const Fact& f, const Earlier& E) {
  SkewSpec s = read_skew_spec(f.data);
  expect_metric_only_from_a_reduction(s, E);
  expect_theorem2_parameters(s);
}

void skew_symmetry_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  SkewSpec s = spec_of(E);
  expect_skew_symmetric(s);
}

void controllability_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  SkewSpec s = spec_of(E);
  int rk = rank(kalman_matrix(s.A, s.b));
  expect(rk == s.n, "the Kalman matrix has rank " + std::to_string(rk) + " < n");
  expect(integer(f.data, "rank") == rk, "the rank differs");
}

void field_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  E.cited(f, "skew_symmetry", "skew.skew_symmetry");  // the field uses x'Ax = 0
  SkewSpec s = spec_of(E);
  Field F = derive_field(s);
  expect(integer(f.data, "q") == F.q && integer(f.data, "m") == F.m, "q or m differs from 2 alpha - 1");
  expect_same(mpoly(f.data, "u", s.n + 1), F.u, "u");
  const json& comps = field(f.data, "field");
  expect(comps.is_array() && static_cast<int>(comps.size()) == s.n + 1, "the field needs n + 1 components");
  for (int i = 0; i <= s.n; ++i) {
    json c = {{"c", comps[static_cast<std::size_t>(i)]}};
    expect_same(mpoly(c, "c", s.n + 1), F.f[static_cast<std::size_t>(i)], "field component " + std::to_string(i + 1));
  }
}

MPoly U_of(const Fact& f, const Earlier& E, int j, int nv) {
  const Fact& c = E.cited(f, "U[" + std::to_string(j) + "]", "skew.lie");
  expect(integer(c.data, "order") == j, "the cited U[" + std::to_string(j) + "] is not order " + std::to_string(j));
  return mpoly(c.data, "terms", nv);
}

void lie_rule(const Fact& f, const Earlier& E) {
  SkewSpec s = spec_of(E);
  const int j = integer_in(f.data, "order", 0, s.p);
  E.cited(f, "hemisphere_field", "skew.field");
  Field F = derive_field(s);
  const int nv = s.n + 1;
  MPoly derived(nv);
  if (j == 0) {
    derived = F.u;
  } else {
    derived = lie_derivative(U_of(f, E, j - 1, nv), F);
  }
  expect_same(mpoly(f.data, "terms", nv), derived, "U^(" + std::to_string(j) + ")");
}

QPoly M_of(const Fact& f, const Earlier& E, int j) {
  const Fact& c = E.cited(f, "M[" + std::to_string(j) + "]", "skew.M");
  expect(integer(c.data, "order") == j, "the cited M[" + std::to_string(j) + "] is not order " + std::to_string(j));
  return poly(c.data, "beta_coefficients");
}

void m_rule(const Fact& f, const Earlier& E) {
  SkewSpec s = spec_of(E);
  const int j = integer_in(f.data, "order", 1, s.p);
  const int q = integer(E.cited(f, "hemisphere_field", "skew.field").data, "q");
  const int nv = s.n + 1;
  MPoly Uj = U_of(f, E, j, nv);
  const json& parts = field(f.data, "per_beta_power");
  expect(parts.is_array(), "\"per_beta_power\" must be a list");
  std::map<int, const json*> by_power;
  for (const auto& part : parts) {
    expect_keys(part, {"beta_power", "method", "terms", "bound"}, "an entry of \"per_beta_power\"");
    int k = integer(part, "beta_power");
    expect(!by_power.count(k), "a power of beta appears twice");
    by_power[k] = &part;
  }
  std::vector<Rational> coef(static_cast<std::size_t>(std::max(Uj.beta_degree() + 1, 0)));
  for (int k = 0; k <= Uj.beta_degree(); ++k) {
    Terms Pk;
    for (const auto& [e, c] : Uj.terms()) add_term(Pk, e, c.coefficient(k));
    if (Pk.empty()) {
      expect(!by_power.count(k), "beta^" + std::to_string(k) + " has a bound but no terms");
      continue;
    }
    expect(by_power.count(k), "beta^" + std::to_string(k) + " of U^(" + std::to_string(j) + ") has no bound");
    const json& part = *by_power[k];
    const json& method = field(part, "method");
    expect(method.is_string(), "\"method\" must be a string");
    Terms rewritten = method.get<std::string>() == "homogenized" ? lift(Pk, q, s) : Pk;
    expect(method.get<std::string>() == "homogenized" || method.get<std::string>() == "monomial", "unknown method");
    const json& terms = field(part, "terms");
    expect(terms.is_array() && terms.size() == rewritten.size(), "the bounded polynomial of beta^" + std::to_string(k) + " differs");
    Rational bound;
    std::size_t t = 0;
    for (const auto& [e, c] : rewritten) {
      const json& term = terms[t++];
      expect_keys(term, {"exponents", "coefficient", "sup_power", "sup_upper", "root", "exact"}, "a term of a bounded polynomial");
      const json& ex = field(term, "exponents");
      expect(ex.is_array() && std::all_of(ex.begin(), ex.end(), [](const json& x) { return x.is_number_integer(); }),
             "a monomial's exponents are not integers");
      expect(ex == json(e), "the bounded polynomial of beta^" + std::to_string(k) + " has another monomial");
      expect_equal(rational(term, "coefficient"), c, "a coefficient of the bounded polynomial");
      Rational sup = monomial_sup_power(e, q, s);
      expect_equal(rational(term, "sup_power"), sup, "a monomial's sup^(2q)");
      expect(integer(term, "root") == 2 * q, "a monomial's root is not 2q");
      Rational up = rational(term, "sup_upper");
      expect(up >= 0 && power(up, 2 * q) >= sup, "a monomial's sup is not bounded by its sup_upper");
      if (boolean(term, "exact")) expect(power(up, 2 * q) == sup, "a monomial's sup is claimed exact but is not");
      bound += abs_q(c) * up;
    }
    expect_equal(rational(part, "bound"), bound, "the bound of beta^" + std::to_string(k));
    coef[static_cast<std::size_t>(k)] = bound;
  }
  for (const auto& kv : by_power)
    expect(kv.first >= 0 && kv.first < static_cast<int>(coef.size()) && coef[static_cast<std::size_t>(kv.first)] == rational(*kv.second, "bound"),
           "a bound for beta^" + std::to_string(kv.first) + ", which U^(j) does not have");
  expect_equal(poly(f.data, "beta_coefficients"), QPoly(coef), "M_" + std::to_string(j));
}

void amplitude_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  E.cited(f, "hemisphere_field", "skew.field");  // c0 is of the field's feedback: the document lists both premises
  SkewSpec s = spec_of(E);
  int m, q;
  exponents_of(s, m, q);
  Rational b2;
  for (int i = 0; i < s.n; ++i) b2 += s.weight(i) * s.b[i] * s.b[i];  // |b|_D^2
  Rational gamma(m, q);
  gamma.canonicalize();
  Rational c0 = power(b2, q) * power(gamma, m) / power(1 + gamma, q + m);
  expect_equal(rational(f.data, "c0_power"), c0, "c0^(2q)");
  expect(integer(f.data, "root") == 2 * q, "the root is not 2q");
  Rational up = rational(f.data, "c0_upper");
  expect(up >= 0 && power(up, 2 * q) >= c0, "c0_upper is below c0");
  if (boolean(f.data, "exact")) expect(power(up, 2 * q) == c0, "c0 is claimed exact but is not");
}

// Order j's constraint Q(beta) <= 0: M_j(beta) - R_j, or c0^(2q) beta^(2q) - R_0^(2q).
QPoly constraint(const Fact& f, const Earlier& E, const SkewSpec& s, int j) {
  if (j >= 1) return M_of(f, E, j) - QPoly::constant(s.R[static_cast<std::size_t>(j)]);
  const Fact& a = E.cited(f, "amplitude", "skew.amplitude");
  int root = integer(a.data, "root");
  return QPoly::monomial(rational(a.data, "c0_power"), root) - QPoly::constant(power(s.R[0], root));
}

void monotone(const QPoly& Q, int j) {
  expect(Q.coefficient(0) < 0, "order " + std::to_string(j) + ": the constraint is not negative at beta = 0");
  for (int d = 1; d <= Q.degree(); ++d) expect(Q.coefficient(d) >= 0, "order " + std::to_string(j) + ": a negative coefficient");
}

void beta_root_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  SkewSpec s = spec_of(E);
  const int j = integer_in(f.data, "order", 0, s.p);
  QPoly Q = constraint(f, E, s, j);
  monotone(Q, j);
  Algebraic r{poly(f.data, "polynomial"), 0, 0};
  interval(f.data, "isolating_interval", r.lo, r.hi);
  expect_equal(r.poly, Q, "the polynomial of beta_" + std::to_string(j));
  expect(r.lo > 0 && isolates_one_root(r), "the isolating interval does not isolate one positive root");
}

Algebraic root_of(const Fact& f, const Earlier& E, int j) {
  const Fact& c = E.cited(f, "beta_root[" + std::to_string(j) + "]", "skew.beta_root");
  expect(integer(c.data, "order") == j, "the cited beta_root is not order " + std::to_string(j));
  Algebraic r{poly(c.data, "polynomial"), 0, 0};
  interval(c.data, "isolating_interval", r.lo, r.hi);
  return r;
}

void beta_max_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  SkewSpec s = spec_of(E);
  const int b = integer(f.data, "binding_order");
  expect(b >= 0 && b <= s.p, "the binding order is out of range");
  Algebraic root = root_of(f, E, b);
  Algebraic claimed{poly(f.data, "polynomial"), 0, 0};
  interval(f.data, "isolating_interval", claimed.lo, claimed.hi);
  expect(claimed.poly == root.poly && claimed.lo == root.lo && claimed.hi == root.hi, "beta_max is not the binding order's root");
  Rational lower = rational(f.data, "lower");
  expect(lower > 0, "the rational beta must be positive");
  for (int j = 0; j <= s.p; ++j) {
    QPoly Q = constraint(f, E, s, j);
    expect(Q(lower) <= 0, "order " + std::to_string(j) + " fails at the rational beta");
    if (j == b) continue;
    if (Q.degree() <= 0) {
      expect(Q.coefficient(0) < 0, "order " + std::to_string(j) + " never holds");
      continue;  // U^(j) = 0: no constraint
    }
    int c = compare(root_of(f, E, j), root);
    expect(c > 0 || (c == 0 && j > b), "order " + std::to_string(j) + " binds at a smaller beta than the claimed order " + std::to_string(b));
  }
  // Q_b is increasing, so Q_b(lower) <= 0 (checked above) places lower at or below beta_max;
  // and lower is the largest certified beta to the stated precision, within 10^-12 relative.
  expect(root.hi - lower <= lower / Rational(1000000000000), "lower is not within 10^-12 of beta_max");
}

void verdict_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  SkewSpec s = spec_of(E);
  const int j = integer_in(f.data, "order", 0, s.p);
  Rational beta = rational(f.data, "beta");
  expect(beta > 0, "beta must be positive");
  Rational value;
  bool holds;
  if (j == 0) {
    const Fact& a = E.cited(f, "amplitude", "skew.amplitude");
    int root = integer(a.data, "root");
    value = rational(a.data, "c0_upper") * beta;
    holds = rational(a.data, "c0_power") * power(beta, root) <= power(s.R[0], root);
  } else {
    value = M_of(f, E, j)(beta);
    holds = value <= s.R[static_cast<std::size_t>(j)];
  }
  expect_equal(rational(f.data, "value"), value, "the bound at beta");
  expect_equal(rational(f.data, "R"), s.R[static_cast<std::size_t>(j)], "R");
  expect(boolean(f.data, "holds") == holds, "the verdict is flipped");
}
}  // namespace

RuleCheckers skew_rule_checkers() {
  return {{"skew.spec", spec_rule},       {"skew.skew_symmetry", skew_symmetry_rule}, {"skew.controllability", controllability_rule},
          {"skew.field", field_rule},     {"skew.lie", lie_rule},                     {"skew.M", m_rule},
          {"skew.amplitude", amplitude_rule}, {"skew.beta_root", beta_root_rule},     {"skew.beta_max", beta_max_rule},
          {"skew.verdict", verdict_rule}};
}

json skew_final_claims(const std::vector<Fact>& facts, const Earlier& E) {
  SkewSpec s = spec_of(E);
  std::map<int, const Fact*> verdicts;
  const Fact* bm = nullptr;
  bool controllable = false, skew_symmetric = false;
  for (const auto& f : facts) {
    if (f.rule == "skew.verdict") expect(verdicts.emplace(integer(f.data, "order"), &f).second, "an order has two verdicts");
    if (f.rule == "skew.beta_max") {
      expect(bm == nullptr, "the log has two beta_max facts");
      bm = &f;
    }
    if (f.rule == "skew.controllability") controllable = true;
    if (f.rule == "skew.skew_symmetry") skew_symmetric = true;
  }
  // Theorem 2's hypotheses, whether or not a bound rests on them (with p = 0 none does).
  expect(skew_symmetric, "the log does not establish that A is skew-symmetric");
  expect(controllable, "the log does not establish controllability");
  expect(bm != nullptr, "the log has no beta_max");
  Rational beta = s.beta ? *s.beta : rational(bm->data, "lower");
  json claims = {{"system", "skew_symmetric"},
                 {"beta_max_lower", exact_string(rational(bm->data, "lower"))},
                 {"binding_order", integer(bm->data, "binding_order")},
                 {"beta", exact_string(beta)}};
  json v = json::array();
  for (int j = 0; j <= s.p; ++j) {
    auto it = verdicts.find(j);
    expect(it != verdicts.end(), "the log has no verdict for order " + std::to_string(j));
    expect(rational(it->second->data, "beta") == beta, "the verdict of order " + std::to_string(j) + " is not at the beta used");
    v.push_back({{"order", j}, {"holds", boolean(it->second->data, "holds")}});
  }
  claims["verdicts"] = v;
  return claims;
}

}  // namespace pbound::check
