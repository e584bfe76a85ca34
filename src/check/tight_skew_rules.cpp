// Checkers of the "tight.skew.*" rules (proof/emit/tight_facts.h): tight bounds of a
// skew-symmetric system (Theorem 2) over the closed hemisphere (docs/tight-bounds.md), in the
// spec's diagonal metric D when it has one (docs/lti.md: A'D + DA = 0, feedback with b'D x and
// |x|_D^2, hemisphere |w|_D^2 + tau^(2q) = 1). The checker derives the hemisphere field and
// U^(0..p) = P_j(w, tau) again from the spec's A, b, metric, alpha, beta (check/skew_field.h,
// the code that checks the recursion's skew logs), re-encloses
// P_j over every leaf with its own outward-rounded arithmetic (check/hemisphere_enclosure.h),
// proves every leaf claimed empty to miss the hemisphere exactly, re-evaluates the witness in
// exact rationals on the hemisphere (or, for q > 1, proves a rational lower bound on |U^(j)| at
// a state whose tau is algebraic), and replays the cover's tree (check/tight_tree.h).
#include <map>

#include "check/checker.h"
#include "check/hemisphere_enclosure.h"
#include "check/read_exact.h"
#include "check/skew_field.h"
#include "check/sturm.h"
#include "check/tight_tree.h"

namespace pbound::check {

namespace {
using nlohmann::json;

// U^(j) grows quickly with j: a log asking for more than this is refused before the checker
// derives it (the producer writes p <= 12, and stops at 5 000 000 term products).
constexpr int kMaxOrder = 16;
constexpr std::size_t kMaxTermProducts = 10000000, kMaxTerms = 200000;

struct SkewTight {
  SkewSpec s;
  int q = 1, m = 0;
  Rational beta;
  std::vector<MPoly> U;          // U^(0..p) over Q[beta], variables w_1..w_n, tau
  std::vector<BoxPolynomial> P;  // U^(j) at beta, for boxes
};

// Validates a tight.skew.spec fact's data and derives the polynomials from it.
SkewTight derive(const json& data) {
  SkewTight t;
  expect(field(data, "system") == "skew_symmetric", "not a skew_symmetric system");
  t.s = read_skew_spec(data);
  const SkewSpec& s = t.s;
  expect_theorem2_parameters(s);
  expect(s.beta.has_value(), "beta must be given");
  expect_skew_symmetric(s);  // x'DAx = 0 (D the metric, or I): what makes the loop the polynomial field
  // Theorem 2's other hypothesis (the closed loop is GAS): (A, b) controllable.
  expect(rank(kalman_matrix(s.A, s.b)) == s.n, "(A, b) is not controllable (Theorem 2)");
  t.beta = *s.beta;
  exponents_of(s, t.m, t.q);
  expect(integer(data, "q") == t.q && integer(data, "m") == t.m, "q or m differs from 2 alpha - 1 = m/q");
  expect(s.p <= kMaxOrder, "p is above this checker's limit of " + std::to_string(kMaxOrder));
  Field F = derive_field(s);
  std::size_t field_terms = 0;
  for (const auto& c : F.f) field_terms += c.size();
  t.U.push_back(F.u);
  for (int j = 1; j <= s.p; ++j) {
    expect(t.U.back().size() * field_terms <= kMaxTermProducts,
           "U^(" + std::to_string(j) + ") would take more term products than this checker's limit to derive");
    t.U.push_back(lie_derivative(t.U.back(), F));
    expect(t.U.back().size() <= kMaxTerms, "U^(" + std::to_string(j) + ") has too many terms to check");
  }
  for (const auto& U : t.U) t.P.emplace_back(U, t.beta);
  return t;
}

const SkewTight& parsed(const json& data) {
  return parsed_once<SkewTight>(data, derive);
}
const SkewTight& spec_of(const Fact& f, const Earlier& e) {
  e.cited(f, "tight.skew.spec");
  return parsed(named_fact(e, "tight.skew.spec").data);
}
std::vector<Rational> point_of(const Fact& f, const char* key, const SkewTight& t) {
  return rationals_of(field(f.data, key), static_cast<std::size_t>(t.s.n + 1), f.id + " " + key);
}

void check_spec(const Fact& f, const Earlier& e) { expect_metric_only_from_a_reduction(parsed(f.data).s, e); }

// docs/tight-bounds.md: every state x is the point w = x s, tau = s^(1/q), s = (1 + |x|_D^2)^(-1/2),
// of the hemisphere H: |w|_D^2 + tau^(2q) = 1, tau in (0, 1]; U^(j)(x) = P_j(w, tau) (the field
// is derived from the spec, so P_j is the checker's own); tau = 0 is the limit |x| -> infinity.
// P_j is continuous and the states are dense in the closed H, so sup over states of |U^(j)| is
// max over H of |P_j|. On H, D_i w_i^2 <= 1, so H lies in the box prod [-c_i, c_i] x [0, 1]
// whenever c_i^2 D_i >= 1 (exact; c_i = 1 without a metric).
void check_domain(const Fact& f, const Earlier& e) {
  const SkewTight& t = spec_of(f, e);
  expect(field(f.data, "reduction") == "skew.hemisphere", "unknown domain reduction");
  expect(integer(f.data, "q") == t.q, "the hemisphere's q differs from the spec's");
  const auto N = static_cast<std::size_t>(t.s.n + 1);
  const std::vector<Rational> dlo = rationals_of(field(f.data, "domain_lo"), N, f.id + " domain_lo");
  const std::vector<Rational> dhi = rationals_of(field(f.data, "domain_hi"), N, f.id + " domain_hi");
  for (int i = 0; i < t.s.n; ++i) {
    const Rational& c = dhi[static_cast<std::size_t>(i)];
    expect(dlo[static_cast<std::size_t>(i)] == -c, "the domain is not symmetric in w_" + std::to_string(i + 1));
    expect(c > 0 && c * c * t.s.weight(i) >= 1,
           "the domain's half-width c in w_" + std::to_string(i + 1) + " has c^2 D_i < 1: it does not hold the hemisphere");
  }
  expect(dlo[N - 1] == 0 && dhi[N - 1] == 1, "the domain's tau range is not [0, 1]");
  check_slab(f, t.s.n + 1);
}

void check_leaf(const Fact& f, const Earlier& e) {
  const SkewTight& t = spec_of(f, e);
  const int j = integer_in(f.data, "order", 0, t.s.p);
  std::vector<Rational> lo = point_of(f, "lo", t), hi = point_of(f, "hi", t);
  for (std::size_t i = 0; i < lo.size(); ++i) expect(lo[i] <= hi[i], "empty box");
  std::vector<Rational> claim = rationals_of(field(f.data, "enclosure"), 2, f.id + " enclosure");
  expect(claim[0] <= claim[1], "the enclosure has lo > hi");
  // The claim is about the box's points of H: a box without any holds every claim, once that is
  // proven. A box marked empty must be one.
  const bool off_hemisphere = misses_hemisphere(lo, hi, t.q, t.s.metric);
  const bool narrowed = f.data.contains("narrowed_lo") || f.data.contains("narrowed_hi");
  if (f.data.value("empty", false)) {
    expect(off_hemisphere, "claimed empty, but the box meets the hemisphere");
    expect(!narrowed, "a leaf claimed empty records no narrowed box");
  }
  if (off_hemisphere && !narrowed) return;
  // A leaf may record the box its claim was enclosed over, narrower than its own: the claim is
  // then judged on that box, once every slab it cuts off the leaf's box is proven to miss H
  // (exactly), so that no point of H in the leaf's box is left out.
  if (narrowed) {
    const std::vector<Rational> a = point_of(f, "narrowed_lo", t), b = point_of(f, "narrowed_hi", t);
    for (std::size_t i = 0; i < lo.size(); ++i) {
      const std::string coordinate = i + 1 == lo.size() ? std::string("tau") : "w_" + std::to_string(i + 1);
      expect(lo[i] <= a[i] && a[i] <= b[i] && b[i] <= hi[i], "the narrowed box is not inside the leaf's box in " + coordinate);
      std::vector<Rational> below = hi, above = lo;
      below[i] = a[i];
      above[i] = b[i];
      expect(a[i] == lo[i] || misses_hemisphere(lo, below, t.q, t.s.metric),
             "the part of the box below the narrowed box in " + coordinate + " meets the hemisphere");
      expect(b[i] == hi[i] || misses_hemisphere(above, hi, t.q, t.s.metric),
             "the part of the box above the narrowed box in " + coordinate + " meets the hemisphere");
    }
    lo = a;
    hi = b;
  }
  const BoxPolynomial& P = t.P[static_cast<std::size_t>(j)];
  require_claim_on_pieces(lo, hi, claim[0], claim[1], [&](std::vector<Rational> a, std::vector<Rational> b) -> std::optional<DInterval> {
    if (!contract_to_hemisphere(a, b, t.q, t.s.metric)) return std::nullopt;  // no point of H in this piece
    return P.enclose(a, b);
  });
}

// Q(t) = U(x t^q, t): U along the ray of the state x, as a polynomial in tau (the checker's own
// substitution, from its own U).
QPoly along_ray(const MPoly& U, const Rational& beta, const std::vector<Rational>& x, int q) {
  std::map<int, Rational> by_degree;
  for (const auto& [e, c] : U.terms()) {
    int k = e.back();
    Rational coef = c(beta);
    for (std::size_t i = 0; i < x.size(); ++i) {
      coef *= power(x[i], e[i]);
      k += q * e[i];
    }
    by_degree[k] += coef;
  }
  std::vector<Rational> coefs(by_degree.empty() ? 0 : static_cast<std::size_t>(by_degree.rbegin()->first) + 1);
  for (const auto& [k, c] : by_degree) coefs[static_cast<std::size_t>(k)] = c;
  return QPoly(coefs);
}

// Bisections of the tau interval before a witness's lower bound counts as unproven.
constexpr int kMaxWitnessBisections = 512;

// A finite witness of q > 1 (docs/tight-bounds.md): the state x (exact rationals), tau =
// G^(-1/(2q)), G = 1 + |x|_D^2, given by an interval [t_lo, t_hi] holding it, and a rational lower
// <= |U^(j)(x)| = |Q(tau)|, Q = U^(j)(x t^q, t). G t^(2q) - 1 increases on t > 0, so its signs
// at the two ends show the root inside; Q's exact range over the interval, bisected with exact
// sign tests, must leave the band (-lower, lower).
void check_algebraic_witness(const Fact& f, const SkewTight& t, int j) {
  expect(!f.data.contains("value"), "a witness with an algebraic tau claims a lower bound, not a value");
  std::vector<Rational> x = rationals_of(field(f.data, "x"), static_cast<std::size_t>(t.s.n), f.id + " x");
  Rational G = 1;
  for (int i = 0; i < t.s.n; ++i) G += t.s.weight(i) * x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
  std::vector<Rational> iv = rationals_of(field(f.data, "tau"), 2, f.id + " tau");
  Rational a = iv[0], b = iv[1];
  expect(0 < a && a <= b && b <= 1, "the tau interval is not inside (0, 1]");
  auto excess = [&](const Rational& s) -> Rational { return G * power(s, 2 * t.q) - 1; };  // not a GMP expression of a temporary
  expect(excess(a) <= 0 && excess(b) >= 0, "the tau interval does not hold the root of (1 + |x|_D^2) t^(2q) - 1");
  const Rational lower = rational(f.data, "lower");
  expect(lower >= 0, "the claimed lower bound is negative");
  if (lower == 0) return;
  const QPoly Q = along_ray(t.U[static_cast<std::size_t>(j)], t.beta, x, t.q);
  for (int step = 0;; ++step) {
    auto [lo, hi] = range_on_nonnegative(Q, a, b);
    if (lo >= lower || hi <= -lower) return;
    expect(step < kMaxWitnessBisections, "|U^(j)| at the witness is not shown >= lower: U^(j) there lies in [" +
                                             exact_string(lo) + ", " + exact_string(hi) + "]");
    Rational mid = (a + b) / 2;
    if (excess(mid) >= 0) b = mid;
    else a = mid;
  }
}

void check_witness(const Fact& f, const Earlier& e) {
  const SkewTight& t = spec_of(f, e);
  const int j = integer_in(f.data, "order", 0, t.s.p);
  if (field(f.data, "point").is_null()) return check_algebraic_witness(f, t, j);
  expect(!f.data.contains("lower") && !f.data.contains("tau"),
         "a witness at a rational point gives its value and its point, not a lower bound or a tau interval");
  std::vector<Rational> v = point_of(f, "point", t);
  const Rational& tau = v.back();
  expect(tau >= 0 && tau <= 1, "the witness's tau is not in [0, 1]");
  Rational g = power(tau, 2 * t.q);
  for (int i = 0; i < t.s.n; ++i) g += t.s.weight(i) * v[static_cast<std::size_t>(i)] * v[static_cast<std::size_t>(i)];
  expect(g == 1, "the witness is not on the hemisphere: |w|_D^2 + tau^(2q) = " + exact_string(g));
  Rational value = t.U[static_cast<std::size_t>(j)](v, t.beta);
  expect(rational(f.data, "value") == value, "U^(j) at the witness is " + exact_string(value));
  // The state x = w / tau^q (1 + |x|_D^2 = tau^(-2q) on H); tau = 0 is a direction at infinity.
  const json& x = field(f.data, "x");
  if (tau == 0) {
    expect(x.is_null(), "a witness at tau = 0 is a limit at infinity, not a state");
    return;
  }
  std::vector<Rational> state(static_cast<std::size_t>(t.s.n));
  Rational s = power(tau, t.q);
  for (int i = 0; i < t.s.n; ++i) state[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i)] / s;
  expect(rationals_of(x, state.size(), f.id + " x") == state, "the state x = w / tau^q differs");
}

void check_bound(const Fact& f, const Earlier& e) {
  const SkewTight& t = parsed(named_fact(e, "tight.skew.spec").data);  // through the cited domain
  const int j = integer_in(f.data, "order", 0, t.s.p);
  check_tight_bound(f, e, skew_tight_rules(), j, t.s.n + 1, t.s.R[static_cast<std::size_t>(j)]);
}
}  // namespace

// With each order, its witness as the checker confirmed it: the hemisphere point, and the state
// x = w / tau^q, or "at infinity" when tau = 0 (the witness cited by that order's bound).
json tight_skew_final_claims(const std::vector<Fact>& facts, const Earlier& e) {
  json claims = tight_claims(facts, e, skew_tight_rules());
  claims["beta"] = named_fact(e, "tight.skew.spec").data.at("beta");
  std::map<int, const Fact*> witness;
  for (const auto& f : facts)
    if (f.rule == "tight.skew.bound")
      for (const auto& id : f.cites)
        if (e.get(id).rule == "tight.skew.witness") witness[integer(f.data, "order")] = &e.get(id);
  for (auto& o : claims["orders"]) {
    const Fact* w = witness.at(integer(o, "order"));
    o["witness_point"] = w->data.at("point");  // null when tau is algebraic (q > 1)
    if (w->data.at("x").is_null()) o["witness_at_infinity"] = true;
    else o["witness_state"] = w->data.at("x");
  }
  return claims;
}

RuleCheckers tight_skew_rule_checkers() {
  return {{"tight.skew.spec", check_spec},
          {"tight.skew.domain", check_domain},
          {"tight.skew.leaf", check_leaf},
          {"tight.skew.witness", check_witness},
          {"tight.skew.bound", check_bound}};
}

}  // namespace pbound::check
