#include "exact/linear_algebra.h"

#include <stdexcept>

namespace pbound {

namespace {
// Row-reduces the augmented matrix M (rows x cols, the last `aug` columns are carried along) to
// reduced echelon form over its first cols - aug columns; returns the pivot columns.
std::vector<std::size_t> row_reduce(RationalMatrix& M, std::size_t aug) {
  const std::size_t rows = M.size(), cols = rows ? M[0].size() : 0;
  std::vector<std::size_t> pivots;
  std::size_t r = 0;
  for (std::size_t c = 0; c + aug < cols && r < rows; ++c) {
    std::size_t piv = r;
    while (piv < rows && M[piv][c] == 0) ++piv;
    if (piv == rows) continue;
    std::swap(M[piv], M[r]);
    for (std::size_t i = 0; i < rows; ++i) {
      if (i == r || M[i][c] == 0) continue;
      Rational f = M[i][c] / M[r][c];
      for (std::size_t k = c; k < cols; ++k) M[i][k] -= f * M[r][k];
    }
    pivots.push_back(c);
    ++r;
  }
  return pivots;
}
}  // namespace

int rank(RationalMatrix M) { return static_cast<int>(row_reduce(M, 0).size()); }

std::vector<Rational> solve(RationalMatrix M, std::vector<Rational> rhs) {
  const std::size_t n = M.size();
  if (rhs.size() != n) throw std::invalid_argument("solve: right-hand side of the wrong size");
  for (std::size_t i = 0; i < n; ++i) M[i].push_back(rhs[i]);
  if (row_reduce(M, 1).size() < n) throw std::domain_error("solve: singular matrix");
  std::vector<Rational> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = M[i][n] / M[i][i];
  return x;
}

RationalMatrix kalman_matrix(const RationalMatrix& A, const std::vector<Rational>& b) {
  const std::size_t n = b.size();
  RationalMatrix K(n, std::vector<Rational>(n));
  std::vector<Rational> v = b;
  for (std::size_t col = 0; col < n; ++col) {
    for (std::size_t i = 0; i < n; ++i) K[i][col] = v[i];
    std::vector<Rational> next(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < n; ++k) next[i] += A[i][k] * v[k];
    v = next;
  }
  return K;
}

}  // namespace pbound
