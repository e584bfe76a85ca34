#pragma once
// The checker's own second-order Taylor models on its dyadic intervals (check/dyadic_interval.h),
// written from docs/tight-bounds.md without the producer's code: a quadratic polynomial in
// normalized variables t_i in [-1, 1] with interval coefficients, plus an interval remainder,
// standing for every function f on the box with f(t) - P(t) in the remainder for all t.
// Products keep the terms of degree <= 2 and bound the rest over [-1, 1]^n into the remainder.
#include <array>
#include <vector>

#include "check/dyadic_interval.h"

namespace pbound::check {

struct DTaylor {
  static constexpr int kMaxDim = 8;
  DInterval c;
  std::array<DInterval, kMaxDim> a{};
  std::array<DInterval, kMaxDim*(kMaxDim + 1) / 2> b{};  // b_ij, i <= j, at j (j + 1) / 2 + i
  DInterval rem;
  int dim = 0;

  static DTaylor constant(const DInterval& v);
  // center + half t_index, half >= 0.
  static DTaylor variable(const Dyadic& center, const Dyadic& half, int index, int n);
  // sum_m q[m] (h t_index)^m, m = 0..deg: the terms of degree <= 2 exactly, the others bounded
  // in the remainder by q_m h^m over t in [-1, 1] (t^m in [0, 1] for even m).
  static DTaylor univariate(int index, int n, const DInterval& h, const std::vector<DInterval>& q, int deg);
  static int quad(int i, int j) { return j * (j + 1) / 2 + i; }
  bool is_constant() const;  // no variables and no remainder
};

DTaylor operator+(const DTaylor& x, const DTaylor& y);
DTaylor operator-(const DTaylor& x);
DTaylor operator-(const DTaylor& x, const DTaylor& y);
DTaylor operator*(const DTaylor& x, const DTaylor& y);

// Contains f over the box: each cross term bounded by |b_ij| (t_i^2 + t_j^2) / 2 from above
// and by its negative from below, leaving one quadratic per coordinate, bounded by its ends and
// its vertex (exact rational division, rounded outward).
DInterval range(const DTaylor& x);

}  // namespace pbound::check
