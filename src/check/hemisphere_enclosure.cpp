#include "check/hemisphere_enclosure.h"

#include <algorithm>
#include <stdexcept>

namespace pbound::check {

namespace {
bool contains_zero(const DInterval& x) { return x.lo.m <= 0 && x.hi.m >= 0; }
Dyadic zero() { return {}; }
}  // namespace

BoxPolynomial::BoxPolynomial(const MPoly& P, const Rational& beta) : nv_(P.nvars()) {
  auto terms = [&](const MPoly& Q) {  // the terms with nonzero value at beta, coefficients enclosed
    Terms t;
    for (const auto& [e, c] : Q.terms()) {
      const Rational v = c(beta);
      if (v == 0) continue;
      for (int k : e) degree_ = std::max(degree_, k);
      t.push_back({DInterval::from(v), e});
    }
    return t;
  };
  p_ = terms(P);
  for (int i = 0; i < nv_; ++i) grad_.push_back(terms(P.partial(i)));
}

std::vector<std::vector<DInterval>> BoxPolynomial::powers(const std::vector<DInterval>& v) const {
  std::vector<std::vector<DInterval>> pw(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    DInterval raw = DInterval::from(Rational(1));
    pw[i].push_back(raw);
    for (int k = 1; k <= degree_; ++k) {
      raw = k == 1 ? v[i] : raw * v[i];
      DInterval r = raw;
      if (k % 2 == 0 && contains_zero(v[i])) r.lo = zero();  // an even power is >= 0
      pw[i].push_back(r);
    }
  }
  return pw;
}

DInterval BoxPolynomial::eval(const Terms& P, const std::vector<std::vector<DInterval>>& pw) {
  DInterval s = DInterval::point(zero());
  for (const auto& t : P) {
    DInterval m = t.c;
    for (std::size_t i = 0; i < t.e.size(); ++i)
      if (t.e[i]) m = m * pw[i][static_cast<std::size_t>(t.e[i])];
    s = s + m;
  }
  return s;
}

DInterval BoxPolynomial::enclose(const std::vector<Rational>& lo, const std::vector<Rational>& hi) const {
  const auto n = static_cast<std::size_t>(nv_);
  std::vector<DInterval> B(n), C(n), D(n);
  for (std::size_t i = 0; i < n; ++i) {
    B[i] = {Dyadic::from(lo[i], Dir::Down), Dyadic::from(hi[i], Dir::Up)};
    C[i] = DInterval::from((lo[i] + hi[i]) / 2);  // the midpoint, in the box
    D[i] = B[i] - C[i];
  }
  auto box_powers = powers(B);
  DInterval natural = eval(p_, box_powers);
  // P(v) = P(c) + grad P(xi) . (v - c) with xi on the segment [c, v], inside the box.
  DInterval mv = eval(p_, powers(C));
  for (std::size_t i = 0; i < n; ++i) mv = mv + eval(grad_[i], box_powers) * D[i];
  DInterval out;
  if (!intersect(mv, natural, out)) throw std::logic_error("checker: two enclosures of one range are disjoint");
  return out;
}

bool misses_hemisphere(const std::vector<Rational>& lo, const std::vector<Rational>& hi, int q,
                       const std::vector<Rational>& metric) {
  if (!metric.empty() && metric.size() + 1 != lo.size()) throw std::logic_error("checker: the metric has not one weight per w_i");
  Rational smallest = 0, largest = 0;
  for (std::size_t i = 0; i < lo.size(); ++i) {
    const bool tau = i + 1 == lo.size();
    const int k = tau ? 2 * q : 2;  // tau^(2q), D_i w_i^2
    const Rational weight = tau || metric.empty() ? Rational(1) : metric[i];  // > 0 (read_skew_spec)
    const Rational a = power(lo[i], k), b = power(hi[i], k);
    smallest += lo[i] <= 0 && hi[i] >= 0 ? Rational(0) : weight * std::min(a, b);
    largest += weight * std::max(a, b);
  }
  return smallest > 1 || largest < 1;
}

}  // namespace pbound::check
