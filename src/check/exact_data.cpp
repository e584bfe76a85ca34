#include "check/exact_data.h"

#include "check/checker.h"

namespace pbound::check {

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

// The format's one grammar for exact numbers (docs/proof-format.md): an integer "0", "7",
// "-12", or a fraction "p/q" in lowest terms with q >= 2 and the sign on p; no decimals, no
// exponents, no "+", no leading zeros, no "-0". A value written another way is not read as
// the number it might mean.
Rational rational_of(const nlohmann::json& v, const std::string& what) {
  if (!v.is_string()) throw Mismatch(what + ": not an exact number (a string \"p\" or \"p/q\")");
  const std::string& s = v.get_ref<const std::string&>();
  if (s.size() > kMaxExactNumberChars) throw Mismatch(what + ": an exact number longer than " + std::to_string(kMaxExactNumberChars) + " characters");
  const std::size_t start = !s.empty() && s[0] == '-' ? 1 : 0, slash = s.find('/');
  const std::size_t end = slash == std::string::npos ? s.size() : slash;
  bool ok = canonical_digits(s, start, end, start == 0 && slash == std::string::npos);
  if (ok && slash != std::string::npos) ok = canonical_digits(s, slash + 1, s.size(), false);
  if (!ok) throw Mismatch(what + ": '" + s.substr(0, 40) + "' is not an exact number in the format's form (p or p/q)");
  Rational q;
  if (slash == std::string::npos) {
    q = Rational(Integer(s));
  } else {
    Integer p(s.substr(0, slash)), d(s.substr(slash + 1));
    if (d == 1) throw Mismatch(what + ": '" + s.substr(0, 40) + "' has denominator 1 (write the integer)");
    Integer g;
    mpz_gcd(g.get_mpz_t(), p.get_mpz_t(), d.get_mpz_t());
    if (g != 1) throw Mismatch(what + ": '" + s.substr(0, 40) + "' is not in lowest terms");
    q = Rational(p, d);
  }
  return q;
}

std::vector<Rational> rationals_of(const nlohmann::json& v, std::size_t size, const std::string& what) {
  if (!v.is_array() || v.size() != size) throw Mismatch(what + ": expected a list of " + std::to_string(size));
  std::vector<Rational> out;
  for (const auto& x : v) out.push_back(rational_of(x, what));
  return out;
}

}  // namespace pbound::check
