#include "check/dyadic_interval.h"

#include <stdexcept>

namespace pbound::check {

namespace {
using I128 = __int128;

int bit_length(I128 v) {  // of |v|, v != 0
  unsigned __int128 u = v < 0 ? static_cast<unsigned __int128>(-v) : static_cast<unsigned __int128>(v);
  auto hi = static_cast<unsigned long long>(u >> 64), lo = static_cast<unsigned long long>(u);
  return hi ? 128 - __builtin_clzll(hi) : 64 - __builtin_clzll(lo);
}

// floor (Down) or ceiling (Up) of v / 2^s, s >= 1; arithmetic shift is the floor.
I128 shift_round(I128 v, int s, Dir d) { return d == Dir::Down ? (v >> s) : -((-v) >> s); }

Dyadic normalize(I128 M, long e, Dir d) {
  if (M == 0) return {};
  int len = bit_length(M);
  if (len > 62) {
    M = shift_round(M, len - 62, d);
    e += len - 62;
    if (bit_length(M) > 62) {  // rounding up reached 2^62: exact halving
      M >>= 1;
      ++e;
    }
  } else if (len < 62) {
    M *= static_cast<I128>(1) << (62 - len);  // (multiplication: shifting a negative value is not portable)
    e -= 62 - len;
  }
  if (e > 1000000 || e < -1000000) throw std::overflow_error("checker dyadic: exponent out of range");
  return {static_cast<std::int64_t>(M), static_cast<int>(e)};
}
}  // namespace

Dyadic Dyadic::from(const Rational& q, Dir d) {
  if (q == 0) return {};
  // M = floor or ceil of q 2^k with k such that |M| has about 64 bits.
  long lg = static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) - static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 2));
  long k = 64 - lg;
  mpz_class num = q.get_num(), den = q.get_den(), M;
  if (k >= 0) num <<= static_cast<mp_bitcnt_t>(k);
  else den <<= static_cast<mp_bitcnt_t>(-k);
  if (d == Dir::Down) mpz_fdiv_q(M.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  else mpz_cdiv_q(M.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  // |M| < 2^66: split into two 64-bit halves.
  mpz_class a = abs(M), hi = a >> 64, lo = a - (hi << 64);
  unsigned __int128 u = (static_cast<unsigned __int128>(hi.get_ui()) << 64) | static_cast<unsigned __int128>(mpz_get_ui(lo.get_mpz_t()));
  if (mpz_sizeinbase(lo.get_mpz_t(), 2) > 64 || mpz_sizeinbase(hi.get_mpz_t(), 2) > 8)
    throw std::logic_error("checker dyadic: conversion out of range");
  I128 v = static_cast<I128>(u);
  if (M < 0) v = -v;
  (void)lg;
  return normalize(v, -k, d);
}

Dyadic Dyadic::from(std::int64_t v, Dir d) { return normalize(v, 0, d); }

Rational Dyadic::exact() const {
  Rational r = Rational(static_cast<long>(m));
  if (e >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  return r;
}

Dyadic neg(const Dyadic& a) { return {-a.m, a.e}; }

Dyadic mul(const Dyadic& a, const Dyadic& b, Dir d) {
  if (a.m == 0 || b.m == 0) return {};
  return normalize(static_cast<I128>(a.m) * b.m, static_cast<long>(a.e) + b.e, d);
}

Dyadic add(const Dyadic& x, const Dyadic& y, Dir d) {
  if (x.m == 0) return y;
  if (y.m == 0) return x;
  const Dyadic& a = x.e >= y.e ? x : y;
  const Dyadic& b = x.e >= y.e ? y : x;
  long diff = static_cast<long>(a.e) - b.e;
  if (diff <= 64) return normalize(static_cast<I128>(a.m) * (static_cast<I128>(1) << diff) + b.m, b.e, d);
  // |b| < 2^(a.e - 2) while |a| >= 2^(a.e + 61): one unit of a's mantissa in the direction
  // of b bounds the sum on the side that d asks for.
  bool b_pos = b.m > 0;
  I128 M = a.m;
  if (d == Dir::Down && !b_pos) M -= 1;
  if (d == Dir::Up && b_pos) M += 1;
  return normalize(M, a.e, d);
}

int compare(const Dyadic& a, const Dyadic& b) {
  int sa = (a.m > 0) - (a.m < 0), sb = (b.m > 0) - (b.m < 0);
  if (sa != sb) return sa < sb ? -1 : 1;
  if (sa == 0) return 0;
  // Same sign, both normalized: the exponent orders the magnitudes, then the mantissa.
  int mag = a.e != b.e ? (a.e < b.e ? -1 : 1) : (a.m == b.m ? 0 : ((a.m < 0 ? -a.m : a.m) < (b.m < 0 ? -b.m : b.m) ? -1 : 1));
  return sa > 0 ? mag : -mag;
}

namespace {
const Dyadic& lower_of(const Dyadic& a, const Dyadic& b) { return compare(a, b) <= 0 ? a : b; }
const Dyadic& upper_of(const Dyadic& a, const Dyadic& b) { return compare(a, b) >= 0 ? a : b; }
}  // namespace

DInterval operator+(const DInterval& a, const DInterval& b) { return {add(a.lo, b.lo, Dir::Down), add(a.hi, b.hi, Dir::Up)}; }
DInterval operator-(const DInterval& a) { return {neg(a.hi), neg(a.lo)}; }
DInterval operator-(const DInterval& a, const DInterval& b) { return a + (-b); }
DInterval operator*(const DInterval& a, const DInterval& b) {
  const Dyadic* A[2] = {&a.lo, &a.hi};
  const Dyadic* B[2] = {&b.lo, &b.hi};
  Dyadic lo = mul(a.lo, b.lo, Dir::Down), hi = mul(a.lo, b.lo, Dir::Up);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      if (i == 0 && j == 0) continue;
      Dyadic l = mul(*A[i], *B[j], Dir::Down), h = mul(*A[i], *B[j], Dir::Up);
      lo = lower_of(lo, l);
      hi = upper_of(hi, h);
    }
  return {lo, hi};
}
DInterval hull(const DInterval& a, const DInterval& b) { return {lower_of(a.lo, b.lo), upper_of(a.hi, b.hi)}; }
bool intersect(const DInterval& a, const DInterval& b, DInterval& out) {
  out = {upper_of(a.lo, b.lo), lower_of(a.hi, b.hi)};
  return compare(out.lo, out.hi) <= 0;
}

}  // namespace pbound::check
