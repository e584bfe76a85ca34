#pragma once
// Small exact linear algebra over the rationals, what the checker uses: the row reduction, the
// rank, the Kalman matrix and the inverse (linear_algebra.cpp). What only the producer uses is
// in exact/matrix_algebra.h.
#include <vector>

#include "exact/rational.h"

namespace pbound {

using RationalMatrix = std::vector<std::vector<Rational>>;

// Row-reduces M in place to reduced echelon form over its first cols - aug columns (the last
// `aug` columns are carried along); returns the pivot columns.
std::vector<std::size_t> row_reduce(RationalMatrix& M, std::size_t aug);
// Rank of M (exact row reduction). Precondition: every row has the same length.
int rank(RationalMatrix M);

// [b, Ab, ..., A^{n-1} b] (columns). Precondition: A is n x n and b has n entries.
RationalMatrix kalman_matrix(const RationalMatrix& A, const std::vector<Rational>& b);

// The inverse of a square matrix; throws std::domain_error when it is singular.
RationalMatrix inverse(const RationalMatrix& A);

}  // namespace pbound
