#pragma once
// The checker's own outward-rounded arithmetic (independent of the producer's Boost.Interval
// and MPFR): dyadic numbers m 2^e with a 62-bit integer mantissa, every operation done exactly
// in 128-bit integers and then rounded toward -infinity or +infinity by integer shifts; and
// intervals of them. No floating point, no rounding modes.
//
// Contract: add/mul with Down return a dyadic <= the exact result, with Up one >= it; an
// interval operation returns an interval containing every exact result of its operands.
#include <cstdint>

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

struct DInterval {
  Dyadic lo, hi;
  static DInterval point(const Dyadic& x) { return {x, x}; }
  static DInterval from(const Rational& q) { return {Dyadic::from(q, Dir::Down), Dyadic::from(q, Dir::Up)}; }
  static DInterval from(std::int64_t v) { return {Dyadic::from(v, Dir::Down), Dyadic::from(v, Dir::Up)}; }
};
DInterval operator+(const DInterval& a, const DInterval& b);
DInterval operator-(const DInterval& a, const DInterval& b);
DInterval operator-(const DInterval& a);
DInterval operator*(const DInterval& a, const DInterval& b);
DInterval hull(const DInterval& a, const DInterval& b);
// a intersected with b; false when they are disjoint.
bool intersect(const DInterval& a, const DInterval& b, DInterval& out);

}  // namespace pbound::check
