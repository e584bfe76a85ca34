// The exact core's conversions of rationals: exact and decimal text, powers, floor(log2).
// Parsing user text (rational_input.cpp) and the shorter forms (rational_rounding.cpp) are
// outside the core: the checker makes neither.
#include "exact/rational.h"

namespace pbound {

namespace {
Integer pow10(unsigned long e) {
  Integer r;
  mpz_ui_pow_ui(r.get_mpz_t(), 10, e);
  return r;
}
}  // namespace

std::string exact_string(const Rational& q) {
  Rational c = q;
  c.canonicalize();
  return c.get_str();
}

Rational power(const Rational& q, unsigned long k) {
  Rational r = q;
  r.canonicalize();
  mpz_pow_ui(r.get_num_mpz_t(), r.get_num_mpz_t(), k);
  mpz_pow_ui(r.get_den_mpz_t(), r.get_den_mpz_t(), k);
  return r;
}

long floor_log2(const Rational& q) {
  if (q == 0) throw std::invalid_argument("floor_log2: zero has no logarithm");
  Rational a = abs_q(q);
  // log2(num) - log2(den) within one, then correct.
  long e = static_cast<long>(mpz_sizeinbase(a.get_num_mpz_t(), 2)) -
           static_cast<long>(mpz_sizeinbase(a.get_den_mpz_t(), 2));
  Rational p;
  auto pow2 = [](long k) {
    Rational r(1);
    if (k >= 0)
      mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(k));
    else
      mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(-k));
    return r;
  };
  while (pow2(e) > a) --e;
  while (pow2(e + 1) <= a) ++e;
  return e;
}

std::string decimal_string(const Rational& q, int digits, Rounding dir) {
  if (q == 0) return "0";
  if (digits < 1) digits = 1;
  const bool negative = q < 0;
  Rational a = abs_q(q);
  // Rounding of |q|: for a negative q, rounding up means rounding |q| down.
  Rounding adir = dir;
  if (negative && dir == Rounding::Up) adir = Rounding::Down;
  else if (negative && dir == Rounding::Down) adir = Rounding::Up;
  // e10 = floor(log10 a), found from the binary exponent and then corrected exactly.
  long e10 = static_cast<long>(static_cast<double>(floor_log2(a)) * 0.30102999566398120);
  auto p10 = [](long k) { return k >= 0 ? Rational(pow10(k)) : Rational(1, pow10(-k)); };
  while (p10(e10) > a) --e10;
  while (p10(e10 + 1) <= a) ++e10;
  const long shift = digits - 1 - e10;  // a * 10^shift has `digits` digits before the point
  Rational scaled = a * p10(shift);
  Integer n;  // |q| 10^shift rounded to an integer
  if (adir == Rounding::Up) mpz_cdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  else if (adir == Rounding::Down) mpz_fdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  else {
    Rational h = scaled + Rational(1, 2);
    mpz_fdiv_q(n.get_mpz_t(), h.get_num_mpz_t(), h.get_den_mpz_t());
  }
  std::string ds = n.get_str();
  std::string out;
  if (shift <= 0) {
    out = ds + std::string(static_cast<std::size_t>(-shift), '0');
  } else if (static_cast<long>(ds.size()) > shift) {
    out = ds.substr(0, ds.size() - shift) + "." + ds.substr(ds.size() - shift);
  } else {
    out = "0." + std::string(static_cast<std::size_t>(shift - static_cast<long>(ds.size())), '0') + ds;
  }
  if (out.find('.') != std::string::npos) {
    while (out.back() == '0') out.pop_back();
    if (out.back() == '.') out.pop_back();
  }
  return negative ? "-" + out : out;
}

}  // namespace pbound
