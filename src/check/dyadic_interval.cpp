#include "check/dyadic_interval.h"

#include <stdexcept>

namespace pbound::check {

using dyadic_detail::I128;
using dyadic_detail::normalize;

Dyadic Dyadic::from(const Rational& q, Dir d) {
  if (q == 0) return {};
  // M = floor or ceil of q 2^k with k such that |M| has about 64 bits (GMP temporaries kept
  // per thread: a leaf converts its box and centres, and allocation would dominate).
  const mpz_srcptr qn = mpq_numref(q.get_mpq_t()), qd = mpq_denref(q.get_mpq_t());
  long lg = static_cast<long>(mpz_sizeinbase(qn, 2)) - static_cast<long>(mpz_sizeinbase(qd, 2));
  long k = 64 - lg;
  thread_local mpz_class num, den, M;
  if (k >= 0) mpz_mul_2exp(num.get_mpz_t(), qn, static_cast<mp_bitcnt_t>(k));
  else mpz_set(num.get_mpz_t(), qn);
  if (k >= 0) mpz_set(den.get_mpz_t(), qd);
  else mpz_mul_2exp(den.get_mpz_t(), qd, static_cast<mp_bitcnt_t>(-k));
  if (d == Dir::Down) mpz_fdiv_q(M.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  else mpz_cdiv_q(M.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  // |M| < 2^66: its two low 64-bit limbs.
  static_assert(GMP_NUMB_BITS == 64, "checker dyadic: 64-bit GMP limbs");
  if (mpz_sizeinbase(M.get_mpz_t(), 2) > 72) throw std::logic_error("checker dyadic: conversion out of range");
  unsigned __int128 u = (static_cast<unsigned __int128>(mpz_getlimbn(M.get_mpz_t(), 1)) << 64) |
                        static_cast<unsigned __int128>(mpz_getlimbn(M.get_mpz_t(), 0));
  I128 v = static_cast<I128>(u);
  if (mpz_sgn(M.get_mpz_t()) < 0) v = -v;
  return normalize(v, -k, d);
}

Dyadic Dyadic::from(std::int64_t v, Dir d) { return normalize(v, 0, d); }

Rational Dyadic::exact() const {
  Rational r = Rational(static_cast<long>(m));
  if (e >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  return r;
}

namespace {
const Dyadic& lower_of(const Dyadic& a, const Dyadic& b) { return compare(a, b) <= 0 ? a : b; }
const Dyadic& upper_of(const Dyadic& a, const Dyadic& b) { return compare(a, b) >= 0 ? a : b; }

DInterval product_of_all_ends(const DInterval& a, const DInterval& b) {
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
}  // namespace

// The ends of the product are the least and the greatest product of ends, each rounded
// outward. For ordered operands their signs say which products those are (rounding is
// monotone, so the rounded extremes are the extremes of the rounded products): the same
// result as comparing all four, with two or four multiplications instead of eight.
// (A zero operand gives the zero interval {}, as mul gives {} for every product.)
DInterval operator*(const DInterval& a, const DInterval& b) {
  if ((a.lo.m == 0 && a.hi.m == 0) || (b.lo.m == 0 && b.hi.m == 0)) return {};  // every product of ends is 0
  if (compare(a.lo, a.hi) > 0 || compare(b.lo, b.hi) > 0) return product_of_all_ends(a, b);
  auto ends = [](const Dyadic& l1, const Dyadic& l2, const Dyadic& h1, const Dyadic& h2) {
    return DInterval{mul(l1, l2, Dir::Down), mul(h1, h2, Dir::Up)};
  };
  if (a.lo.m >= 0) {
    if (b.lo.m >= 0) return ends(a.lo, b.lo, a.hi, b.hi);
    if (b.hi.m <= 0) return ends(a.hi, b.lo, a.lo, b.hi);
    return ends(a.hi, b.lo, a.hi, b.hi);
  }
  if (a.hi.m <= 0) {
    if (b.lo.m >= 0) return ends(a.lo, b.hi, a.hi, b.lo);
    if (b.hi.m <= 0) return ends(a.hi, b.hi, a.lo, b.lo);
    return ends(a.lo, b.hi, a.lo, b.lo);
  }
  if (b.lo.m >= 0) return ends(a.lo, b.hi, a.hi, b.hi);
  if (b.hi.m <= 0) return ends(a.hi, b.lo, a.lo, b.lo);
  return {lower_of(mul(a.lo, b.hi, Dir::Down), mul(a.hi, b.lo, Dir::Down)), upper_of(mul(a.lo, b.lo, Dir::Up), mul(a.hi, b.hi, Dir::Up))};
}
DInterval hull(const DInterval& a, const DInterval& b) { return {lower_of(a.lo, b.lo), upper_of(a.hi, b.hi)}; }
bool intersect(const DInterval& a, const DInterval& b, DInterval& out) {
  out = {upper_of(a.lo, b.lo), lower_of(a.hi, b.hi)};
  return compare(out.lo, out.hi) <= 0;
}

}  // namespace pbound::check
