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

namespace {
// A rational on the given side of y^(1/k) (y >= 0, k >= 1) within 2^-63 of it: the integer k-th
// root of y 2^(64 k), rounded that way, over 2^64.
Rational root_bound(const Rational& y, int k, Dir side) {
  if (y <= 0) return 0;
  constexpr unsigned long kBits = 64;
  const Integer scaled = y.get_num() << (kBits * static_cast<unsigned long>(k));
  Integer Y, r, rk;
  if (side == Dir::Up) mpz_cdiv_q(Y.get_mpz_t(), scaled.get_mpz_t(), y.get_den_mpz_t());
  else mpz_fdiv_q(Y.get_mpz_t(), scaled.get_mpz_t(), y.get_den_mpz_t());
  mpz_root(r.get_mpz_t(), Y.get_mpz_t(), static_cast<unsigned long>(k));  // floor(Y^(1/k))
  mpz_pow_ui(rk.get_mpz_t(), r.get_mpz_t(), static_cast<unsigned long>(k));
  if (side == Dir::Up && rk < Y) ++r;
  Rational out(r, Integer(1) << kBits);
  out.canonicalize();
  return out;
}
}  // namespace

bool contract_to_hemisphere(std::vector<Rational>& lo, std::vector<Rational>& hi, int q, const std::vector<Rational>& metric) {
  const std::size_t N = lo.size();
  if (!metric.empty() && metric.size() + 1 != N) throw std::logic_error("checker: the metric has not one weight per w_i");
  auto power_of = [&](std::size_t i) { return i + 1 == N ? 2 * q : 2; };  // tau^(2q), D_i w_i^2
  auto weight = [&](std::size_t i) { return i + 1 == N || metric.empty() ? Rational(1) : metric[i]; };  // > 0 (read_skew_spec)
  std::vector<Rational> least(N), most(N);  // the exact range of each term over the box
  for (int pass = 0; pass < 2; ++pass) {
    Rational smallest = 0, largest = 0;
    for (std::size_t i = 0; i < N; ++i) {
      const Rational a = power(lo[i], power_of(i)), b = power(hi[i], power_of(i));
      least[i] = lo[i] <= 0 && hi[i] >= 0 ? Rational(0) : weight(i) * std::min(a, b);
      most[i] = weight(i) * std::max(a, b);
      smallest += least[i];
      largest += most[i];
    }
    if (smallest > 1 || largest < 1) return false;
    for (std::size_t i = 0; i < N; ++i) {  // weight(i) |v_i|^k in [1 - (others' most), 1 - (others' least)]
      const Rational outer = root_bound((1 - (smallest - least[i])) / weight(i), power_of(i), Dir::Up);
      const Rational inner = root_bound((1 - (largest - most[i])) / weight(i), power_of(i), Dir::Down);
      lo[i] = std::max(lo[i], Rational(-outer));
      hi[i] = std::min(hi[i], outer);
      if (lo[i] >= 0) lo[i] = std::max(lo[i], inner);  // the box on one side of 0: |v_i| >= inner
      else if (hi[i] <= 0) hi[i] = std::min(hi[i], Rational(-inner));
      if (lo[i] > hi[i]) return false;
    }
  }
  return true;
}

bool misses_hemisphere(std::vector<Rational> lo, std::vector<Rational> hi, int q, const std::vector<Rational>& metric) {
  return !contract_to_hemisphere(lo, hi, q, metric);
}

}  // namespace pbound::check
