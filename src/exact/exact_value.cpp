#include "exact/exact_value.h"
#include "exact/rational_convert.h"

#include <stdexcept>

namespace pbound {

namespace {
// The sign of P(theta), P reduced modulo theta.poly (deg P < deg theta.poly).
int sign_at(const QPoly& P, RealRoot theta) {
  if (P.degree() <= 0) return P.is_zero() ? 0 : (P.coefficient(0) > 0 ? 1 : -1);
  if (theta.lo == theta.hi) {
    Rational v = P(theta.lo);
    return v > 0 ? 1 : v < 0 ? -1 : 0;
  }
  // theta is the only root of theta.poly in [lo, hi]; a common root of P and theta.poly there
  // can only be theta itself.
  QPoly g = gcd(P, theta.poly);
  if (g.degree() >= 1 && count_roots(g, theta.lo, theta.hi) > 0) return 0;
  // P(theta) != 0: the range of P over a small enough interval around theta excludes 0.
  for (int bits = 32;; bits *= 2) {
    QInterval v = range_enclosure(P, theta.lo, theta.hi);
    if (v.lo > 0) return 1;
    if (v.hi < 0) return -1;
    if (bits > (1 << 20)) throw std::logic_error("ExactValue: sign not separated from 0 after refinement");
    refine_root(theta, bits);
  }
}
}  // namespace

ExactValue::ExactValue(const QPoly& Q, const RealRoot& theta) : rational_(false), theta_(theta) {
  if (theta.poly.degree() < 1) throw std::logic_error("ExactValue: the root's polynomial is constant");
  Q_ = divide(Q, theta.poly).remainder;
  if (Q_.degree() <= 0 || theta.lo == theta.hi) {
    rational_ = true;
    r_ = Q_.degree() <= 0 ? Q_.coefficient(0) : Q_(theta.lo);
    Q_ = QPoly();
  }
}

const Rational& ExactValue::rational() const {
  if (!rational_) throw std::logic_error("ExactValue: the value is an algebraic number, not a rational");
  return r_;
}

int ExactValue::sign() const { return compare(Rational(0)); }

int ExactValue::compare(const Rational& c) const {
  if (rational_) return r_ > c ? 1 : r_ < c ? -1 : 0;
  return sign_at(Q_ - QPoly::constant(c), theta_);
}

int ExactValue::compare_abs(const Rational& c) const {
  int s = sign();
  if (s == 0) return Rational(0) > c ? 1 : Rational(0) < c ? -1 : 0;
  return s > 0 ? compare(c) : -compare(Rational(-c));
}

QInterval ExactValue::enclosure(int bits) const {
  if (rational_) return QInterval::point(r_);
  if (sign() == 0) return QInterval::point(Rational(0));  // a range around 0 never narrows relatively
  RealRoot t = theta_;
  for (int b = bits + 8;; b *= 2) {
    QInterval r = range_enclosure(Q_, t.lo, t.hi);
    if (r.lo > 0 || r.hi < 0) {
      // Ends rounded outward to dyadics (the exact range's ends have huge denominators).
      QInterval v{round_dyadic(r.lo, bits + 4, Rounding::Down), round_dyadic(r.hi, bits + 4, Rounding::Up)};
      if (relatively_narrow(v, bits)) return v;
    }
    if (b > (1 << 20)) throw std::logic_error("ExactValue: enclosure did not narrow");
    refine_root(t, b);
  }
}

Rational ExactValue::abs_lower(int bits) const {
  if (rational_) return abs_q(r_);
  QInterval v = enclosure(bits);
  if (v.lo >= 0) return v.lo;
  if (v.hi <= 0) return Rational(-v.hi);
  return Rational(0);
}

Rational ExactValue::abs_lower_above(const Rational& c) const {
  if (compare_abs(c) <= 0) throw std::logic_error("abs_lower_above: |value| is not above the given rational");
  for (int bits = 64;; bits *= 2) {
    Rational l = abs_lower(bits);
    if (l > c) return l;
  }
}

}  // namespace pbound
