#pragma once
// Polynomials and square rational matrices: the characteristic polynomial and p(A), exactly.
#include "exact/linear_algebra.h"
#include "exact/poly.h"

namespace pbound {

// det(s I - A), monic of degree n (Faddeev-LeVerrier recursion, exact over Q).
// Precondition: A is n x n, n >= 1.
QPoly characteristic_polynomial(const RationalMatrix& A);

// p(A) = sum_k p_k A^k (Horner). Precondition: A square.
RationalMatrix evaluate_at(const QPoly& p, const RationalMatrix& A);

}  // namespace pbound
