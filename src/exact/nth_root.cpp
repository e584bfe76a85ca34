#include "exact/nth_root.h"

#include <algorithm>
#include <stdexcept>

namespace pbound {

namespace {
// floor(N^(1/D)) for N >= 0, and whether it is exact.
Integer floor_root(const Integer& N, int D, bool& exact) {
  Integer f;
  exact = mpz_root(f.get_mpz_t(), N.get_mpz_t(), static_cast<unsigned long>(D)) != 0;
  return f;
}
}  // namespace

std::optional<Rational> exact_root(const Rational& r, int D) {
  if (r < 0 || D < 1) throw std::logic_error("exact_root: needs r >= 0 and D >= 1");
  bool en = false, ed = false;
  Integer a = floor_root(r.get_num(), D, en), b = floor_root(r.get_den(), D, ed);
  if (!en || !ed) return std::nullopt;  // r in lowest terms is a D-th power iff num and den are
  Rational v(a, b);
  v.canonicalize();
  return v;
}

Rational root_upper(const Rational& r, int D, int bits, bool* is_exact) {
  if (r < 0 || D < 1) throw std::logic_error("root_upper: needs r >= 0 and D >= 1");
  // r^(1/D) <= ceil((num 2^(kD))^(1/D)) 2^-k / (floor((den 2^(jD))^(1/D)) 2^-j), with k and j
  // chosen so that both integer roots have more than bits + 3 bits: each is then within
  // 2^-(bits+3) relative of num^(1/D) and den^(1/D), and the quotient within 2^-bits of
  // r^(1/D). Numerator and denominator are rooted separately: the single root of
  // num den^(D-1) had D times their size (25e6 bits for D = 256, minutes per monomial).
  // (x 2^(kD))^(1/D) is an integer exactly when x^(1/D) is, so exactness needs no other root.
  bool exact_num = false, exact_den = false;
  auto scaled_root = [&](const Integer& x, bool up, long& shift, bool& exact) {
    long nbits = static_cast<long>(mpz_sizeinbase(x.get_mpz_t(), 2));
    shift = std::max(0L, bits + 4 - nbits / D);
    Integer scaled = x;
    mpz_mul_2exp(scaled.get_mpz_t(), scaled.get_mpz_t(), static_cast<unsigned long>(shift * D));
    Integer f = floor_root(scaled, D, exact);
    if (up && !exact) f += 1;
    return f;
  };
  long k = 0, j = 0;
  Integer top = scaled_root(r.get_num(), true, k, exact_num), bottom = scaled_root(r.get_den(), false, j, exact_den);
  if (is_exact) *is_exact = exact_num && exact_den;
  Integer num = top, den = bottom;
  if (j > k) mpz_mul_2exp(num.get_mpz_t(), num.get_mpz_t(), static_cast<unsigned long>(j - k));
  else mpz_mul_2exp(den.get_mpz_t(), den.get_mpz_t(), static_cast<unsigned long>(k - j));
  Rational v(num, den);
  v.canonicalize();
  return v;
}

}  // namespace pbound
