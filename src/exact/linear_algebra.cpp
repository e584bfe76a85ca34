// The exact core's linear algebra: the row reduction, the rank, the Kalman matrix and the
// inverse, which the checker uses; products, solutions and kernels are in matrix_algebra.cpp.
#include "exact/linear_algebra.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace pbound {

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

RationalMatrix inverse(const RationalMatrix& A) {
  const std::size_t n = A.size();
  RationalMatrix M = A;
  for (std::size_t i = 0; i < n; ++i) {
    if (M[i].size() != n) throw std::invalid_argument("inverse: matrix is not square");
    for (std::size_t j = 0; j < n; ++j) M[i].push_back(Rational(i == j ? 1 : 0));
  }
  if (row_reduce(M, n).size() < n) throw std::domain_error("inverse: singular matrix");
  RationalMatrix X(n, std::vector<Rational>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) X[i][j] = M[i][n + j] / M[i][i];
  return X;
}

namespace {
// Rank of M modulo the prime m (< 2^31), or -1 when a denominator is divisible by m. The rank
// over Q is at least this (a minor that is nonzero mod m is nonzero), so a full rank modulo m
// proves full rank without the exact elimination, whose entries grow to thousands of bits for
// a dense 32 x 32 Kalman matrix (85 s).
int rank_mod(const RationalMatrix& M, std::uint64_t m) {
  const std::size_t rows = M.size(), cols = rows ? M[0].size() : 0;
  std::vector<std::vector<std::uint64_t>> R(rows, std::vector<std::uint64_t>(cols));
  auto inverse = [m](std::uint64_t a) {
    std::uint64_t r = 1, e = m - 2;
    for (a %= m; e; e >>= 1, a = a * a % m)
      if (e & 1) r = r * a % m;
    return r;
  };
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t k = 0; k < cols; ++k) {
      std::uint64_t den = mpz_fdiv_ui(M[i][k].get_den_mpz_t(), m);
      if (den == 0) return -1;
      R[i][k] = mpz_fdiv_ui(M[i][k].get_num_mpz_t(), m) * inverse(den) % m;
    }
  int rank = 0;
  for (std::size_t c = 0; c < cols && static_cast<std::size_t>(rank) < rows; ++c) {
    std::size_t piv = static_cast<std::size_t>(rank);
    while (piv < rows && R[piv][c] == 0) ++piv;
    if (piv == rows) continue;
    std::swap(R[piv], R[static_cast<std::size_t>(rank)]);
    const auto& top = R[static_cast<std::size_t>(rank)];
    std::uint64_t inv = inverse(top[c]);
    for (std::size_t i = static_cast<std::size_t>(rank) + 1; i < rows; ++i) {
      std::uint64_t f = R[i][c] * inv % m;
      if (f == 0) continue;
      for (std::size_t k = c; k < cols; ++k) R[i][k] = (R[i][k] + (m - f) * top[k]) % m;
    }
    ++rank;
  }
  return rank;
}
}  // namespace

int rank(RationalMatrix M) {
  const int full = static_cast<int>(std::min(M.size(), M.empty() ? std::size_t(0) : M[0].size()));
  for (std::uint64_t m : {2147483647ull, 2147483629ull})
    if (rank_mod(M, m) == full) return full;
  return static_cast<int>(row_reduce(M, 0).size());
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
