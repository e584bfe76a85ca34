// Outside the exact core: the operations on polynomials only the producer uses (text, doubles,
// affine substitution, integer multiples for root isolation); the checker links poly.cpp only.
#include <algorithm>

#include "exact/poly.h"
#include "exact/poly_producer.h"

namespace pbound {

double QPoly::approximate(double x) const {
  double v = 0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) v = v * x + it->get_d();
  return v;
}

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
