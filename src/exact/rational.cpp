#include "exact/rational.h"


#include <cctype>

#include "exact/input_error.h"

namespace pbound {

namespace {
bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}
Integer pow10(unsigned long e) {
  Integer r;
  mpz_ui_pow_ui(r.get_mpz_t(), 10, e);
  return r;
}
}  // namespace

Rational parse_rational(const std::string& text) {
  auto fail = [&]() -> Rational {
    throw std::invalid_argument("'" + echo_input(text) + "' is not an exact number (use 3, -7/12, 6.5 or 1e-3)");
  };
  std::string s = text;
  if (s.empty()) return fail();
  bool negative = false;
  std::size_t pos = 0;
  if (s[0] == '-' || s[0] == '+') {
    negative = s[0] == '-';
    pos = 1;
  }
  std::string body = s.substr(pos);
  Rational value;
  auto slash = body.find('/');
  if (slash != std::string::npos) {
    std::string num = body.substr(0, slash), den = body.substr(slash + 1);
    if (!all_digits(num) || !all_digits(den)) return fail();
    Integer d(den, 10);
    if (d == 0) throw std::invalid_argument("'" + echo_input(text) + "' has a zero denominator");
    value = Rational(Integer(num, 10), d);
  } else {
    std::string mant = body;
    long exponent = 0;
    auto e = body.find_first_of("eE");
    if (e != std::string::npos) {
      mant = body.substr(0, e);
      std::string ex = body.substr(e + 1);
      bool eneg = false;
      if (!ex.empty() && (ex[0] == '-' || ex[0] == '+')) {
        eneg = ex[0] == '-';
        ex = ex.substr(1);
      }
      if (!all_digits(ex) || ex.size() > 6) return fail();
      exponent = std::stol(ex) * (eneg ? -1 : 1);
    }
    std::string ip = mant, fp;
    auto dot = mant.find('.');
    if (dot != std::string::npos) {
      ip = mant.substr(0, dot);
      fp = mant.substr(dot + 1);
    }
    if (ip.empty() && fp.empty()) return fail();
    if ((!ip.empty() && !all_digits(ip)) || (!fp.empty() && !all_digits(fp))) return fail();
    Integer digits((ip.empty() ? std::string("0") : ip) + fp, 10);
    exponent -= static_cast<long>(fp.size());
    if (exponent >= 0)
      value = Rational(digits * pow10(static_cast<unsigned long>(exponent)));
    else
      value = Rational(digits, pow10(static_cast<unsigned long>(-exponent)));
  }
  value.canonicalize();
  return negative ? Rational(-value) : value;
}

std::string exact_string(const Rational& q) {
  Rational c = q;
  c.canonicalize();
  return c.get_str();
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

namespace {
// |q| rounded (in the direction `dir` applies to q) to n / 10^shift with `digits` significant digits.
struct DecimalDigits {
  Integer n;
  long shift = 0;
  bool negative = false;
};

DecimalDigits decimal_digits(const Rational& q, int digits, Rounding dir) {
  if (digits < 1) digits = 1;
  DecimalDigits d;
  d.negative = q < 0;
  Rational a = abs_q(q);
  // Rounding of |q|: for a negative q, rounding up means rounding |q| down.
  Rounding adir = dir;
  if (d.negative && dir == Rounding::Up) adir = Rounding::Down;
  else if (d.negative && dir == Rounding::Down) adir = Rounding::Up;
  // e10 = floor(log10 a), found from the binary exponent and then corrected exactly.
  long e10 = static_cast<long>(static_cast<double>(floor_log2(a)) * 0.30102999566398120);
  auto p10 = [](long k) { return k >= 0 ? Rational(pow10(k)) : Rational(1, pow10(-k)); };
  while (p10(e10) > a) --e10;
  while (p10(e10 + 1) <= a) ++e10;
  d.shift = digits - 1 - e10;  // a * 10^shift has `digits` digits before the point
  Rational scaled = a * p10(d.shift);
  if (adir == Rounding::Up) mpz_cdiv_q(d.n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  else if (adir == Rounding::Down) mpz_fdiv_q(d.n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  else {
    Rational h = scaled + Rational(1, 2);
    mpz_fdiv_q(d.n.get_mpz_t(), h.get_num_mpz_t(), h.get_den_mpz_t());
  }
  return d;
}
}  // namespace

Rational decimal_round(const Rational& q, int digits, Rounding dir) {
  if (q == 0) return Rational(0);
  DecimalDigits d = decimal_digits(q, digits, dir);
  Rational r = d.shift >= 0 ? Rational(d.n, pow10(d.shift)) : Rational(d.n * pow10(-d.shift));
  r.canonicalize();
  return d.negative ? Rational(-r) : r;
}

std::string decimal_string(const Rational& q, int digits, Rounding dir) {
  if (q == 0) return "0";
  DecimalDigits d = decimal_digits(q, digits, dir);
  const Integer& n = d.n;
  const long shift = d.shift;
  const bool negative = d.negative;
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
