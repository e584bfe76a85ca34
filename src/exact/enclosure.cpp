#include "exact/enclosure.h"

#include <algorithm>
#include <stdexcept>

namespace pbound {

QInterval operator+(const QInterval& a, const QInterval& b) { return {a.lo + b.lo, a.hi + b.hi}; }
QInterval operator-(const QInterval& a, const QInterval& b) { return {a.lo - b.hi, a.hi - b.lo}; }

QInterval operator*(const QInterval& a, const QInterval& b) {
  Rational p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

QInterval operator/(const QInterval& a, const QInterval& b) {
  if (b.lo <= 0 && b.hi >= 0) throw std::domain_error("interval division by an interval containing 0");
  return a * QInterval{1 / b.hi, 1 / b.lo};
}

QInterval abs(const QInterval& a) {
  if (a.lo >= 0) return a;
  if (a.hi <= 0) return {-a.hi, -a.lo};
  return {Rational(0), std::max(Rational(-a.lo), a.hi)};
}

QInterval range_enclosure(const QPoly& p, const Rational& lo, const Rational& hi) {
  if (lo == hi) return QInterval::point(p(lo));
  Rational c = (lo + hi) / 2, r = (hi - lo) / 2;
  // p(c + t) = sum_k a_k t^k with a_k = p^(k)(c)/k!; |t| <= r.
  QPoly shifted = p.compose_affine(Rational(1), c);
  Rational err(0), rk(1);
  for (int k = 1; k <= shifted.degree(); ++k) {
    rk *= r;
    err += abs_q(shifted.coefficient(k)) * rk;
  }
  Rational mid = shifted.coefficient(0);
  return {mid - err, mid + err};
}

bool relatively_narrow(const QInterval& v, int bits) {
  if (v.is_point()) return true;
  Rational scale = std::max(abs_q(v.lo), abs_q(v.hi));
  Rational tol = scale;
  mpq_div_2exp(tol.get_mpq_t(), tol.get_mpq_t(), static_cast<unsigned long>(bits));
  return v.width() <= tol;
}

}  // namespace pbound
