#pragma once
// The checker's own outward-rounded arithmetic (independent of the producer's Boost.Interval
// and MPFR): dyadic numbers m 2^e with a 62-bit integer mantissa, every operation done exactly
// in 128-bit integers and then rounded toward -infinity or +infinity by integer shifts; and
// intervals of them. No floating point, no rounding modes.
//
// Contract: add/mul with Down return a dyadic <= the exact result, with Up one >= it; an
// interval operation returns an interval containing every exact result of its operands.
#include <cstdint>
#include <stdexcept>

#include "exact/rational.h"

namespace pbound::check {

enum class Dir { Down, Up };

struct Dyadic {
  std::int64_t m = 0;  // 0, or 2^61 <= |m| < 2^62 (normalized)
  int e = 0;
  static Dyadic from(const Rational& q, Dir d);  // rounded in direction d (exact for doubles)
  static Dyadic from(std::int64_t v, Dir d);     // rounded in direction d (exact when |v| < 2^62)
  Rational exact() const;
};
Dyadic add(const Dyadic& a, const Dyadic& b, Dir d);
Dyadic mul(const Dyadic& a, const Dyadic& b, Dir d);
Dyadic neg(const Dyadic& a);
int compare(const Dyadic& a, const Dyadic& b);  // sign of a - b, exact

// The operations on dyadics, inline: they are the innermost loop of every leaf check.
namespace dyadic_detail {
using I128 = __int128;

inline int bit_length(I128 v) {  // of |v|, v != 0
  unsigned __int128 u = v < 0 ? static_cast<unsigned __int128>(-v) : static_cast<unsigned __int128>(v);
  auto hi = static_cast<unsigned long long>(u >> 64), lo = static_cast<unsigned long long>(u);
  return hi ? 128 - __builtin_clzll(hi) : 64 - __builtin_clzll(lo);
}

// floor (Down) or ceiling (Up) of v / 2^s, s >= 1; arithmetic shift is the floor.
inline I128 shift_round(I128 v, int s, Dir d) { return d == Dir::Down ? (v >> s) : -((-v) >> s); }

inline Dyadic normalize(I128 M, long e, Dir d) {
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
}  // namespace dyadic_detail

inline Dyadic neg(const Dyadic& a) { return {-a.m, a.e}; }

inline Dyadic mul(const Dyadic& a, const Dyadic& b, Dir d) {
  if (a.m == 0 || b.m == 0) return {};
  return dyadic_detail::normalize(static_cast<dyadic_detail::I128>(a.m) * b.m, static_cast<long>(a.e) + b.e, d);
}

inline Dyadic add(const Dyadic& x, const Dyadic& y, Dir d) {
  if (x.m == 0) return y;
  if (y.m == 0) return x;
  const Dyadic& a = x.e >= y.e ? x : y;
  const Dyadic& b = x.e >= y.e ? y : x;
  long diff = static_cast<long>(a.e) - b.e;
  using dyadic_detail::I128;
  if (diff <= 64) return dyadic_detail::normalize(static_cast<I128>(a.m) * (static_cast<I128>(1) << diff) + b.m, b.e, d);
  // |b| < 2^(a.e - 2) while |a| >= 2^(a.e + 61): one unit of a's mantissa in the direction
  // of b bounds the sum on the side that d asks for.
  bool b_pos = b.m > 0;
  I128 M = a.m;
  if (d == Dir::Down && !b_pos) M -= 1;
  if (d == Dir::Up && b_pos) M += 1;
  return dyadic_detail::normalize(M, a.e, d);
}

inline int compare(const Dyadic& a, const Dyadic& b) {
  int sa = (a.m > 0) - (a.m < 0), sb = (b.m > 0) - (b.m < 0);
  if (sa != sb) return sa < sb ? -1 : 1;
  if (sa == 0) return 0;
  // Same sign, both normalized: the exponent orders the magnitudes, then the mantissa.
  int mag = a.e != b.e ? (a.e < b.e ? -1 : 1) : (a.m == b.m ? 0 : ((a.m < 0 ? -a.m : a.m) < (b.m < 0 ? -b.m : b.m) ? -1 : 1));
  return sa > 0 ? mag : -mag;
}

struct DInterval {
  Dyadic lo, hi;
  static DInterval point(const Dyadic& x) { return {x, x}; }
  static DInterval from(const Rational& q) { return {Dyadic::from(q, Dir::Down), Dyadic::from(q, Dir::Up)}; }
  static DInterval from(std::int64_t v) { return {Dyadic::from(v, Dir::Down), Dyadic::from(v, Dir::Up)}; }
};
inline DInterval operator+(const DInterval& a, const DInterval& b) { return {add(a.lo, b.lo, Dir::Down), add(a.hi, b.hi, Dir::Up)}; }
inline DInterval operator-(const DInterval& a) { return {neg(a.hi), neg(a.lo)}; }
inline DInterval operator-(const DInterval& a, const DInterval& b) { return a + (-b); }
DInterval operator*(const DInterval& a, const DInterval& b);
DInterval hull(const DInterval& a, const DInterval& b);
// a intersected with b; false when they are disjoint.
bool intersect(const DInterval& a, const DInterval& b, DInterval& out);

}  // namespace pbound::check
