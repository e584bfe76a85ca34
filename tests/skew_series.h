#pragma once
// Independent reference for the skew-symmetric tests: the time derivatives U^(j)(0) of the
// closed loop x' = A x + b u, u = -beta b'x G^(-alpha), G = 1 + |x|^2, computed directly in x
// from the Taylor coefficients of the trajectory through x0 (no hemisphere coordinates):
//   x_{k+1} = (A x_k + b u_k) / (k + 1),  G_k = [k = 0] + sum_i sum_l x_{i,l} x_{i,k-l},
//   h = G^a (a = -alpha): k G_0 h_k = sum_{i=1..k} ((a + 1) i - k) G_i h_{k-i}  (from G h' = a G' h),
//   u_k = -beta sum_l (b'x_l) h_{k-l},   U^(j)(0) = j! u_j.
// Scalar is Rational (exact, needs h_0 = G_0^(-alpha) supplied exactly) or long double.
#include <vector>

#include "exact/rational.h"

namespace pbound::testing {

template <class Scalar>
std::vector<Scalar> feedback_derivatives(const std::vector<std::vector<Scalar>>& A, const std::vector<Scalar>& b,
                                         const Scalar& alpha, const Scalar& beta, const std::vector<Scalar>& x0,
                                         const Scalar& h0, int p) {
  const std::size_t n = b.size();
  std::vector<std::vector<Scalar>> x{x0};
  std::vector<Scalar> G, h, y, u;
  const Scalar a = -alpha;
  Scalar fact = Scalar(1);
  std::vector<Scalar> out;
  for (int k = 0; k <= p; ++k) {
    Scalar g = Scalar(k == 0 ? 1 : 0);
    for (std::size_t i = 0; i < n; ++i)
      for (int l = 0; l <= k; ++l) g += x[l][i] * x[k - l][i];
    G.push_back(g);
    if (k == 0) {
      h.push_back(h0);
    } else {
      Scalar s = Scalar(0);
      for (int i = 1; i <= k; ++i) s += ((a + Scalar(1)) * Scalar(i) - Scalar(k)) * G[i] * h[k - i];
      h.push_back(s / (Scalar(k) * G[0]));
    }
    Scalar yk = Scalar(0);
    for (std::size_t i = 0; i < n; ++i) yk += b[i] * x[k][i];
    y.push_back(yk);
    Scalar uk = Scalar(0);
    for (int l = 0; l <= k; ++l) uk += y[l] * h[k - l];
    uk = -beta * uk;
    u.push_back(uk);
    if (k > 0) fact *= Scalar(k);
    out.push_back(fact * uk);
    std::vector<Scalar> next(n, Scalar(0));
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t c = 0; c < n; ++c) next[i] += A[i][c] * x[k][c];
      next[i] = (next[i] + b[i] * uk) / Scalar(k + 1);
    }
    x.push_back(next);
  }
  return out;
}

}  // namespace pbound::testing
