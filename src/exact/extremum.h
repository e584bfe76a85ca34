#pragma once
// Certified extrema of g(r) = P(r) / r^e (e = 0 or 1) over an interval, from exact real
// root isolation of the derivative's numerator (P' for e = 0, r P' - P for e = 1).
// Contract: `enclosure` contains the true extremum; `bound` is a rational on the safe side
// (>= the true value for Max and MaxAbs, <= for Min). Its distance to the true value is at most
// 2^-64 relative, except when the value at an irrational critical point is so close to 0 that
// refining the root to 2^-4096 relative does not make the enclosure relatively narrow (a value
// of exactly 0 at an irrational point): then the enclosure is what that refinement gives.
// `where` reaches the enclosure's near end (the lower end of a max, the upper end of a min);
// `attained` says whether it is also proven to be the point of the extremum.
#include <optional>
#include <string>
#include <vector>

#include "exact/enclosure.h"
#include "exact/real_roots.h"

namespace pbound {

enum class ExtremumKind { Max, Min, MaxAbs };

// Where the extremum is attained: a rational point, an algebraic point (root of
// `root.poly` in [root.lo, root.hi]), or only approached as r -> +infinity.
struct ExtremumWitness {
  enum class Kind { Rational, Algebraic, Infinity } kind = Kind::Rational;
  Rational point;
  RealRoot root;
  std::string describe() const;
};

struct CertifiedExtremum {
  QInterval enclosure;
  Rational bound;
  ExtremumWitness where;
  bool attained = true;  // `where` is proven to be a point of the extremum (not only to reach the near end)
  bool exact() const { return enclosure.is_point(); }
  // "exact, attained at r = 3/2" or "irrational, rounded safe, attained at r ~ ...".
  std::string describe() const;
};

// Extremum of P(r)/r^e over [a, b] (b = nullopt means +infinity, allowed only for constant P).
// Preconditions: e in {0, 1}; a > 0 when e = 1 unless P(0) = 0; a <= b.
CertifiedExtremum piece_extremum(const QPoly& P, int e, const Rational& a, const std::optional<Rational>& b,
                                 ExtremumKind kind);

// Combines extrema of the same kind found on several pieces into the extremum of their union.
CertifiedExtremum combine_extrema(const std::vector<CertifiedExtremum>& parts, ExtremumKind kind);

// The safe-side rational for an enclosure: exact when the enclosure is a point, otherwise
// its outer end rounded outward to a dyadic with 66 bits.
Rational safe_bound(const QInterval& enclosure, ExtremumKind kind);

}  // namespace pbound
