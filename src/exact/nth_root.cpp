#include "exact/nth_root.h"

#include <stdexcept>

namespace pbound {

namespace {
// floor(N^(1/D)) for N >= 0, and whether it is exact.
Integer floor_root(const Integer& N, int D, bool& exact) {
  Integer f;
  exact = mpz_root(f.get_mpz_t(), N.get_mpz_t(), static_cast<unsigned long>(D)) != 0;
  return f;
}
Integer ipow(const Integer& a, unsigned long k) {
  Integer r;
  mpz_pow_ui(r.get_mpz_t(), a.get_mpz_t(), k);
  return r;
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

Rational root_upper(const Rational& r, int D, int bits) {
  if (auto e = exact_root(r, D)) return *e;
  // r^(1/D) = (num den^(D-1))^(1/D) / den. Scale by 2^(k D) so that the integer root has more
  // than `bits` bits; then ceil(root)/ (den 2^k) >= r^(1/D) and exceeds it by at most one unit
  // of 2^-k/den, i.e. by less than 2^-bits relative.
  const Integer& num = r.get_num();
  const Integer& den = r.get_den();
  Integer N = num * ipow(den, static_cast<unsigned long>(D - 1));
  long nbits = static_cast<long>(mpz_sizeinbase(N.get_mpz_t(), 2));
  long k = bits + 2 - nbits / D;
  if (k < 0) k = 0;
  Integer scaled = N;
  mpz_mul_2exp(scaled.get_mpz_t(), scaled.get_mpz_t(), static_cast<unsigned long>(k * D));
  bool exact = false;
  Integer f = floor_root(scaled, D, exact);
  if (!exact) f += 1;
  Integer d = den;
  mpz_mul_2exp(d.get_mpz_t(), d.get_mpz_t(), static_cast<unsigned long>(k));
  Rational v(f, d);
  v.canonicalize();
  return v;
}

}  // namespace pbound
