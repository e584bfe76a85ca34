#include "proof/format/exact_number.h"

#include <stdexcept>

#include "exact/input_error.h"

namespace pbound {

namespace {
// digits: a nonempty run of 0-9 without a leading zero (unless it is "0" and zero_ok).
bool canonical_digits(const std::string& s, std::size_t from, std::size_t to, bool zero_ok) {
  if (from >= to) return false;
  for (std::size_t i = from; i < to; ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  if (s[from] == '0') return zero_ok && to - from == 1;
  return true;
}
}  // namespace

Rational read_exact_number(const std::string& s) {
  if (s.size() > kMaxExactNumberChars)
    throw std::invalid_argument("an exact number longer than " + std::to_string(kMaxExactNumberChars) + " characters");
  const std::string quoted = "'" + echo_input(s, 40) + "'";
  const std::size_t start = !s.empty() && s[0] == '-' ? 1 : 0, slash = s.find('/');
  const std::size_t end = slash == std::string::npos ? s.size() : slash;
  bool ok = canonical_digits(s, start, end, start == 0 && slash == std::string::npos);
  if (ok && slash != std::string::npos) ok = canonical_digits(s, slash + 1, s.size(), false);
  if (!ok) throw std::invalid_argument(quoted + " is not an exact number in the format's form (p or p/q)");
  if (slash == std::string::npos) return Rational(Integer(s));
  Integer p(s.substr(0, slash)), d(s.substr(slash + 1));
  if (d == 1) throw std::invalid_argument(quoted + " has denominator 1 (write the integer)");
  Integer g;
  mpz_gcd(g.get_mpz_t(), p.get_mpz_t(), d.get_mpz_t());
  if (g != 1) throw std::invalid_argument(quoted + " is not in lowest terms");
  return Rational(p, d);
}

}  // namespace pbound
