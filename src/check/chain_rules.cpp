// Re-derivation of every rule of a chain certificate (Theorem 1, Section 3.1 of the paper),
// from the spec and the cited facts only, with exact rationals and the checker's own Sturm
// sequences and Bell polynomials.
#include <algorithm>
#include <map>

#include "check/checker.h"
#include "check/read_exact.h"
#include "check/saturation_membership.h"

namespace pbound::check {

namespace {
using nlohmann::json;

using Piece = SaturationPieceQ;

struct ChainSpec {
  int n = 0, p = 0;
  std::vector<Rational> R, mu_max;
  std::optional<Rational> lambda;
  bool against_min_R = false;
  std::vector<std::vector<Piece>> sigma;  // [i-1]
};

ChainSpec read_spec(const Fact& spec) {
  const json& d = spec.data;
  ChainSpec s;
  s.n = integer(d, "n");
  s.p = integer(d, "p");
  expect(s.n >= 1 && s.p >= 0, "n must be >= 1 and p >= 0");
  s.R = rationals(d, "R");
  s.mu_max = rationals(d, "mu_max");
  s.against_min_R = boolean(d, "against_min_R");
  if (d.contains("lambda")) s.lambda = rational(d, "lambda");
  const json& sats = field(d, "saturations");
  expect(sats.is_array() && static_cast<int>(sats.size()) == s.n, "\"saturations\" must list n saturations");
  for (const auto& pieces : sats) s.sigma.push_back(read_saturation(pieces, "inf", "a saturation"));
  return s;
}

// The spec is re-read for each fact: it is small, and rule checkers stay free of state.
ChainSpec spec_of(const Earlier& E) {
  const Fact& spec = E.get("spec");
  expect(spec.rule == "chain.spec", "the fact spec is not a chain.spec");
  return read_spec(spec);
}

std::string lvl(const std::string& name, int i) { return name + std::to_string(i); }

// The cited chain.saturation fact of level i, whose data must say level i (the id alone could
// name another level's fact).
const Fact& saturation_fact(const Fact& f, const Earlier& E, int i) {
  const Fact& sat = E.cited(f, lvl("sigma", i), "chain.saturation");
  expect(integer(sat.data, "level") == i, "the cited " + lvl("sigma", i) + " is not level " + std::to_string(i));
  return sat;
}
std::string idx(const std::string& name, int i, int j) { return name + "[" + std::to_string(i) + "," + std::to_string(j) + "]"; }

// The 4-tuple of sigma_i from its (already checked) chain.saturation fact.
SaturationTuple params_of(const Fact& sat) {
  return {rational(sat.data, "sigma_max"), rational(sat.data, "L"), rational(sat.data, "S"), rational(sat.data, "alpha")};
}

Rational bound_for_order(const ChainSpec& s, int j) {
  if (!s.against_min_R || s.p < 1) return s.R[static_cast<std::size_t>(j)];
  return *std::min_element(s.R.begin() + 1, s.R.end());
}

// --- extrema over pieces -------------------------------------------------------------
enum class Kind { Max, Min, MaxAbs };

// f restricted to [0, T] (T = nullopt: [0, inf)): the pieces of sigma_i mapped by `make`.
std::vector<Piece> clip(const std::vector<Piece>& pieces, const Bound& T) {
  std::vector<Piece> out;
  for (const auto& pc : pieces) {
    if (T && pc.from > *T) break;
    Piece c = pc;
    if (T && (!c.to || *c.to > *T)) c.to = *T;
    out.push_back(c);
  }
  return out;
}

// The value of f(r) / r^e at a rational r of the domain (r = 0 with e = 1: the limit f'(0)).
Rational value_at(const std::vector<Piece>& f, int e, const Rational& r) {
  for (const auto& pc : f)
    if (r >= pc.from && (!pc.to || r <= *pc.to)) {
      if (e == 0) return pc.poly(r);
      if (r == 0) return pc.poly.derivative()(Rational(0));
      return pc.poly(r) / r;
    }
  throw Mismatch("the witness r = " + exact_string(r) + " is outside the domain");
}

// Confirms the claim "the extremum of f(r)/r^e over the pieces lies in [lo, hi], and `value`
// is on the safe side of it": the far side by exact nonnegativity on every piece, the near side
// by the witness (a point where the function reaches it).
void check_extremum(const std::vector<Piece>& f, int e, Kind kind, const json& d, const Rational& value) {
  Rational lo, hi;
  interval(d, "extremum_enclosure", lo, hi);
  const QPoly r_e = e == 0 ? QPoly::constant(Rational(1)) : QPoly::monomial(Rational(1), 1);
  for (const auto& pc : f) {
    if (kind == Kind::Min) {
      expect(nonnegative_on(pc.poly - r_e * lo, pc.from, pc.to), "the function falls below the claimed minimum's lower end " + exact_string(lo));
    } else {
      expect(nonnegative_on(r_e * hi - pc.poly, pc.from, pc.to), "the function exceeds the claimed maximum's upper end " + exact_string(hi));
      if (kind == Kind::MaxAbs)
        expect(nonnegative_on(r_e * hi + pc.poly, pc.from, pc.to), "|the function| exceeds the claimed maximum's upper end " + exact_string(hi));
    }
  }
  if (kind == Kind::Min) expect(value <= lo, "the value used is above the minimum's lower end");
  else expect(value >= hi, "the value used is below the maximum's upper end");
  // The near side: the function reaches lo (Max, MaxAbs) or hi (Min) at the witness.
  const json& w = field(d, "witness");
  const std::string kindw = field(w, "kind").is_string() ? field(w, "kind").get<std::string>() : "";
  auto reaches = [&](const Rational& v) {
    Rational a = kind == Kind::MaxAbs ? abs_q(v) : v;
    return kind == Kind::Min ? a <= hi : a >= lo;
  };
  if (kindw == "rational") {
    expect_keys(w, {"kind", "r"}, "a rational witness");
    expect(reaches(value_at(f, e, rational(w, "r"))), "the function does not reach the enclosure at the witness");
  } else if (kindw == "algebraic") {
    expect_keys(w, {"kind", "polynomial", "isolating_interval"}, "an algebraic witness");
    Algebraic x{poly(w, "polynomial"), 0, 0};
    interval(w, "isolating_interval", x.lo, x.hi);
    expect(isolates_one_root(x), "the witness interval does not isolate one root of its polynomial");
    // The extremum at an irrational point is not attained at a rational one, but points close
    // enough reach any strictly smaller lower end: bisect towards the root and test exactly.
    bool ok = false;
    const QPoly sf = square_free_part(x.poly);
    for (int k = 0; k < 400 && !ok; ++k) {
      Rational mid = (x.lo + x.hi) / 2;
      try {
        ok = reaches(value_at(f, e, mid));
      } catch (const Mismatch&) {
      }
      if (!ok && x.lo < x.hi) bisect(x, sf);
    }
    expect(ok, "no point near the algebraic witness reaches the enclosure");
  } else if (kindw == "infinity") {
    expect_keys(w, {"kind"}, "a witness at infinity");
    // Only constant tails reach infinity: f(r)/r^e tends to 0 (e = 1 or derivative) or the constant.
    const Piece& last = f.back();
    expect(!last.to && last.poly.degree() <= 0, "a witness at infinity needs an unbounded constant last piece");
    Rational limit = e == 1 ? Rational(0) : last.poly.coefficient(0);
    expect(reaches(limit), "the limit at infinity does not reach the enclosure");
  } else {
    throw Mismatch("the witness kind must be rational, algebraic or infinity");
  }
}

// The constant claimed by an extremum fact: value = extremum * scale, enclosure = scale * extremum_enclosure.
Rational check_scaled(const json& d, const Rational& scale) {
  expect_equal(rational(d, "scale"), scale, "the scale");
  Rational value = rational(d, "value"), ext = rational(d, "extremum");
  expect_equal(value, ext * scale, "the value (extremum times scale)");
  Rational lo, hi, elo, ehi;
  interval(d, "enclosure", lo, hi);
  interval(d, "extremum_enclosure", elo, ehi);
  expect(lo == elo * scale && hi == ehi * scale, "the enclosure is not the scaled extremum enclosure");
  return ext;
}

// --- Bell polynomials by the paper's formula (eq. (bell)): a sum over the tuples delta ---
// B_{k,a}(x_1..x_{k-a+1}) = sum over delta with sum delta_l = a, sum l delta_l = k of
// k! / prod (delta_l! (l!)^delta_l) prod x_l^delta_l.
void bell_terms(int k, int a, int l, int maxl, std::vector<int>& delta, const std::vector<QPoly>& x, QPoly& acc) {
  if (l > maxl) {
    if (k != 0 || a != 0) return;
    Rational c(1);
    QPoly term = QPoly::constant(Rational(1));
    int kk = 0;
    for (int i = 1; i <= maxl; ++i) kk += i * delta[i];
    for (int i = 2; i <= kk; ++i) c *= i;
    for (int i = 1; i <= maxl; ++i) {
      Rational fi(1);
      for (int t = 2; t <= i; ++t) fi *= t;
      for (int t = 0; t < delta[i]; ++t) {
        c /= fi;
        term = term * x[static_cast<std::size_t>(i - 1)];
      }
      for (int t = 2; t <= delta[i]; ++t) c /= t;
    }
    acc += term * c;
    return;
  }
  for (int d = 0; d * l <= k && d <= a; ++d) {
    delta[l] = d;
    bell_terms(k - d * l, a - d, l + 1, maxl, delta, x, acc);
  }
  delta[l] = 0;
}

QPoly bell(int k, int a, const std::vector<QPoly>& x) {
  QPoly acc;
  std::vector<int> delta(static_cast<std::size_t>(k + 2), 0);
  bell_terms(k, a, 1, k - a + 1, delta, x, acc);
  return acc;
}

const QPoly kS = QPoly::monomial(Rational(1), 1);  // s = 1/lambda

QPoly s_poly(const Fact& f) { return poly(f.data, "s_coefficients"); }

// --- the rules -------------------------------------------------------------------------
void spec_rule(const Fact& f, const Earlier&) {
  ChainSpec s = read_spec(f);
  expect(static_cast<int>(s.R.size()) == s.p + 1, "R must have p + 1 entries");
  for (const auto& r : s.R) expect(r > 0, "every R_j must be positive");
  expect(static_cast<int>(s.mu_max.size()) == s.n - 1, "mu_max must have n - 1 entries");
  if (s.lambda) expect(*s.lambda >= 1, "lambda must be >= 1");
}

void saturation_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  const ChainSpec s = spec_of(E);
  const int i = integer_in(f.data, "level", 1, s.n);
  const auto& P = s.sigma[static_cast<std::size_t>(i - 1)];
  const SaturationTuple t = decide_membership(P, s.p);
  SaturationTuple d = params_of(f);
  expect_equal(d.alpha, t.alpha, "alpha");
  expect_equal(d.sigma_max, t.sigma_max, "sigma_max");
  expect_equal(d.L, t.L, "L");
  expect_equal(d.S, t.S, "S");
  // The claimed derivatives at each breakpoint (equal from both sides: decide_membership).
  const json& bps = field(f.data, "breakpoints");
  expect(bps.is_array() && bps.size() + 1 == P.size(), "one breakpoint per pair of adjacent pieces");
  for (std::size_t k = 0; k + 1 < P.size(); ++k) {
    const Rational& b = *P[k].to;
    expect_keys(bps[k], {"r", "derivatives"}, "breakpoint " + std::to_string(k + 1));
    expect_equal(rational(bps[k], "r"), b, "breakpoint " + std::to_string(k + 1));
    auto claimed = rationals(bps[k], "derivatives");
    expect(static_cast<int>(claimed.size()) == s.p + 1, "derivatives 0..p at each breakpoint");
    for (int o = 0; o <= s.p; ++o)
      expect_equal(claimed[static_cast<std::size_t>(o)], P[k].poly.derivative(o)(b), "derivative " + std::to_string(o) + " at r = " + exact_string(b));
  }
  // The transition pieces, on each of which 0 < sigma <= sigma_max was decided.
  const json& trans = field(f.data, "transition_pieces");
  expect(trans.is_array() && trans.size() == t.saturation_begin - t.linear_end - 1, "one entry per transition piece");
  for (std::size_t k = t.linear_end + 1, m = 0; k < t.saturation_begin; ++k, ++m) {
    expect_keys(trans[m], {"from", "to"}, "a transition piece");
    expect_equal(rational(trans[m], "from"), P[k].from, "transition piece start");
    expect_equal(rational(trans[m], "to"), *P[k].to, "transition piece end");
  }
}

void sigma_bar_rule(const Fact& f, const Earlier& E) {
  const ChainSpec s = spec_of(E);
  const int i = integer_in(f.data, "level", 1, s.n), a = integer_in(f.data, "order", 1, s.p);
  saturation_fact(f, E, i);
  check_scaled(f.data, Rational(1));
  std::vector<Piece> d = s.sigma[static_cast<std::size_t>(i - 1)];
  for (auto& pc : d) pc.poly = pc.poly.derivative(a);
  check_extremum(d, 0, Kind::MaxAbs, f.data, rational(f.data, "value"));
}

void mu_params_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  const ChainSpec s = spec_of(E);
  const int i = integer_in(f.data, "level", 1, s.n - 1);
  SaturationTuple sp = params_of(saturation_fact(f, E, i));
  Rational mu = rational(f.data, "mu_max");
  expect_equal(mu, s.mu_max[static_cast<std::size_t>(i - 1)], "mu_max");
  Rational L = mu * sp.L * sp.alpha / sp.sigma_max;
  expect_equal(rational(f.data, "L"), L, "L_mu");
  expect_equal(rational(f.data, "S"), sp.S * L / sp.L, "S_mu");
  expect(mu > 0, "mu_max must be positive");
  if (i == s.n - 1) {
    expect(mu < Rational(1, 2), "mu_{n-1}^max must be < 1/2");
  } else {
    const Fact& next = E.cited(f, lvl("mu", i + 1), "chain.mu_params");
    expect(integer(next.data, "level") == i + 1, "the cited mu fact is not level i + 1");
    expect(mu < rational(next.data, "L") / 2, "mu_i^max must be < L_{mu_{i+1}}/2");
  }
}

void mu_bar_rule(const Fact& f, const Earlier& E) {
  const ChainSpec s = spec_of(E);
  const int i = integer_in(f.data, "level", 1, s.n - 1), a = integer_in(f.data, "order", 1, s.p);
  const Fact& mu = E.cited(f, lvl("mu", i), "chain.mu_params");
  SaturationTuple sp = params_of(saturation_fact(f, E, i));
  const Fact& bar = E.cited(f, lvl("sigma", i) + ".bar" + std::to_string(a), "chain.sigma_bar");
  expect(integer(bar.data, "level") == i && integer(bar.data, "order") == a, "the cited sigma-bar is not (i, a)");
  Rational v = rational(mu.data, "mu_max") / sp.sigma_max * power(sp.L / rational(mu.data, "L"), a) * rational(bar.data, "value");
  expect_equal(rational(f.data, "value"), v, "mu-bar");
}

void b_mu_rule(const Fact& f, const Earlier& E) {
  const ChainSpec s = spec_of(E);
  const int i = integer_in(f.data, "level", 1, s.n - 1);
  const Fact& mu = E.cited(f, lvl("mu", i), "chain.mu_params");
  SaturationTuple sp = params_of(saturation_fact(f, E, i));
  Rational prev = i == 1 ? Rational(0) : rational(E.cited(f, lvl("mu", i - 1), "chain.mu_params").data, "mu_max");
  Rational L_mu = rational(mu.data, "L");
  Rational T = (rational(mu.data, "S") + 2 * prev) * sp.L / L_mu;
  expect_equal(rational(f.data, "T"), T, "T");
  check_scaled(f.data, rational(mu.data, "mu_max") / sp.sigma_max);
  std::vector<Piece> gap = clip(s.sigma[static_cast<std::size_t>(i - 1)], T);
  for (auto& pc : gap) pc.poly = QPoly({Rational(0), sp.alpha}) - pc.poly;
  check_extremum(gap, 0, Kind::MaxAbs, f.data, rational(f.data, "extremum"));
}

void alpha_tilde_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  const ChainSpec s = spec_of(E);
  SaturationTuple sp = params_of(saturation_fact(f, E, s.n));
  expect_equal(rational(f.data, "value"), s.R[0] * sp.L * sp.alpha / sp.sigma_max, "alpha-tilde");
}

void mu_tilde_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  const ChainSpec s = spec_of(E);
  const int q = integer_in(f.data, "order", 1, s.p);
  SaturationTuple sp = params_of(saturation_fact(f, E, s.n));
  const Fact& bar = E.cited(f, lvl("sigma", s.n) + ".bar" + std::to_string(q), "chain.sigma_bar");
  expect(integer(bar.data, "level") == s.n && integer(bar.data, "order") == q, "the cited sigma-bar is not (n, q)");
  expect_equal(rational(f.data, "value"), s.R[0] * rational(bar.data, "value") * power(sp.L, q) / sp.sigma_max, "mu-tilde");
}

void b_under_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  const ChainSpec s = spec_of(E);
  expect(s.n >= 2, "b-under exists for n >= 2");
  SaturationTuple sp = params_of(saturation_fact(f, E, s.n));
  Rational T = sp.S + 2 * s.mu_max[static_cast<std::size_t>(s.n - 2)] * sp.L;
  expect_equal(rational(f.data, "T"), T, "T");
  check_scaled(f.data, Rational(1));
  check_extremum(clip(s.sigma[static_cast<std::size_t>(s.n - 1)], T), 1, Kind::Min, f.data, rational(f.data, "value"));
}

void b_over_rule(const Fact& f, const Earlier& E) {
  const ChainSpec s = spec_of(E);
  expect(s.n >= 2, "b-over exists for n >= 2");
  saturation_fact(f, E, s.n);
  check_scaled(f.data, Rational(1));
  check_extremum(s.sigma[static_cast<std::size_t>(s.n - 1)], 1, Kind::Max, f.data, rational(f.data, "value"));
}

void delta_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  const ChainSpec s = spec_of(E);
  SaturationTuple sp = params_of(saturation_fact(f, E, s.n));
  Rational over = rational(E.cited(f, "b_over", "chain.b_over").data, "value");
  Rational under = rational(E.cited(f, "b_under", "chain.b_under").data, "value");
  expect_equal(rational(f.data, "value"), (over - under) * sp.L * s.R[0] / sp.sigma_max, "Delta");
}

const Fact& indexed(const Fact& f, const Earlier& E, const std::string& name, const std::string& rule, int i, int j) {
  const Fact& c = E.cited(f, idx(name, i, j), rule);
  const char* first = name == "G" ? "q" : "level";
  expect(integer(c.data, first) == i && integer(c.data, "order") == j, "the cited " + idx(name, i, j) + " is not that entry");
  return c;
}

QPoly P_of(const Fact& f, const Earlier& E, int j) {
  const Fact& c = E.cited(f, "P[" + std::to_string(j) + "]", "chain.P");
  expect(integer(c.data, "order") == j, "the cited P[" + std::to_string(j) + "] is not order " + std::to_string(j));
  return s_poly(c);
}

void y_rule(const Fact& f, const Earlier& E) {
  const ChainSpec s = spec_of(E);
  const int i = integer_in(f.data, "level", 1, s.n), j = integer_in(f.data, "order", 1, s.p);
  QPoly y;
  if (j == 1) {
    E.cited(f, "spec");
    if (i == s.n) {
      y = QPoly::constant(s.R[0]);  // Y_{n,1} = mu_n^max = R_0
    } else {
      Rational Delta = rational(E.cited(f, "Delta", "chain.Delta").data, "value");
      Rational at = rational(E.cited(f, "alpha_tilde", "chain.alpha_tilde").data, "value");
      SaturationTuple spn = params_of(saturation_fact(f, E, s.n));
      Rational mu_top = rational(E.cited(f, lvl("mu", s.n - 1), "chain.mu_params").data, "mu_max");
      Rational sum_b = s.mu_max[static_cast<std::size_t>(i - 1)];
      for (int l = i + 1; l <= s.n - 1; ++l) {
        const Fact& b = E.cited(f, lvl("b_mu", l), "chain.b_mu");
        expect(integer(b.data, "level") == l, "the cited b_mu is not level " + std::to_string(l));
        sum_b += rational(b.data, "value");
      }
      y = QPoly::constant(Delta * spn.S / spn.L) + kS * (2 * Delta * mu_top + at * sum_b);
    }
  } else {
    Rational at = rational(E.cited(f, "alpha_tilde", "chain.alpha_tilde").data, "value");
    QPoly sum;
    for (int b = i + 1; b <= s.n; ++b) sum += s_poly(indexed(f, E, "Y", "chain.Y", b, j - 1));
    y = kS * sum * at + P_of(f, E, j - 1);
  }
  expect_equal(s_poly(f), y, idx("Y", i, j));
}

void z_rule(const Fact& f, const Earlier& E) {
  const ChainSpec s = spec_of(E);
  const int i = integer_in(f.data, "level", 1, s.n), j = integer_in(f.data, "order", 1, s.p);
  QPoly z = s_poly(indexed(f, E, "Y", "chain.Y", i, j));
  if (i >= 2) {
    std::vector<QPoly> zprev;
    for (int k = 1; k <= j; ++k) zprev.push_back(s_poly(indexed(f, E, "Z", "chain.Z", i - 1, k)));
    for (int a = 1; a <= j; ++a) {
      const Fact& mb = E.cited(f, lvl("mu", i - 1) + ".bar" + std::to_string(a), "chain.mu_bar");
      expect(integer(mb.data, "level") == i - 1 && integer(mb.data, "order") == a, "the cited mu-bar is not (i - 1, a)");
      z += bell(j, a, zprev) * rational(mb.data, "value");
    }
  }
  expect_equal(s_poly(f), z, idx("Z", i, j));
}

void g_rule(const Fact& f, const Earlier& E) {
  const ChainSpec s = spec_of(E);
  const int j = integer_in(f.data, "order", 1, s.p), q = integer_in(f.data, "q", 1, j);
  std::vector<QPoly> zn;
  for (int k = 1; k <= j - q + 1; ++k) zn.push_back(s_poly(indexed(f, E, "Z", "chain.Z", s.n, k)));
  expect_equal(s_poly(f), bell(j, q, zn), idx("G", q, j));
}

void p_rule(const Fact& f, const Earlier& E) {
  const ChainSpec s = spec_of(E);
  const int j = integer_in(f.data, "order", 1, s.p);
  QPoly P;
  for (int q = 1; q <= j; ++q) {
    QPoly G = s_poly(indexed(f, E, "G", "chain.G", q, j));
    const Fact& mt = E.cited(f, lvl("mu_tilde", q), "chain.mu_tilde");
    expect(integer(mt.data, "order") == q, "the cited mu-tilde is not order " + std::to_string(q));
    P += G * QPoly::monomial(rational(mt.data, "value"), q);
  }
  expect_equal(s_poly(f), P, "P[" + std::to_string(j) + "]");
}

void amplitude_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  const ChainSpec s = spec_of(E);
  saturation_fact(f, E, s.n);  // |sigma_n| <= sigma_max, so |mu_n| <= R_0
  expect_equal(rational(f.data, "R0"), s.R[0], "R_0");
}

void lambda_min_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  const ChainSpec s = spec_of(E);
  std::vector<QPoly> P;
  for (int j = 1; j <= s.p; ++j) {
    P.push_back(P_of(f, E, j));
    // The monotonicity the threshold rests on: nonnegative coefficients, P_j(0) = 0.
    expect(P.back().coefficient(0) == 0, "P_" + std::to_string(j) + "(0) is not 0");
    for (const auto& c : P.back().coefficients()) expect(c >= 0, "P_" + std::to_string(j) + " has a negative coefficient");
  }
  Rational upper = rational(f.data, "upper");
  expect(upper >= 1, "lambda_min must be >= 1");
  for (int j = 1; j <= s.p; ++j)
    expect(P[j - 1](1 / upper) <= bound_for_order(s, j), "order " + std::to_string(j) + " fails at the claimed upper lambda");
  const bool is_one = boolean(f.data, "is_one");
  const int b = integer(f.data, "binding_order");
  if (is_one) {
    expect(b == 0, "no order binds when lambda_min = 1");
    expect(upper == 1, "lambda_min = 1 must be stated as upper = 1");
    expect(!f.data.contains("polynomial_in_lambda") && !f.data.contains("isolating_interval"),
           "lambda_min = 1 has no polynomial in lambda and no isolating interval");
    return;
  }
  expect(b >= 1 && b <= s.p, "the binding order is out of range");
  Algebraic root{poly(f.data, "polynomial_in_lambda"), 0, 0};
  interval(f.data, "isolating_interval", root.lo, root.hi);
  const Rational R_b = bound_for_order(s, b);
  expect_equal(root.poly, in_lambda(P[b - 1], R_b), "the polynomial in lambda");
  // Its roots above 0 are those of P_b(1/lambda) = R_b: order b's one threshold, inside
  // [lo, hi] exactly when order b fails or just holds at lo and holds at hi.
  expect(root.lo >= 1 && root.lo <= root.hi && threshold_side(P[b - 1], R_b, root.lo) >= 0 && threshold_side(P[b - 1], R_b, root.hi) <= 0,
         "the isolating interval does not isolate one root >= 1");
  // upper is the smallest certified lambda to the stated precision: within 10^-12 relative of
  // the root (an inflated upper would still be certified, but not the smallest).
  expect(upper - root.lo <= upper / Rational(1000000000000), "upper is not within 10^-12 of lambda_min");
  // P_b(1/lambda) - R_b is strictly decreasing in lambda > 0, so the isolated root is the one
  // threshold lambda* of order b: no smaller lambda works, and upper >= lambda* follows from
  // order b holding at upper (checked above). Every other order must hold at lambda*: its own
  // threshold is at most lambda* (strictly below on ties with an earlier order, as the producer
  // keeps the first).
  for (int j = 1; j <= s.p; ++j) {
    if (j == b) continue;
    const Rational R = bound_for_order(s, j);
    if (P[j - 1](1) <= R) continue;  // order j holds for every lambda >= 1
    const int c = compare_thresholds(P[j - 1], R, P[b - 1], R_b, root.lo, root.hi);
    expect(c < 0 || (c == 0 && j > b), "order " + std::to_string(j) + (c > 0 ? " binds at a larger lambda than" : " ties with, and comes before,") +
                                           " the claimed binding order " + std::to_string(b));
  }
}

void verdict_rule(const Fact& f, const Earlier& E) {
  E.cited(f, "spec");
  const ChainSpec s = spec_of(E);
  const int j = integer_in(f.data, "order", 1, s.p);
  Rational lambda = rational(f.data, "lambda");
  expect(lambda >= 1, "lambda must be >= 1");
  Rational v = P_of(f, E, j)(1 / lambda);
  expect_equal(rational(f.data, "value"), v, "P_" + std::to_string(j) + "(1/lambda)");
  expect_equal(rational(f.data, "R"), bound_for_order(s, j), "the bound R");
  expect(boolean(f.data, "holds") == (v <= bound_for_order(s, j)), "the verdict is flipped");
}
}  // namespace

RuleCheckers chain_rule_checkers() {
  return {{"chain.spec", spec_rule},         {"chain.saturation", saturation_rule}, {"chain.sigma_bar", sigma_bar_rule},
          {"chain.mu_params", mu_params_rule}, {"chain.mu_bar", mu_bar_rule},         {"chain.b_mu", b_mu_rule},
          {"chain.alpha_tilde", alpha_tilde_rule}, {"chain.mu_tilde", mu_tilde_rule}, {"chain.b_under", b_under_rule},
          {"chain.b_over", b_over_rule},     {"chain.Delta", delta_rule},           {"chain.Y", y_rule},
          {"chain.Z", z_rule},               {"chain.G", g_rule},                   {"chain.P", p_rule},
          {"chain.amplitude", amplitude_rule}, {"chain.lambda_min", lambda_min_rule}, {"chain.verdict", verdict_rule}};
}

ChainGains recursion_chain_gains(const Earlier& E) {
  const ChainSpec s = spec_of(E);
  std::vector<SaturationTuple> tuples;
  for (int i = 1; i <= s.n; ++i) {
    const Fact& sat = E.get(lvl("sigma", i));
    expect(sat.rule == "chain.saturation" && integer(sat.data, "level") == i, "the fact " + lvl("sigma", i) + " is not level " +
                                                                                std::to_string(i) + "'s chain.saturation");
    tuples.push_back(params_of(sat));
  }
  Rational lambda;
  if (s.lambda) {
    lambda = *s.lambda;
  } else {
    const Fact& lm = E.get("lambda_min");
    expect(lm.rule == "chain.lambda_min", "the fact lambda_min is not a chain.lambda_min");
    lambda = rational(lm.data, "upper");
  }
  return theorem1_gains(tuples, s.mu_max, s.R[0], lambda);
}

json chain_final_claims(const std::vector<Fact>& facts, const Earlier& E) {
  const ChainSpec s = spec_of(E);
  std::map<int, const Fact*> verdicts;
  const Fact* lm = nullptr;
  bool amplitude = false;
  for (const auto& f : facts) {
    if (f.rule == "chain.verdict") expect(verdicts.emplace(integer(f.data, "order"), &f).second, "an order has two verdicts");
    if (f.rule == "chain.lambda_min") {
      expect(lm == nullptr, "the log has two lambda_min facts");
      lm = &f;
    }
    if (f.rule == "chain.amplitude") amplitude = true;
  }
  expect(lm != nullptr, "the log has no lambda_min");
  expect(amplitude, "the log has no amplitude fact");
  // Theorem 1's hypotheses, whether or not a bound rests on them (with p = 0 only sigma_n's
  // does): every level's saturation in S(p), and the constraints on every mu_i^max.
  for (int i = 1; i <= s.n; ++i) {
    const Fact& sat = E.get(lvl("sigma", i));
    expect(sat.rule == "chain.saturation" && integer(sat.data, "level") == i, "the log has no chain.saturation fact " + lvl("sigma", i));
  }
  for (int i = 1; i < s.n; ++i) {
    const Fact& mu = E.get(lvl("mu", i));
    expect(mu.rule == "chain.mu_params" && integer(mu.data, "level") == i, "the log has no chain.mu_params fact " + lvl("mu", i));
  }
  Rational lambda_used = s.lambda ? *s.lambda : rational(lm->data, "upper");
  json claims = {{"system", "integrator_chain"},
                 {"lambda_min_upper", exact_string(rational(lm->data, "upper"))},
                 {"binding_order", integer(lm->data, "binding_order")},
                 {"lambda", exact_string(lambda_used)}};
  if (s.against_min_R) claims["against_min_R"] = true;  // every order's verdict is against min(R_1..R_p)
  json v = json::array();
  for (int j = 1; j <= s.p; ++j) {
    auto it = verdicts.find(j);
    expect(it != verdicts.end(), "the log has no verdict for order " + std::to_string(j));
    expect(rational(it->second->data, "lambda") == lambda_used, "the verdict of order " + std::to_string(j) + " is not at the lambda used");
    v.push_back({{"order", j}, {"holds", boolean(it->second->data, "holds")}});
  }
  claims["verdicts"] = v;
  return claims;
}

}  // namespace pbound::check
