#pragma once
// Small exact linear algebra over the rationals: one Gaussian elimination serves the rank and
// the solution of a square system.
#include <vector>

#include "exact/rational.h"

namespace pbound {

using RationalMatrix = std::vector<std::vector<Rational>>;

// Rank of M (exact row reduction). Precondition: every row has the same length.
int rank(RationalMatrix M);

// The solution x of M x = rhs. Precondition: M square; throws std::domain_error when M is singular.
std::vector<Rational> solve(RationalMatrix M, std::vector<Rational> rhs);

// [b, Ab, ..., A^{n-1} b] (columns). Precondition: A is n x n and b has n entries.
RationalMatrix kalman_matrix(const RationalMatrix& A, const std::vector<Rational>& b);

}  // namespace pbound
