#include "check/dyadic_taylor.h"

#include <algorithm>
#include <stdexcept>

namespace pbound::check {

namespace {
const DInterval kZero = DInterval::point(Dyadic{});
bool is_zero(const DInterval& x) { return x.lo.m == 0 && x.hi.m == 0; }
bool contains_zero(const DInterval& x) { return x.lo.m <= 0 && x.hi.m >= 0; }
const Dyadic& larger(const Dyadic& a, const Dyadic& b) { return compare(a, b) >= 0 ? a : b; }
const Dyadic& smaller(const Dyadic& a, const Dyadic& b) { return compare(a, b) <= 0 ? a : b; }
Dyadic magnitude(const DInterval& x) { return larger(x.lo.m < 0 ? neg(x.lo) : x.lo, x.hi.m < 0 ? neg(x.hi) : x.hi); }
// x t over t in [-1, 1], and x t^2 (t^2 in [0, 1]): the products with the exact ends 0, +-1,
// written out (the same intervals as multiplying by [-1, 1] or [0, 1]).
DInterval times_unit(const DInterval& x) {
  const Dyadic m = magnitude(x);
  return {neg(m), m};
}
DInterval times_unit_square(const DInterval& x) { return {smaller(x.lo, Dyadic{}), larger(x.hi, Dyadic{})}; }
DInterval times_parity_range(const DInterval& x, int power) { return power % 2 == 0 ? times_unit_square(x) : times_unit(x); }

DTaylor widened(const DTaylor& x, int d) {
  DTaylor r = x;
  for (int i = x.dim; i < d; ++i) r.a[i] = kZero;
  for (int k = x.dim * (x.dim + 1) / 2; k < d * (d + 1) / 2; ++k) r.b[k] = kZero;
  r.dim = std::max(x.dim, d);
  return r;
}

DTaylor scaled(DTaylor x, const DInterval& k) {
  x.c = x.c * k;
  for (int i = 0; i < x.dim; ++i) x.a[i] = x.a[i] * k;
  for (int q = 0; q < x.dim * (x.dim + 1) / 2; ++q) x.b[q] = x.b[q] * k;
  x.rem = x.rem * k;
  return x;
}

DInterval linear_range(const DTaylor& x) {
  DInterval s = kZero;
  for (int i = 0; i < x.dim; ++i) s = s + times_unit(x.a[i]);
  return s;
}
DInterval quadratic_range(const DTaylor& x) {
  DInterval s = kZero;
  for (int j = 0; j < x.dim; ++j)
    for (int i = 0; i <= j; ++i) s = s + (i == j ? times_unit_square(x.b[DTaylor::quad(i, j)]) : times_unit(x.b[DTaylor::quad(i, j)]));
  return s;
}

DInterval square(const DInterval& x) {
  DInterval p = x * x;
  if (contains_zero(x)) return {Dyadic{}, p.hi};
  return p;
}

// num / den for den excluding 0, rounded outward (exact rational quotients of the ends).
DInterval divide(const DInterval& num, const DInterval& den) {
  Rational q[4] = {num.lo.exact() / den.lo.exact(), num.lo.exact() / den.hi.exact(), num.hi.exact() / den.lo.exact(),
                   num.hi.exact() / den.hi.exact()};
  Rational lo = *std::min_element(q, q + 4), hi = *std::max_element(q, q + 4);
  return {Dyadic::from(lo, Dir::Down), Dyadic::from(hi, Dir::Up)};
}

// The range of a t + q t^2 over t in [-1, 1], every a in a and q in q: the ends t = +-1, and
// the vertex value -a^2 / (4 q) when the vertex can be inside (|a| <= 2 |q| for some a, q);
// such vertex values lie between 0 and -q, which bounds them when q may vanish.
DInterval axis_range(const DInterval& a, const DInterval& q) {
  DInterval out = hull(q + a, q - a);
  const Dyadic amin = contains_zero(a) ? Dyadic{} : a.lo.m > 0 ? a.lo : neg(a.hi);  // the least |a|
  const Dyadic two_qmax = add(magnitude(q), magnitude(q), Dir::Up);
  if (compare(amin, two_qmax) > 0) return out;
  // [min(0, -q.hi), max(0, -q.lo)]
  DInterval v{q.hi.m > 0 ? neg(q.hi) : Dyadic{}, q.lo.m < 0 ? neg(q.lo) : Dyadic{}};
  if (!contains_zero(q)) {
    DInterval four_q = q * DInterval::point(Dyadic::from(std::int64_t{4}, Dir::Down));
    DInterval sharp, both = -divide(square(a), four_q);
    if (intersect(v, both, sharp)) v = sharp;
  }
  return hull(out, v);
}
}  // namespace

DTaylor DTaylor::constant(const DInterval& v) {
  DTaylor t;
  t.c = v;
  return t;
}

DTaylor DTaylor::variable(const Dyadic& center, const Dyadic& half, int index, int n) {
  if (n > kMaxDim || index < 0 || index >= n) throw std::invalid_argument("checker Taylor model: variable out of range");
  DTaylor t = constant(DInterval::point(center));
  t.dim = n;
  for (int i = 0; i < n; ++i) t.a[i] = kZero;
  for (int k = 0; k < n * (n + 1) / 2; ++k) t.b[k] = kZero;
  t.a[index] = DInterval::point(half);
  return t;
}

DTaylor DTaylor::univariate(int index, int n, const DInterval& h, const std::vector<DInterval>& q, int deg) {
  DTaylor t = variable(Dyadic{}, Dyadic{}, index, n);
  t.c = deg >= 0 ? q[0] : kZero;
  t.a[index] = deg >= 1 ? q[1] * h : kZero;
  DInterval hk = h * h;
  if (deg >= 2) t.b[quad(index, index)] = q[2] * hk;
  for (int k = 3; k <= deg; ++k) {
    hk = hk * h;
    t.rem = t.rem + times_parity_range(q[k] * hk, k);
  }
  return t;
}

bool DTaylor::is_constant() const { return dim == 0 && is_zero(rem); }

DTaylor operator+(const DTaylor& x, const DTaylor& y) {
  const int d = std::max(x.dim, y.dim);
  DTaylor r = widened(x, d), o = widened(y, d);
  r.c = r.c + o.c;
  for (int i = 0; i < d; ++i) r.a[i] = r.a[i] + o.a[i];
  for (int k = 0; k < d * (d + 1) / 2; ++k) r.b[k] = r.b[k] + o.b[k];
  r.rem = r.rem + o.rem;
  return r;
}

DTaylor operator-(const DTaylor& x) {
  DTaylor r = x;
  r.c = -x.c;
  for (int i = 0; i < x.dim; ++i) r.a[i] = -x.a[i];
  for (int k = 0; k < x.dim * (x.dim + 1) / 2; ++k) r.b[k] = -x.b[k];
  r.rem = -x.rem;
  return r;
}

DTaylor operator-(const DTaylor& x, const DTaylor& y) { return x + (-y); }

DTaylor operator*(const DTaylor& x, const DTaylor& y) {
  if (y.is_constant()) return scaled(x, y.c);
  if (x.is_constant()) return scaled(y, x.c);
  const int d = std::max(x.dim, y.dim);
  const DTaylor X = widened(x, d), Y = widened(y, d);
  const DInterval Lx = linear_range(X), Ly = linear_range(Y), Qx = quadratic_range(X), Qy = quadratic_range(Y);
  const DInterval Px = X.c + Lx + Qx, Py = Y.c + Ly + Qy;
  DTaylor r;
  r.dim = d;
  r.c = X.c * Y.c;
  for (int i = 0; i < d; ++i) r.a[i] = X.c * Y.a[i] + Y.c * X.a[i];
  for (int j = 0; j < d; ++j)
    for (int i = 0; i <= j; ++i) {
      const int k = DTaylor::quad(i, j);
      DInterval s = X.c * Y.b[k] + Y.c * X.b[k];
      s = s + (i == j ? X.a[i] * Y.a[i] : X.a[i] * Y.a[j] + X.a[j] * Y.a[i]);
      r.b[k] = s;
    }
  // Degree 3 and 4 (L Q' + Q L' + Q Q') and the remainders (P r' + r P' + r r').
  r.rem = Lx * Qy + Qx * Ly + Qx * Qy + Px * Y.rem + X.rem * Py + X.rem * Y.rem;
  return r;
}

DInterval range(const DTaylor& x) {
  std::array<Dyadic, DTaylor::kMaxDim> r{};
  const Dyadic half{std::int64_t{1} << 61, -62};  // 1/2, normalized
  for (int j = 1; j < x.dim; ++j)
    for (int i = 0; i < j; ++i) {
      const Dyadic h = mul(magnitude(x.b[DTaylor::quad(i, j)]), half, Dir::Up);
      r[i] = add(r[i], h, Dir::Up);
      r[j] = add(r[j], h, Dir::Up);
    }
  DInterval up = x.c + x.rem, down = x.c + x.rem;
  for (int i = 0; i < x.dim; ++i) {
    const DInterval& q = x.b[DTaylor::quad(i, i)];
    up = up + axis_range(x.a[i], q + DInterval::point(r[i]));
    down = down + axis_range(x.a[i], q - DInterval::point(r[i]));
  }
  return {down.lo, up.hi};
}

}  // namespace pbound::check
