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

double QPoly::approximate(double x) const {
  double v = 0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) v = v * x + it->get_d();
  return v;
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

namespace {
Integer common_denominator(const std::vector<Rational>& c, std::vector<Integer>& numerators);
}  // namespace

QPoly QPoly::compose_affine(const Rational& a, const Rational& b) const {
  // In integers, reducing once at the end: with a x + b = (u x + v)/w and c_k = C_k / D,
  // D w^deg p(a x + b) = sum_k C_k w^(deg-k) (u x + v)^k. (Horner over rationals spent seconds
  // in gcds for a degree-61 hermite transition with 1e297-sized L and S.)
  if (c_.empty()) return QPoly();
  const std::size_t deg = c_.size() - 1;
  Integer u = a.get_num() * b.get_den(), v = b.get_num() * a.get_den(), w = a.get_den() * b.get_den();
  std::vector<Integer> C;
  Integer D = common_denominator(c_, C);
  std::vector<Integer> wpow(deg + 1, Integer(1));
  for (std::size_t k = 1; k <= deg; ++k) wpow[k] = wpow[k - 1] * w;
  std::vector<Integer> sum(deg + 1), power{Integer(1)};  // power = (u x + v)^k
  for (std::size_t k = 0; k <= deg; ++k) {
    if (k > 0) {
      std::vector<Integer> next(power.size() + 1);
      for (std::size_t i = 0; i < power.size(); ++i) {
        mpz_addmul(next[i].get_mpz_t(), power[i].get_mpz_t(), v.get_mpz_t());
        mpz_addmul(next[i + 1].get_mpz_t(), power[i].get_mpz_t(), u.get_mpz_t());
      }
      power.swap(next);
    }
    if (C[k] == 0) continue;
    Integer f = C[k] * wpow[deg - k];
    for (std::size_t i = 0; i < power.size(); ++i) mpz_addmul(sum[i].get_mpz_t(), f.get_mpz_t(), power[i].get_mpz_t());
  }
  Integer den = D * wpow[deg];
  std::vector<Rational> out(deg + 1);
  for (std::size_t i = 0; i <= deg; ++i) {
    mpq_set_num(out[i].get_mpq_t(), sum[i].get_mpz_t());
    mpq_set_den(out[i].get_mpq_t(), den.get_mpz_t());
  }
  return QPoly(std::move(out));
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

namespace {
// p = P / d with P integer: d the lcm of the denominators.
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
}  // namespace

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

bool QPoly::all_coefficients_nonnegative() const {
  return std::all_of(c_.begin(), c_.end(), [](const Rational& c) { return c >= 0; });
}

std::string QPoly::to_string(const std::string& var) const {
  if (c_.empty()) return "0";
  std::string out;
  for (std::size_t k = 0; k < c_.size(); ++k) {
    if (c_[k] == 0) continue;
    Rational c = c_[k];
    bool neg = c < 0;
    if (!out.empty()) out += neg ? " - " : " + ";
    else if (neg) out += "-";
    Rational a = abs_q(c);
    std::string mono = k == 0 ? "" : (k == 1 ? var : var + "^" + std::to_string(k));
    if (k == 0) out += exact_string(a);
    else if (a == 1) out += mono;
    else out += exact_string(a) + " " + mono;
  }
  return out;
}

std::vector<std::string> QPoly::exact_coefficients() const {
  std::vector<std::string> v;
  for (const auto& c : c_) v.push_back(exact_string(c));
  return v;
}

QPolyDivision divide(const QPoly& a, const QPoly& b) {
  if (b.is_zero()) throw std::invalid_argument("divide: division by the zero polynomial");
  QPolyDivision d{QPoly(), a};
  const Rational lead = b.coefficients().back();
  while (!d.remainder.is_zero() && d.remainder.degree() >= b.degree()) {
    QPoly t = QPoly::monomial(d.remainder.coefficients().back() / lead, d.remainder.degree() - b.degree());
    d.quotient += t;
    d.remainder -= t * b;
  }
  return d;
}

QPoly gcd(const QPoly& a0, const QPoly& b0) {
  QPoly a = a0, b = b0;
  while (!b.is_zero()) {
    QPoly r = divide(a, b).remainder;
    a = b;
    b = r;
  }
  if (a.is_zero()) return a;
  return a * Rational(1 / a.coefficients().back());
}

std::vector<Integer> integer_multiple(const QPoly& p) {
  std::vector<Integer> v;
  common_denominator(p.coefficients(), v);
  Integer g(0);
  for (const auto& x : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
  if (g > 1)
    for (auto& x : v) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
  return v;
}

}  // namespace pbound
