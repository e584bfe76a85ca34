#pragma once
// An interval value with an interval gradient: forward-mode differentiation on rigorous
// intervals (interval/interval.h, outward rounding). Running the jets on IntervalGrad over a box
// of saturation arguments, each argument seeded with its unit vector, encloses both F_j and
// its gradient over the whole box; the mean-value form F(c) + grad F(box) . (box - c) then
// encloses F_j with an overestimation that shrinks like the square of the box width
// (optimize/tight_chain.h), which plain interval evaluation cannot do.
//
// Piecewise functions (saturations) are handled by SaturationJet: every piece that the value
// range meets contributes its value and gradient, and the results are joined (hull). F_j is
// continuous and piecewise C^1 in the arguments (sigma is C^p and j <= p), so the hull of the
// pieces' gradients contains every gradient met along a segment, which is what the mean-value
// inequality needs.
#include <algorithm>
#include <array>
#include <stdexcept>

#include "interval/interval.h"

namespace pbound {

struct IntervalGrad {
  static constexpr int kMaxDim = 8;
  Interval v;
  std::array<Interval, kMaxDim> g{};
  int dim = 0;  // number of gradient components in use (0: a constant)

  IntervalGrad() = default;
  IntervalGrad(double x) : v(x) {}  // NOLINT: constants have zero gradient
  IntervalGrad(const Interval& x) : v(x) {}  // NOLINT
  // The variable number `index` of `n` with range `range` (gradient e_index).
  static IntervalGrad variable(const Interval& range, int index, int n) {
    if (n > kMaxDim || index < 0 || index >= n) throw std::invalid_argument("IntervalGrad: variable index out of range");
    IntervalGrad t(range);
    t.dim = n;
    t.g[index] = Interval(1.0);
    return t;
  }

  IntervalGrad& operator+=(const IntervalGrad& o) {
    v += o.v;
    widen(o.dim);
    for (int i = 0; i < dim && i < o.dim; ++i) g[i] += o.g[i];
    return *this;
  }
  IntervalGrad& operator-=(const IntervalGrad& o) {
    v -= o.v;
    widen(o.dim);
    for (int i = 0; i < dim && i < o.dim; ++i) g[i] -= o.g[i];
    return *this;
  }
  IntervalGrad& operator*=(const IntervalGrad& o) {
    int d = joint(dim, o.dim);
    for (int i = 0; i < d; ++i) {
      Interval gi(0.0);
      if (i < dim) gi = g[i] * o.v;
      if (i < o.dim) gi += v * o.g[i];
      g[i] = gi;
    }
    dim = d;
    v *= o.v;
    return *this;
  }
  // (a/b)' = (a' - (a/b) b') / b.
  IntervalGrad& operator/=(const IntervalGrad& o) {
    Interval q = v / o.v;
    int d = joint(dim, o.dim);
    for (int i = 0; i < d; ++i) {
      Interval gi = i < dim ? g[i] : Interval(0.0);
      if (i < o.dim) gi -= q * o.g[i];
      g[i] = gi / o.v;
    }
    dim = d;
    v = q;
    return *this;
  }

  // The number of components of a result of operands with a and b (never above kMaxDim:
  // variable() refuses more, and saying so here lets the compiler see the loops' bounds).
  static int joint(int a, int b) { return std::min(std::max(a, b), kMaxDim); }

 private:
  void widen(int d) {
    d = std::min(d, kMaxDim);
    for (int i = std::max(dim, 0); i < d; ++i) g[i] = Interval(0.0);
    if (d > dim) dim = d;
  }
};

inline IntervalGrad operator+(IntervalGrad a, const IntervalGrad& b) { return a += b; }
inline IntervalGrad operator-(IntervalGrad a, const IntervalGrad& b) { return a -= b; }
inline IntervalGrad operator*(IntervalGrad a, const IntervalGrad& b) { return a *= b; }
inline IntervalGrad operator/(IntervalGrad a, const IntervalGrad& b) { return a /= b; }
inline IntervalGrad operator-(const IntervalGrad& a) {
  IntervalGrad r = a;
  r.v = -a.v;
  for (int i = 0; i < IntervalGrad::joint(a.dim, 0); ++i) r.g[i] = -a.g[i];
  return r;
}
// Joins value and gradient ranges (pieces of a piecewise function).
inline IntervalGrad hull(const IntervalGrad& a, const IntervalGrad& b) {
  IntervalGrad r = a;
  r.v = hull(a.v, b.v);
  int d = IntervalGrad::joint(a.dim, b.dim);
  for (int i = 0; i < d; ++i)
    r.g[i] = hull(i < a.dim ? a.g[i] : Interval(0.0), i < b.dim ? b.g[i] : Interval(0.0));
  r.dim = d;
  return r;
}

}  // namespace pbound
