#include "check/skew_field.h"

#include "check/read_exact.h"

namespace pbound::check {

using nlohmann::json;

SkewSpec read_skew_spec(const json& d) {
  SkewSpec s;
  s.n = integer(d, "n");
  s.p = integer(d, "p");
  expect(s.n >= 1 && s.p >= 0, "n must be >= 1 and p >= 0");
  s.A = matrix(d, "A", static_cast<std::size_t>(s.n), static_cast<std::size_t>(s.n));
  s.b = rationals(d, "b");
  expect(static_cast<int>(s.b.size()) == s.n, "b must have n entries");
  s.R = rationals(d, "R");
  s.alpha = rational(d, "alpha");
  if (d.contains("beta")) s.beta = rational(d, "beta");
  if (d.contains("metric")) {
    s.metric = rationals(d, "metric");
    expect(static_cast<int>(s.metric.size()) == s.n, "the metric must have n entries");
    for (const auto& w : s.metric) expect(w > 0, "the metric must be positive definite");
  }
  return s;
}

void expect_theorem2_parameters(const SkewSpec& s) {
  expect(static_cast<int>(s.R.size()) == s.p + 1, "R must have p + 1 entries (orders 0..p)");
  for (const auto& r : s.R) expect(r > 0, "every R_j must be positive");
  expect(s.alpha >= Rational(1, 2), "alpha must be >= 1/2");
  if (s.beta) expect(*s.beta > 0, "beta must be positive");
}

void expect_skew_symmetric(const SkewSpec& s) {
  for (int i = 0; i < s.n; ++i)
    for (int k = 0; k < s.n; ++k) expect(s.weight(i) * s.A[i][k] == -s.weight(k) * s.A[k][i], "A is not skew-symmetric (in the metric D)");
}

void expect_metric_only_from_a_reduction(const SkewSpec& s, const Earlier& E) {
  if (s.metric.empty()) return;
  expect(E.has("lti_reduction") && E.get("lti_reduction").rule == "lti.reduction",
         "a metric D comes only from an LTI reduction (lti.reduction), and this log has none");
}

void exponents_of(const SkewSpec& s, int& m, int& q) {
  Rational g = 2 * s.alpha - 1;
  g.canonicalize();
  // (q <= 1024 keeps every exponent of the field, up to q + 1 + m, and every power of a bound
  // small; pbound itself writes q <= 128)
  expect(g >= 0 && g <= 64 && g.get_den() <= 1024, "2 alpha - 1 = m/q is out of range (0 <= m/q <= 64, q <= 1024)");
  m = static_cast<int>(g.get_num().get_si());
  q = static_cast<int>(g.get_den().get_si());
}

Field derive_field(const SkewSpec& s) {
  Field F;
  exponents_of(s, F.m, F.q);
  const int nv = s.n + 1;
  const QPoly beta = QPoly::monomial(Rational(1), 1);
  auto tau = [&](int k) {
    Exponents e(static_cast<std::size_t>(nv), 0);
    e[static_cast<std::size_t>(s.n)] = k;
    return MPoly::term(nv, e, QPoly::constant(Rational(1)));
  };
  MPoly bw(nv);
  for (int i = 0; i < s.n; ++i)
    if (s.b[i] != 0) bw += MPoly::variable(nv, i) * QPoly::constant(s.b[i] * s.weight(i));  // b'D w
  F.u = bw * tau(F.m) * (beta * Rational(-1));
  for (int i = 0; i < s.n; ++i) {
    MPoly wi(nv);
    for (int k = 0; k < s.n; ++k)
      if (s.A[i][k] != 0) wi += MPoly::variable(nv, k) * QPoly::constant(s.A[i][k]);
    MPoly direction = MPoly::constant(nv, QPoly::constant(s.b[i])) - MPoly::variable(nv, i) * bw;
    wi += tau(F.q) * F.u * direction;
    F.f.push_back(wi);
  }
  F.f.push_back(bw * bw * tau(F.q + 1 + F.m) * (beta * Rational(1, F.q)));
  return F;
}

MPoly lie_derivative(const MPoly& P, const Field& F) {
  const int nv = static_cast<int>(F.f.size());
  MPoly out(nv);
  for (int i = 0; i < nv; ++i) out += P.partial(i) * F.f[static_cast<std::size_t>(i)];
  return out;
}

}  // namespace pbound::check
