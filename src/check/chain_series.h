#pragma once
// The checker's jets of U^(j) for the nested-saturation chain at a point or box of saturation
// arguments w (internal to check/chain_jets.cpp and check/chain_leaf.cpp), on any of its
// scalars: exact rationals, dyadic intervals with gradients (DG), dyadic Taylor models.
//
// The loop runs in r = K x (r' = K A K^{-1} r + K b u), with r_i = w_i - a_{i-1} sigma_{i-1}(w_{i-1}).
// The constant term of level i's argument is w_i itself (not r_i + a_{i-1} sigma_{i-1}(w_{i-1})
// recombined: the same number, without the interval dependency). sigma_i composed with a series
// g(t) = w_i + (g - w_i) is sum_m d_m (g - w_i)^m with d_m = sigma_i^(m)(w_i) / m!; the powers of
// g - w_i, which has no constant term, reach coefficient k only for m <= k.
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "check/chain_jets.h"
#include "check/dyadic_taylor.h"

namespace pbound::check {

// A dyadic interval with a gradient (forward mode) of at most 8 components.
struct DG {
  DInterval v;
  std::array<DInterval, 8> g{};
  int dim = 0;
};
DG operator+(const DG& a, const DG& b);
DG operator-(const DG& a);
DG operator-(const DG& a, const DG& b);
DG operator*(const DG& a, const DG& b);
DG hull(const DG& a, const DG& b);
// The box's coordinates as variables (gradient e_i).
std::vector<DG> variables(const std::vector<DInterval>& box);

// A constant given exactly and as a dyadic enclosure (each scalar takes what it uses).
template <class S>
S konst(const Rational& q, const DInterval& d);
template <>
inline DG konst<DG>(const Rational&, const DInterval& d) {
  DG r;
  r.v = d;
  return r;
}
template <>
inline Rational konst<Rational>(const Rational& q, const DInterval&) {
  return q;
}
template <>
inline DTaylor konst<DTaylor>(const Rational&, const DInterval& d) {
  return DTaylor::constant(d);
}
template <class S>
S konst(const Rational& q) {
  return konst<S>(q, DInterval::from(q));
}

// 0 and 1 as S, made once (no rational conversion per use).
template <class S>
const S& zero() {
  static const S z = konst<S>(Rational(0));
  return z;
}
template <class S>
const S& one() {
  static const S z = konst<S>(Rational(1));
  return z;
}

// d[m] = sigma^(m)(w) / m!, m < count, for the saturation of one level at its argument w.
template <class S>
using SigmaTaylor = std::function<std::vector<S>(int level, const S& w, int count)>;

// sigma's Taylor coefficients at an exact point: the piece holding w (the left one at a
// breakpoint, where the C^p pieces agree up to order p), shifted to w exactly.
std::vector<Rational> taylor_exact(const std::vector<CheckPiece>& pieces, const Rational& w, int count);
// At a coordinate of a box (DG: its range is exactly [lo, hi]): every piece meeting (lo, hi)
// (or holding the point when lo = hi), each expanded at the midpoint m of its part of the range
// and taken at w restricted to that part; joined. Exact on the closed box: at a breakpoint the
// pieces agree to order p, and jets of orders <= p read no more.
std::vector<DG> taylor_interval(const std::vector<CheckPiece>& pieces, const DG& w, int count);
// At the Taylor model center + half s_index (s in [-1, 1]) of a coordinate that stays in the
// given piece: the coefficients expanded at the center, as univariate models.
std::vector<DTaylor> taylor_model(const CheckPiece& piece, int index, int n, const Dyadic& center, const Dyadic& half, int count);

// U^(j) at w, in the coordinates r = K x; r receives r(w).
template <class S>
S chain_jet(const CheckChain& c, int j, const std::vector<S>& w, const SigmaTaylor<S>& sigma_at, std::vector<S>& r) {
  const int n = c.n, len = j + 1;
  std::vector<std::vector<S>> d(n);
  for (int i = 0; i < n; ++i) d[i] = sigma_at(i, w[i], len);
  r.assign(n, zero<S>());
  for (int i = 0; i < n; ++i) {
    r[i] = w[i];
    if (i > 0) r[i] = r[i] - konst<S>(c.a[i - 1], c.a_d[i - 1]) * d[i - 1][0];
  }
  std::vector<std::vector<S>> X(len, std::vector<S>(n, zero<S>()));
  X[0] = r;
  // Per level: its argument's coefficients, and those of the powers of its non-constant part
  // (pw[i][m][t] = [(g - w_i)^m]_t).
  std::vector<std::vector<S>> g(n, std::vector<S>(len, zero<S>()));
  std::vector<std::vector<std::vector<S>>> pw(n, std::vector<std::vector<S>>(len, std::vector<S>(len, zero<S>())));
  S U = zero<S>();
  for (int k = 0; k <= j; ++k) {
    S inner = zero<S>();
    for (int i = 0; i < n; ++i) {
      S s = d[i][0];
      if (k == 0) {
        g[i][0] = w[i];
      } else {
        g[i][k] = X[k][i] + inner;
        pw[i][1][k] = g[i][k];
        s = d[i][1] * g[i][k];
        for (int m = 2; m <= k; ++m) {
          S t = g[i][1] * pw[i][m - 1][k - 1];
          for (int l = 2; l <= k - m + 1; ++l) t = t + g[i][l] * pw[i][m - 1][k - l];
          pw[i][m][k] = t;
          s = s + d[i][m] * t;
        }
      }
      inner = konst<S>(c.a[i], c.a_d[i]) * s;
    }
    U = -inner;
    if (k == j) break;
    S inv = konst<S>(Rational(1, k + 1));
    for (int i = 0; i < n; ++i) {
      S acc = konst<S>(c.br[i], c.br_d[i]) * U;
      for (int col = 0; col < n; ++col)
        if (c.Ar[i][col] != 0) acc = acc + konst<S>(c.Ar[i][col], c.Ar_d[i][col]) * X[k][col];
      X[k + 1][i] = acc * inv;
    }
  }
  Rational fact = 1;
  for (int t = 2; t <= j; ++t) fact *= t;
  return konst<S>(fact) * U;
}

}  // namespace pbound::check
