#pragma once
// Small exact linear algebra over the rationals: one Gaussian elimination serves the rank and
// the solution of a square system. The row reduction, rank, Kalman matrix and inverse are in the
// exact core (linear_algebra.cpp); the rest, which only the producer uses, in matrix_algebra.cpp.
#include <vector>

#include "exact/rational.h"

namespace pbound {

using RationalMatrix = std::vector<std::vector<Rational>>;

// Row-reduces M in place to reduced echelon form over its first cols - aug columns (the last
// `aug` columns are carried along); returns the pivot columns.
std::vector<std::size_t> row_reduce(RationalMatrix& M, std::size_t aug);
// Rank of M (exact row reduction). Precondition: every row has the same length.
int rank(RationalMatrix M);

// The solution x of M x = rhs. Precondition: M square; throws std::domain_error when M is singular.
std::vector<Rational> solve(RationalMatrix M, std::vector<Rational> rhs);

// [b, Ab, ..., A^{n-1} b] (columns). Precondition: A is n x n and b has n entries.
RationalMatrix kalman_matrix(const RationalMatrix& A, const std::vector<Rational>& b);

// Products and shapes. Preconditions: compatible sizes (rows of equal length).
RationalMatrix identity_matrix(int n);
RationalMatrix multiply(const RationalMatrix& A, const RationalMatrix& B);
std::vector<Rational> multiply(const RationalMatrix& A, const std::vector<Rational>& x);
RationalMatrix transpose(const RationalMatrix& A);  // of an r x c matrix with c >= 1

// The inverse of a square matrix; throws std::domain_error when it is singular.
RationalMatrix inverse(const RationalMatrix& A);

// A basis of {x : M x = 0} (M has `cols` columns, possibly no rows), one vector per free
// column of the reduced echelon form, with 1 at that column: for M = 0 it is the standard
// basis e_1..e_cols, so a trivial constraint gives the identity change of coordinates.
std::vector<std::vector<Rational>> kernel_basis(RationalMatrix M, std::size_t cols);

// The pivot columns of M's reduced echelon form: those columns of M are a basis of its range.
std::vector<std::size_t> pivot_columns(RationalMatrix M);

}  // namespace pbound
