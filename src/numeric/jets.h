#pragma once
// Taylor jets of the control signal along the closed loop (one implementation, any scalar).
//
// The closed loop x' = A x + b nu(x) is autonomous, so U^(j)(t) = (d/dt)^j nu(x(t)) is a
// function of the state x(t) alone. From x we build the Taylor series of x(t) at t = 0 by
//   x_0 = x,   x_{k+1} = (A x_k + b U_k) / (k + 1),
// where U_k is the k-th Taylor coefficient of nu(x(t)): nu is composed on truncated Taylor
// series (a saturation sigma with a series a(t) as sum_m sigma^(m)(a_0)/m! (a - a_0)^m, of
// which only m <= k reaches coefficient k, coefficient by coefficient; (1+|x|^2)^(-alpha)
// by the power-series recurrence g_0 k h_k = sum_{j=1..k} (c j - (k - j)) g_j h_{k-j} for
// h = g^c, c = -alpha, obtained from g h' = c g' h). Coefficient k of nu(x(t)) depends only on
// x_0..x_k, so order k + 1 of the state is available when it is needed.
// Then U^(j)(0) = j! U_j.
//
// Saturations are piecewise polynomial. A series is composed with the piece that holds its
// constant term. At a breakpoint both adjacent pieces have the same derivatives of orders
// 0..p (sigma is C^p, checked exactly by check_membership), so every Taylor coefficient up to
// order p is the same on either side: we take the left piece. Above order p the choice would
// matter, so the evaluator refuses orders above the loop's p for saturation laws.
// With the Interval scalar, the constant term is an interval that may meet several pieces:
// the Taylor coefficients sigma^(m)(a_0)/m! of each, with a_0 restricted to its domain, are
// joined (hull), so the enclosure is rigorous (at any time one piece applies, and its
// coefficients lie in the hull).
//
// Scalars (numeric/scalar_traits.h): double, Rational, Interval, Tangent, IntervalGrad, Traced
// (which records the operations: numeric/tape.h); instantiated in
// jets.cpp only.
#include <memory>
#include <vector>

#include "numeric/closed_loop.h"

namespace pbound {

template <class T>
class JetEvaluator {
 public:
  // Throws std::invalid_argument when order > loop.p for a saturation law.
  JetEvaluator(const ClosedLoop& loop, int order);
  ~JetEvaluator();
  JetEvaluator(JetEvaluator&&) noexcept;
  JetEvaluator& operator=(JetEvaluator&&) noexcept;

  int n() const;
  int order() const;
  // U[k], k = 0..order: Taylor coefficients of U(t) = nu(x(t)) for the solution with x(0) = x.
  void taylor(const T* x, T* U);
  // D[j] = U^(j)(0) = j! U_j, j = 0..order.
  void derivatives(const T* x, T* D);
  std::vector<T> derivatives(const std::vector<T>& x);
  // The same for the nested-saturation law when the saturation arguments at x are known:
  // w[i] is used as the constant term of level i's argument instead of k_i'x + a_{i-1}
  // sigma_{i-1}(...) recomputed from x. Both are the same number; with interval scalars the
  // given one is narrower (no recombination of wide intervals) and, seeded as a variable, has
  // the exact gradient. Precondition: w[i] is exactly the i-th argument at x (interval scalars:
  // exactly its range over a box of arguments, the pieces are then chosen by the box's interior,
  // numeric/saturation_jet.h).
  void derivatives_at_arguments(const T* x, const T* w, T* D);
  // nu(x) (the order-0 coefficient alone).
  T feedback(const T* x);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbound
