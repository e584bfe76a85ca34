// Outside the exact core: the products, solutions and kernels the producer needs (the checker
// uses only the rank, the Kalman matrix and the inverse, exact/linear_algebra.cpp).
#include <stdexcept>

#include "exact/linear_algebra.h"
#include "exact/matrix_algebra.h"

namespace pbound {

std::vector<std::size_t> pivot_columns(RationalMatrix M) { return row_reduce(M, 0); }

std::vector<Rational> solve(RationalMatrix M, std::vector<Rational> rhs) {
  const std::size_t n = M.size();
  if (rhs.size() != n) throw std::invalid_argument("solve: right-hand side of the wrong size");
  for (std::size_t i = 0; i < n; ++i) M[i].push_back(rhs[i]);
  if (row_reduce(M, 1).size() < n) throw std::domain_error("solve: singular matrix");
  std::vector<Rational> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = M[i][n] / M[i][i];
  return x;
}

RationalMatrix identity_matrix(int n) {
  RationalMatrix I(static_cast<std::size_t>(n), std::vector<Rational>(static_cast<std::size_t>(n)));
  for (int i = 0; i < n; ++i) I[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] = 1;
  return I;
}

RationalMatrix multiply(const RationalMatrix& A, const RationalMatrix& B) {
  const std::size_t inner = B.size(), cols = B.empty() ? 0 : B[0].size();
  RationalMatrix C(A.size(), std::vector<Rational>(cols));
  for (std::size_t i = 0; i < A.size(); ++i) {
    if (A[i].size() != inner) throw std::invalid_argument("multiply: sizes disagree");
    for (std::size_t k = 0; k < inner; ++k) {
      if (A[i][k] == 0) continue;
      for (std::size_t j = 0; j < cols; ++j) C[i][j] += A[i][k] * B[k][j];
    }
  }
  return C;
}

std::vector<Rational> multiply(const RationalMatrix& A, const std::vector<Rational>& x) {
  std::vector<Rational> y(A.size());
  for (std::size_t i = 0; i < A.size(); ++i) {
    if (A[i].size() != x.size()) throw std::invalid_argument("multiply: sizes disagree");
    for (std::size_t k = 0; k < x.size(); ++k) y[i] += A[i][k] * x[k];
  }
  return y;
}

RationalMatrix transpose(const RationalMatrix& A) {
  if (A.empty()) return {};
  RationalMatrix T(A[0].size(), std::vector<Rational>(A.size()));
  for (std::size_t i = 0; i < A.size(); ++i)
    for (std::size_t j = 0; j < A[i].size(); ++j) T[j][i] = A[i][j];
  return T;
}

std::vector<std::vector<Rational>> kernel_basis(RationalMatrix M, std::size_t cols) {
  for (const auto& row : M)
    if (row.size() != cols) throw std::invalid_argument("kernel_basis: rows of the wrong length");
  std::vector<std::size_t> piv = row_reduce(M, 0);
  std::vector<bool> is_pivot(cols, false);
  for (std::size_t c : piv) is_pivot[c] = true;
  std::vector<std::vector<Rational>> basis;
  for (std::size_t f = 0; f < cols; ++f) {
    if (is_pivot[f]) continue;
    std::vector<Rational> v(cols);
    v[f] = 1;
    for (std::size_t r = 0; r < piv.size(); ++r) v[piv[r]] = -M[r][f] / M[r][piv[r]];
    basis.push_back(v);
  }
  return basis;
}

}  // namespace pbound
