// Outside the exact core: the parser of numbers as users write them (decimals, exponents),
// which the checker never uses (it reads the proof format's strict grammar only).
#include <cctype>

#include "exact/input_error.h"
#include "exact/rational.h"
#include "exact/rational_convert.h"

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

}  // namespace pbound
