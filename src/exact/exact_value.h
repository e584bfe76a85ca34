#pragma once
// A real number known exactly: a rational, or Q(theta) for a rational polynomial Q and a real
// algebraic number theta (a RealRoot: a polynomial f and an interval isolating one root of f).
// Every question asked of it is decided exactly: the sign of Q(theta) by gcd(Q, f) (zero when
// it vanishes at theta) and otherwise by refining theta until the rational range of Q over its
// interval excludes 0; comparisons with a rational c as the sign of (Q - c)(theta).
// Used for U^(j) at a state of a skew-symmetric system where 1 + |x|^2 has no rational root of
// the order the hemisphere coordinates need (optimize/tight_skew.h, q > 1).
#include "exact/enclosure.h"
#include "exact/real_roots.h"

namespace pbound {

class ExactValue {
 public:
  ExactValue(const Rational& r = Rational(0)) : rational_(true), r_(r) {}  // NOLINT: a rational is exact
  // Q(theta). Q is reduced modulo theta.poly (same value, lower degree); when what is left is
  // constant or theta is rational, the value is stored as the rational it is.
  ExactValue(const QPoly& Q, const RealRoot& theta);

  bool is_rational() const { return rational_; }
  // The value, when rational; throws std::logic_error otherwise (never a rounded stand-in).
  const Rational& rational() const;
  // Checked conversion (the chain objectives' values are always rational): throws unless rational.
  operator const Rational&() const { return rational(); }  // NOLINT

  int sign() const;                          // -1, 0, 1, exactly
  int compare(const Rational& c) const;      // sign of value - c, exactly
  int compare_abs(const Rational& c) const;  // sign of |value| - c, exactly

  // A rational interval containing the value with hi - lo <= 2^-bits max(|lo|, |hi|), its ends
  // dyadic; a point when the value is rational.
  QInterval enclosure(int bits = 64) const;
  // A rational l with 0 <= l <= |value| and |value| - l <= 2^-bits |value|; |value| itself when
  // rational.
  Rational abs_lower(int bits = 64) const;
  // Precondition |value| > c: a rational l with c < l <= |value| (throws std::logic_error if the
  // precondition fails).
  Rational abs_lower_above(const Rational& c) const;

  // The representation, when not rational: value = poly()(root()).
  const QPoly& poly() const { return Q_; }
  const RealRoot& root() const { return theta_; }

 private:
  bool rational_;
  Rational r_;
  QPoly Q_;
  RealRoot theta_;
};

}  // namespace pbound
