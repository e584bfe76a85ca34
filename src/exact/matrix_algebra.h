#pragma once
// Exact linear algebra over the rationals that only the producer uses (matrix_algebra.cpp): one
// Gaussian elimination (exact/linear_algebra.h) serves the solution of a square system, the
// kernel and the range.
#include <vector>

#include "exact/linear_algebra.h"

namespace pbound {

// The solution x of M x = rhs. Precondition: M square; throws std::domain_error when M is singular.
std::vector<Rational> solve(RationalMatrix M, std::vector<Rational> rhs);

// Products and shapes. Preconditions: compatible sizes (rows of equal length).
RationalMatrix identity_matrix(int n);
RationalMatrix multiply(const RationalMatrix& A, const RationalMatrix& B);
std::vector<Rational> multiply(const RationalMatrix& A, const std::vector<Rational>& x);
RationalMatrix transpose(const RationalMatrix& A);  // of an r x c matrix with c >= 1

// A basis of {x : M x = 0} (M has `cols` columns, possibly no rows), one vector per free
// column of the reduced echelon form, with 1 at that column: for M = 0 it is the standard
// basis e_1..e_cols, so a trivial constraint gives the identity change of coordinates.
std::vector<std::vector<Rational>> kernel_basis(RationalMatrix M, std::size_t cols);

// The pivot columns of M's reduced echelon form: those columns of M are a basis of its range.
std::vector<std::size_t> pivot_columns(RationalMatrix M);

}  // namespace pbound
