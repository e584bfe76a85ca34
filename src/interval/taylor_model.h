#pragma once
// A second-order Taylor model over a box: a quadratic polynomial in normalized variables
// t_i in [-1, 1] with interval coefficients, plus an interval remainder. It stands for every
// function f on the box with f(t) - P(t) in the remainder for all t (rigorous: coefficient
// arithmetic is outward rounded, and every term of degree > 2 that a product creates is
// bounded over [-1, 1]^n and moved into the remainder).
//
// Over a box of half-widths h the remainder of a smooth composition shrinks like h^3, and the
// dependency between the operands of each operation is carried by the polynomial instead of
// being lost as in interval arithmetic: on nested saturations over boxes of medium width this
// is much tighter than the first-order mean-value form (docs/tight-bounds.md).
//
// Only +, -, * and division by a constant are defined: the nested-saturation jets need no more.
#include <array>
#include <stdexcept>

#include "interval/interval.h"
#include "interval/widened_rounding.h"

namespace pbound {

struct TaylorModel2 {
  static constexpr int kMaxDim = 8;
  static constexpr int kQuad = kMaxDim * (kMaxDim + 1) / 2;
  Interval c;                           // constant term
  std::array<Interval, kMaxDim> a{};    // linear terms a_i t_i
  std::array<Interval, kQuad> b{};      // quadratic terms b_ij t_i t_j, i <= j, packed by quad(i, j)
  Interval rem;                         // remainder: f - P lies in it over the box
  int dim = 0;                          // variables in use (0: a constant)

  TaylorModel2() = default;
  TaylorModel2(double x) : c(x) {}            // NOLINT: constants
  TaylorModel2(const Interval& x) : c(x) {}   // NOLINT: an interval constant
  // center + half * t_index (half >= 0): covers [center - half, center + half].
  static TaylorModel2 variable(double center, double half, int index, int n) {
    if (n > kMaxDim || index < 0 || index >= n) throw std::invalid_argument("TaylorModel2: variable index out of range");
    TaylorModel2 m(center);
    m.dim = n;
    m.a[index] = Interval(half);
    return m;
  }
  // sum_m q[m] (h t_index)^m, m = 0..deg, as a model: the terms of degree <= 2 exactly, the
  // others bounded in the remainder by |q_m| h^m over t in [-1, 1] (t^m in [0, 1] for even m).
  static TaylorModel2 univariate(int index, int n, const Interval& h, const Interval* q, int deg);
  // The index of the only variable of a model c + a_i t_i (point c, nothing else), or -1.
  int coordinate_index() const;
  static int quad(int i, int j) { return j * (j + 1) / 2 + i; }  // i <= j
  // Variables and quadratic terms in use (clamped: variable() refuses more than kMaxDim, and
  // saying so here lets the compiler see the loops' bounds).
  int n() const { return dim < 0 ? 0 : dim > kMaxDim ? kMaxDim : dim; }
  int nq() const { return n() * (n() + 1) / 2; }

  // Ranges over [-1, 1]^n of the linear and quadratic parts, and of the whole model.
  Interval linear_range() const {  // sum_i a_i [-1, 1] = [-s, s], s = sum_i |a_i| rounded up
    double m = 0;
    for (int i = 0; i < n(); ++i) m = WidenedRounding::succ(m + magnitude(a[i]));
    return Interval(-m, m);
  }
  Interval quadratic_range() const {  // sum_i b_ii [0, 1] + sum_(i<j) b_ij [-1, 1]
    double lo = 0, hi = 0;
    for (int j = 0; j < n(); ++j)
      for (int i = 0; i <= j; ++i) {
        const Interval& x = b[quad(i, j)];
        const double m = i == j ? 0.0 : magnitude(x);
        lo = WidenedRounding::pred(lo + (i == j ? std::min(0.0, x.lo()) : -m));
        hi = WidenedRounding::succ(hi + (i == j ? std::max(0.0, x.hi()) : m));
      }
    return Interval(lo, hi);
  }
  static double magnitude(const Interval& x) { return std::max(std::fabs(x.lo()), std::fabs(x.hi())); }
  // The model's range over the box. Each cross term is bounded by the squares it multiplies,
  // -|b_ij| (t_i^2 + t_j^2) / 2 <= b_ij t_i t_j <= |b_ij| (t_i^2 + t_j^2) / 2, which leaves one
  // quadratic a_i t + q_i t^2 per coordinate, bounded exactly (its ends and its vertex): for
  // the upper end q_i = b_ii + r_i, for the lower b_ii - r_i, r_i = sum_(j != i) |b_ij| / 2.
  // Never wider than bounding each cross term by |b_ij| (since t_i^2 <= 1), and tight near a
  // maximizer where the quadratic part is diagonally dominant.
  Interval range() const {
    std::array<Interval, kMaxDim> r{};
    for (int j = 1; j < n(); ++j)
      for (int i = 0; i < j; ++i) {
        const Interval& x = b[quad(i, j)];
        const Interval half = Interval(0.5) * Interval(0.0, std::max(std::fabs(x.lo()), std::fabs(x.hi())));
        r[i] += half;
        r[j] += half;
      }
    Interval up = c + rem, down = c + rem;
    for (int i = 0; i < n(); ++i) {
      const Interval& q = b[quad(i, i)];
      up += axis_range(a[i], q + Interval(r[i].hi()));
      down += axis_range(a[i], q - Interval(r[i].hi()));
    }
    return Interval(down.lo(), up.hi());
  }
  // Range of a t + q t^2 over t in [-1, 1] for every a in the interval a and q in q: the
  // ends t = +-1, and the vertex value -a^2 / (4 q) when the vertex t = -a / (2 q) can be
  // inside, i.e. |a| <= 2 |q| for some a, q; those vertex values also satisfy
  // |-a^2 / (4 q)| <= |q| with the sign of -q, which bounds them when q may vanish.
  static Interval axis_range(const Interval& a, const Interval& q) {
    Interval out = hull(q + a, q - a);
    const double amin = a.contains_zero() ? 0.0 : std::min(std::fabs(a.lo()), std::fabs(a.hi()));
    const double qmax = std::max(std::fabs(q.lo()), std::fabs(q.hi()));
    // (A relative margin: where rounding makes the test close, the vertex is kept, so that a
    // checker deciding it with other rounding never keeps a vertex that this one dropped.)
    if (!(amin <= 2 * qmax * (1 + 0x1p-40))) return out;  // no vertex inside for any coefficients
    Interval v(std::min(0.0, -q.hi()), std::max(0.0, -q.lo()));
    if (!q.contains_zero()) {
      Interval sharp;
      if (intersect(v, -(square(a) / (Interval(4.0) * q)), sharp)) v = sharp;
    }
    return hull(out, v);
  }
  static Interval square(const Interval& x) {
    if (x.contains_zero()) return Interval(0.0, (x * x).hi());
    return x * x;
  }

  TaylorModel2& operator+=(const TaylorModel2& o) {
    c += o.c;
    widen(o.dim);
    for (int i = 0; i < o.n(); ++i) a[i] += o.a[i];
    for (int k = 0; k < o.nq(); ++k) b[k] += o.b[k];
    rem += o.rem;
    return *this;
  }
  TaylorModel2& operator-=(const TaylorModel2& o) {
    c -= o.c;
    widen(o.dim);
    for (int i = 0; i < o.n(); ++i) a[i] -= o.a[i];
    for (int k = 0; k < o.nq(); ++k) b[k] -= o.b[k];
    rem -= o.rem;
    return *this;
  }
  TaylorModel2& operator*=(const TaylorModel2& o);
  // Division by a constant model only (the jets divide by k + 1).
  TaylorModel2& operator/=(const TaylorModel2& o);

 private:
  void widen(int d) {
    d = std::min(d, kMaxDim);
    for (int i = n(); i < d; ++i) a[i] = Interval(0.0);
    for (int k = nq(); k < d * (d + 1) / 2; ++k) b[k] = Interval(0.0);
    if (d > dim) dim = d;
  }
};

inline TaylorModel2& TaylorModel2::operator*=(const TaylorModel2& o) {
  // A constant factor (no variables, no remainder) scales every coefficient.
  auto constant = [](const TaylorModel2& m) { return m.dim == 0 && m.rem.lo() == 0 && m.rem.hi() == 0; };
  if (constant(o) || constant(*this)) {
    const Interval k = constant(o) ? o.c : c;
    if (!constant(o)) *this = o;
    c *= k;
    for (int i = 0; i < n(); ++i) a[i] *= k;
    for (int q = 0; q < nq(); ++q) b[q] *= k;
    rem *= k;
    return *this;
  }
  if (n() != o.n()) {  // a model of fewer variables: widen both to the same (rare)
    TaylorModel2 y = o;
    y.widen(n());
    widen(y.n());
    return *this *= y;
  }
  // In place (o may be *this): the quadratic terms read the old linear ones, so they go first.
  const int d = n();
  const Interval Lx = linear_range(), Ly = o.linear_range(), Qx = quadratic_range(), Qy = o.quadratic_range();
  const Interval Px = c + Lx + Qx, Py = o.c + Ly + Qy;
  // Degree 3 and 4: L Q' + Q L' + Q Q'; and the remainders: P r' + r P' + r r'.
  const Interval new_rem = Lx * Qy + Qx * Ly + Qx * Qy + Px * o.rem + rem * Py + rem * o.rem;
  for (int j = 0; j < d; ++j)
    for (int i = 0; i <= j; ++i) {
      const int k = quad(i, j);
      Interval s = c * o.b[k] + o.c * b[k];
      s += i == j ? a[i] * o.a[i] : a[i] * o.a[j] + a[j] * o.a[i];
      b[k] = s;
    }
  for (int i = 0; i < d; ++i) a[i] = c * o.a[i] + o.c * a[i];
  c = c * o.c;
  rem = new_rem;
  return *this;
}

inline TaylorModel2& TaylorModel2::operator/=(const TaylorModel2& o) {
  bool constant = o.rem.lo() == 0 && o.rem.hi() == 0;
  for (int i = 0; i < o.n() && constant; ++i) constant = o.a[i].lo() == 0 && o.a[i].hi() == 0;
  for (int k = 0; k < o.nq() && constant; ++k) constant = o.b[k].lo() == 0 && o.b[k].hi() == 0;
  if (!constant) throw std::logic_error("TaylorModel2: division by a non-constant model");
  const Interval inv = Interval(1.0) / o.c;
  c *= inv;
  for (int i = 0; i < n(); ++i) a[i] *= inv;
  for (int k = 0; k < nq(); ++k) b[k] *= inv;
  rem *= inv;
  return *this;
}

inline TaylorModel2 TaylorModel2::univariate(int index, int n, const Interval& h, const Interval* q, int deg) {
  TaylorModel2 m = variable(0.0, 0.0, index, n);
  m.c = deg >= 0 ? q[0] : Interval(0.0);
  m.a[index] = deg >= 1 ? q[1] * h : Interval(0.0);
  Interval hk = h * h;
  if (deg >= 2) m.b[quad(index, index)] = q[2] * hk;
  for (int k = 3; k <= deg; ++k) {
    hk *= h;
    m.rem += q[k] * hk * (k % 2 == 0 ? Interval(0, 1) : Interval(-1, 1));
  }
  return m;
}

inline int TaylorModel2::coordinate_index() const {
  if (c.lo() != c.hi() || rem.lo() != 0 || rem.hi() != 0) return -1;
  int found = -1;
  for (int i = 0; i < n(); ++i)
    if (a[i].lo() != 0 || a[i].hi() != 0) {
      if (found >= 0 || a[i].lo() != a[i].hi()) return -1;
      found = i;
    }
  for (int k = 0; k < nq(); ++k)
    if (b[k].lo() != 0 || b[k].hi() != 0) return -1;
  return found;
}

inline TaylorModel2 operator+(TaylorModel2 x, const TaylorModel2& y) { return x += y; }
inline TaylorModel2 operator-(TaylorModel2 x, const TaylorModel2& y) { return x -= y; }
inline TaylorModel2 operator*(TaylorModel2 x, const TaylorModel2& y) { return x *= y; }
inline TaylorModel2 operator/(TaylorModel2 x, const TaylorModel2& y) { return x /= y; }
inline TaylorModel2 operator-(const TaylorModel2& x) { return TaylorModel2(0.0) - x; }

}  // namespace pbound
