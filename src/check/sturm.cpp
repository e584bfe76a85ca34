#include "check/sturm.h"

#include <stdexcept>
#include <vector>

namespace pbound::check {

namespace {
// a / b, exact (b divides a).
QPoly quo(const QPoly& a, const QPoly& b) {
  QPolyDivision d = divide(a, b);
  if (!d.remainder.is_zero()) throw std::logic_error("sturm: inexact division");
  return d.quotient;
}

int sign(const Rational& v) { return v > 0 ? 1 : v < 0 ? -1 : 0; }

// Sign of p at an end: the value at a rational, the leading behaviour at +-infinity.
int sign_at(const QPoly& p, const Bound& x, bool upper_end) {
  if (x) return sign(p(*x));
  if (p.is_zero()) return 0;
  int s = sign(p.coefficients().back());
  return upper_end || p.degree() % 2 == 0 ? s : -s;
}

int variations(const std::vector<QPoly>& chain, const Bound& x, bool upper_end) {
  int v = 0, last = 0;
  for (const auto& q : chain) {
    int s = sign_at(q, x, upper_end);
    if (s == 0) continue;
    if (last != 0 && s != last) ++v;
    last = s;
  }
  return v;
}

// Each term a positive multiple of the classical one (-remainder), which leaves every count of
// sign variations unchanged and keeps the coefficients integers of moderate size.
std::vector<QPoly> sturm_chain(const QPoly& p) {
  std::vector<QPoly> c = {p, p.derivative()};
  while (!c.back().is_zero()) c.push_back(positive_remainder(c[c.size() - 2], c.back()) * Rational(-1));
  c.pop_back();
  return c;
}

// Roots in (a, b] of a square-free q: V(a) - V(b), zeros dropped from the sign sequence.
int roots_in_half_open(const QPoly& q, const Bound& a, const Bound& b) {
  auto chain = sturm_chain(q);
  return variations(chain, a, false) - variations(chain, b, true);
}

// Yun's algorithm: f[i-1] is the (monic) product of the roots of p of multiplicity exactly i.
std::vector<QPoly> yun_factors(const QPoly& p) {
  QPoly a0 = gcd(p, p.derivative());
  QPoly b = quo(p, a0), c = quo(p.derivative(), a0);
  QPoly d = c - b.derivative();
  std::vector<QPoly> f;
  while (b.degree() > 0) {
    QPoly a = gcd(b, d);
    f.push_back(a);
    QPoly nb = quo(b, a);
    c = quo(d, a);
    b = nb;
    d = c - b.derivative();
  }
  return f;
}

// The product of the square-free factors of odd multiplicity of p.
QPoly odd_multiplicity_part(const QPoly& p) {
  QPoly odd = QPoly::constant(Rational(1));
  std::vector<QPoly> f = yun_factors(p);
  for (std::size_t i = 0; i < f.size(); i += 2) odd = odd * f[i];
  return odd;
}

// A rational in (a, b) (b possibly +infinity) where Q does not vanish; Q != 0.
Rational nonroot_inside(const QPoly& Q, const Rational& a, const Bound& b) {
  Rational lo = a, hi = b ? *b : a + 1;
  Rational x = (lo + hi) / 2;
  while (Q(x) == 0) {  // finitely many roots: halving towards a meets a non-root
    hi = x;
    x = (lo + hi) / 2;
  }
  return x;
}
}  // namespace

int roots_in_open(const QPoly& p, const Bound& a, const Bound& b) {
  if (p.is_zero()) throw std::invalid_argument("roots_in_open: zero polynomial");
  QPoly q = square_free_part(p);
  if (q.degree() <= 0) return 0;
  int n = roots_in_half_open(q, a, b);
  if (b && q(*b) == 0) --n;
  return n;
}

bool nonnegative_on(const QPoly& Q, const Rational& a, const Bound& b) {
  if (Q.is_zero()) return true;
  if (b && *b == a) return Q(a) >= 0;
  // The sign of Q is constant on (a, b) away from its zeros unless a root of odd multiplicity
  // lies inside; the ends follow by continuity.
  QPoly odd = odd_multiplicity_part(Q);
  if (odd.degree() > 0 && roots_in_open(odd, a, b) > 0) return false;
  return Q(nonroot_inside(Q, a, b)) > 0;
}

bool positive_on_half_open(const QPoly& Q, const Rational& a, const Rational& b) {
  if (Q.is_zero() || Q(b) <= 0) return false;
  if (Q.degree() > 0 && roots_in_open(Q, a, b) > 0) return false;
  return true;  // no root in (a, b], positive at b
}

bool isolates_one_root(const Algebraic& x) {
  if (x.poly.is_zero() || x.lo > x.hi) return false;
  if (x.lo == x.hi) return x.poly(x.lo) == 0;
  int n = roots_in_open(x.poly, x.lo, x.hi) + (x.poly(x.lo) == 0) + (x.poly(x.hi) == 0);
  return n == 1;
}

QPoly square_free_part(const QPoly& p) {
  if (p.degree() <= 0) return p;
  return quo(p, gcd(p, p.derivative()));
}

void bisect(Algebraic& x, const QPoly& q) {
  // The square-free part has the same single root in [lo, hi], and it is simple, so its sign
  // changes there: one evaluation per step instead of a Sturm count.
  Rational mid = (x.lo + x.hi) / 2;
  int s_lo = sign(q(x.lo)), s_mid = sign(q(mid));
  if (s_lo == 0) {
    x.hi = x.lo;
  } else if (s_mid == 0) {
    x.lo = x.hi = mid;
  } else if (s_lo != s_mid) {
    x.hi = mid;
  } else {
    x.lo = mid;
  }
}

int compare(Algebraic x, Algebraic y) {
  Rational lo = std::max(x.lo, y.lo), hi = std::min(x.hi, y.hi);
  if (lo <= hi) {
    QPoly g = gcd(x.poly, y.poly);
    if (g.degree() >= 1 && isolates_one_root(Algebraic{g, lo, hi})) {
      // A common root in the overlap is the root of both intervals.
      return 0;
    }
  }
  if (x.hi < y.lo) return -1;  // separated already: no square-free parts needed
  if (y.hi < x.lo) return 1;
  const QPoly qx = square_free_part(x.poly), qy = square_free_part(y.poly);
  for (int k = 0; k < 100000; ++k) {
    if (x.hi < y.lo) return -1;
    if (y.hi < x.lo) return 1;
    if (x.lo < x.hi) bisect(x, qx);
    if (y.lo < y.hi) bisect(y, qy);
  }
  throw std::runtime_error("compare: the roots did not separate");
}

QPoly in_lambda(const QPoly& P, const Rational& R) {
  QPoly Q = P - QPoly::constant(R);
  return Q.reversed(Q.degree());
}

int threshold_side(const QPoly& P, const Rational& R, const Rational& x) { return sign(P(1 / x) - R); }

int compare_thresholds(const QPoly& Pj, const Rational& Rj, const QPoly& Pb, const Rational& Rb, Rational lo, Rational hi) {
  // One evaluation per step bisects t_b's interval; two equal irrational thresholds never
  // separate, so after a fixed number of steps the roots of the polynomials in lambda are
  // compared exactly (each its polynomial's one positive root, both in [lo, hi]).
  for (int step = 0;; ++step) {
    const int j_lo = threshold_side(Pj, Rj, lo), j_hi = threshold_side(Pj, Rj, hi);
    const int b_lo = threshold_side(Pb, Rb, lo), b_hi = threshold_side(Pb, Rb, hi);  // b_lo >= 0 >= b_hi
    if (j_lo <= 0) return j_lo == 0 && b_lo == 0 ? 0 : -1;  // t_j <= lo <= t_b
    if (j_hi >= 0) return j_hi == 0 && b_hi == 0 ? 0 : 1;   // t_b <= hi <= t_j
    if (b_lo == 0) return 1;                                  // t_b = lo < t_j
    if (b_hi == 0) return -1;                                 // t_j < hi = t_b
    if (step == 256) return compare(Algebraic{in_lambda(Pj, Rj), lo, hi}, Algebraic{in_lambda(Pb, Rb), lo, hi});
    const Rational mid = (lo + hi) / 2;
    (threshold_side(Pb, Rb, mid) >= 0 ? lo : hi) = mid;
  }
}

std::pair<Rational, Rational> range_on_nonnegative(const QPoly& Q, const Rational& a, const Rational& b) {
  Rational lo = 0, hi = 0, pa = 1, pb = 1;
  for (const auto& c : Q.coefficients()) {
    if (c > 0) lo += c * pa, hi += c * pb;
    else lo += c * pb, hi += c * pa;
    pa *= a;
    pb *= b;
  }
  return {lo, hi};
}

}  // namespace pbound::check

