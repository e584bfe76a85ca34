// Outside the exact core (exact/rational.cpp): the shorter forms of a rational the producer
// makes and the checker never does: decimals, doubles (by MPFR) and dyadic rationals.
#include <mpfr.h>

#include <string>

#include "exact/rational.h"
#include "exact/rational_convert.h"

namespace pbound {

// The number decimal_string prints, read back: its digits are exactly the rounded decimal.
Rational decimal_round(const Rational& q, int digits, Rounding dir) { return parse_rational(decimal_string(q, digits, dir)); }

std::string readable_decimal(const Rational& q, int digits, Rounding dir) {
  const std::string fixed = decimal_string(q, digits, dir);
  if (q == 0) return fixed;
  const bool negative = fixed[0] == '-';
  const std::string a = negative ? fixed.substr(1) : fixed;
  std::string significant;  // the digits without leading and trailing zeros
  long exponent = 0;         // of the first significant digit
  const std::size_t point = a.find('.');
  const std::string whole = a.substr(0, point);
  if (whole != "0") {
    if (whole.size() < 16) return fixed;  // |q| < 1e15
    exponent = static_cast<long>(whole.size()) - 1;
    significant = whole + (point == std::string::npos ? "" : a.substr(point + 1));
  } else {  // 0.000ddd
    const std::string frac = a.substr(point + 1);
    const std::size_t first = frac.find_first_not_of('0');
    if (first < 6) return fixed;  // |q| >= 1e-6
    exponent = -static_cast<long>(first) - 1;
    significant = frac.substr(first);
  }
  significant.erase(significant.find_last_not_of('0') + 1);
  std::string out = significant.substr(0, 1);
  if (significant.size() > 1) out += "." + significant.substr(1);
  return (negative ? "-" : "") + out + "e" + (exponent >= 0 ? "+" : "") + std::to_string(exponent);
}

double nearest_double(const Rational& q) { return rounded_double(q, Rounding::Nearest); }

double rounded_double(const Rational& q, Rounding dir) {
  const mpfr_rnd_t rnd = dir == Rounding::Up ? MPFR_RNDU : dir == Rounding::Down ? MPFR_RNDD : MPFR_RNDN;
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, q.get_mpq_t(), rnd);
  double d = mpfr_get_d(f, rnd);  // exact for normal doubles (f has 53 bits); directed below them
  mpfr_clear(f);
  return d;
}

Rational round_dyadic(const Rational& q, int bits, Rounding dir) {
  if (q == 0) return q;
  // scale = 2^(bits - floor_log2(q) + 1): the integer part of q*scale has > bits bits.
  long shift = bits - floor_log2(q) + 1;
  Rational scaled = q;
  if (shift >= 0)
    mpq_mul_2exp(scaled.get_mpq_t(), scaled.get_mpq_t(), static_cast<unsigned long>(shift));
  else
    mpq_div_2exp(scaled.get_mpq_t(), scaled.get_mpq_t(), static_cast<unsigned long>(-shift));
  Integer n;
  switch (dir) {
    case Rounding::Up: mpz_cdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t()); break;
    case Rounding::Down: mpz_fdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t()); break;
    case Rounding::Nearest: {
      Rational h = scaled + Rational(1, 2);
      mpz_fdiv_q(n.get_mpz_t(), h.get_num_mpz_t(), h.get_den_mpz_t());
      break;
    }
  }
  Rational r(n);
  if (shift >= 0)
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(shift));
  else
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(-shift));
  return r;
}

}  // namespace pbound
