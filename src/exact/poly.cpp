// The exact core's polynomial arithmetic (what the checker uses); text, doubles, affine
// substitution and integer multiples are in poly_producer.cpp, outside the core.
#include "exact/poly.h"

#include <algorithm>
#include <stdexcept>

namespace pbound {

QPoly::QPoly(std::vector<Rational> coefficients) : c_(std::move(coefficients)) {
  for (auto& c : c_) c.canonicalize();
  trim();
}

QPoly QPoly::constant(const Rational& c) { return QPoly({c}); }

QPoly QPoly::monomial(const Rational& c, int k) {
  if (k < 0) throw std::invalid_argument("QPoly::monomial: negative exponent");
  std::vector<Rational> v(static_cast<std::size_t>(k) + 1);
  v.back() = c;
  return QPoly(std::move(v));
}

void QPoly::trim() {
  while (!c_.empty() && c_.back() == 0) c_.pop_back();
}

Rational QPoly::coefficient(int k) const {
  if (k < 0 || k > degree()) return Rational(0);
  return c_[static_cast<std::size_t>(k)];
}

Rational QPoly::operator()(const Rational& x) const {
  Rational r(0);
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) r = r * x + *it;
  return r;
}

QPoly QPoly::derivative(int order) const {
  QPoly d = *this;
  for (int o = 0; o < order && !d.c_.empty(); ++o) {
    std::vector<Rational> v;
    for (std::size_t k = 1; k < d.c_.size(); ++k) v.push_back(d.c_[k] * static_cast<long>(k));
    d = QPoly(std::move(v));
  }
  return d;
}

QPoly QPoly::reversed(int d) const {
  std::vector<Rational> v(static_cast<std::size_t>(d) + 1);
  for (int k = 0; k <= degree(); ++k) v[static_cast<std::size_t>(d - k)] = c_[static_cast<std::size_t>(k)];
  return QPoly(std::move(v));
}

QPoly& QPoly::operator+=(const QPoly& o) {
  if (o.c_.size() > c_.size()) c_.resize(o.c_.size());
  for (std::size_t k = 0; k < o.c_.size(); ++k) c_[k] += o.c_[k];
  trim();
  return *this;
}

QPoly& QPoly::operator-=(const QPoly& o) {
  if (o.c_.size() > c_.size()) c_.resize(o.c_.size());
  for (std::size_t k = 0; k < o.c_.size(); ++k) c_[k] -= o.c_[k];
  trim();
  return *this;
}

QPoly& QPoly::operator*=(const Rational& c) {
  for (auto& x : c_) x *= c;
  trim();
  return *this;
}

Integer common_denominator(const std::vector<Rational>& c, std::vector<Integer>& numerators) {
  Integer d(1);
  for (const auto& x : c) mpz_lcm(d.get_mpz_t(), d.get_mpz_t(), x.get_den_mpz_t());
  numerators.resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    mpz_divexact(numerators[i].get_mpz_t(), d.get_mpz_t(), c[i].get_den_mpz_t());
    numerators[i] *= c[i].get_num();
  }
  return d;
}

QPoly operator*(const QPoly& a, const QPoly& b) {
  if (a.is_zero() || b.is_zero()) return QPoly();
  // Multiply the integer numerators and divide once: one gcd per coefficient instead of one
  // per term (the recursion of Assertion 2 multiplies polynomials with huge denominators).
  std::vector<Integer> A, B;
  Integer da = common_denominator(a.c_, A), db = common_denominator(b.c_, B);
  std::vector<Integer> C(A.size() + B.size() - 1);
  for (std::size_t i = 0; i < A.size(); ++i) {
    if (A[i] == 0) continue;
    for (std::size_t j = 0; j < B.size(); ++j) mpz_addmul(C[i + j].get_mpz_t(), A[i].get_mpz_t(), B[j].get_mpz_t());
  }
  Integer d = da * db;
  std::vector<Rational> v(C.size());
  for (std::size_t k = 0; k < C.size(); ++k) {
    mpq_set_num(v[k].get_mpq_t(), C[k].get_mpz_t());
    mpq_set_den(v[k].get_mpq_t(), d.get_mpz_t());
  }
  return QPoly(std::move(v));  // canonicalizes each coefficient
}

QPolyDivision divide(const QPoly& a, const QPoly& b) {
  if (b.is_zero()) throw std::invalid_argument("divide: division by the zero polynomial");
  const int db = b.degree();
  const Rational& lead = b.coefficients().back();
  std::vector<Rational> r = a.coefficients(), q(static_cast<std::size_t>(std::max(a.degree() - db + 1, 0)));
  for (int k = a.degree(); k >= db; --k) {  // cancel r's term of degree k exactly
    if (r[k] == 0) continue;
    const Rational f = r[k] / lead;
    q[k - db] = f;
    for (int i = 0; i <= db; ++i) r[k - db + i] -= f * b.coefficients()[i];
  }
  return {QPoly(std::move(q)), QPoly(std::move(r))};
}

QPoly positive_remainder(const QPoly& a, const QPoly& b) {
  if (b.is_zero()) throw std::invalid_argument("positive_remainder: division by the zero polynomial");
  std::vector<Integer> r, B;
  common_denominator(a.coefficients(), r);  // r = d a with d > 0
  common_denominator(b.coefficients(), B);  // B = e b with e > 0: the same remainder up to the factor
  const int db = static_cast<int>(B.size()) - 1;
  const Integer m = abs(B.back());
  const bool negative_lead = B.back() < 0;
  Integer f;
  for (int k = static_cast<int>(r.size()) - 1; k >= db; --k) {  // r <- m r - (+-r_k) x^(k-db) B
    if (r[k] == 0) continue;
    f = negative_lead ? Integer(-r[k]) : r[k];
    for (int i = 0; i < k; ++i) r[i] *= m;
    for (int i = 0; i < db; ++i) mpz_submul(r[k - db + i].get_mpz_t(), f.get_mpz_t(), B[i].get_mpz_t());
    r[k] = 0;
  }
  r.resize(std::min<std::size_t>(r.size(), static_cast<std::size_t>(db)));
  Integer g(0);
  for (const auto& x : r) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
  std::vector<Rational> c(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (g > 1) mpz_divexact(r[i].get_mpz_t(), r[i].get_mpz_t(), g.get_mpz_t());
    c[i] = Rational(r[i]);
  }
  return QPoly(std::move(c));
}

QPoly gcd(const QPoly& a0, const QPoly& b0) {
  QPoly a = a0, b = b0;
  while (!b.is_zero()) {
    QPoly r = positive_remainder(a, b);
    a = b;
    b = r;
  }
  if (a.is_zero()) return a;
  return a * Rational(1 / a.coefficients().back());
}

}  // namespace pbound
