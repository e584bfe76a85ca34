#include "check/hurwitz.h"

#include "exact/linear_algebra.h"

namespace pbound::check {

namespace {
// det M by exact elimination (M square).
Rational determinant(RationalMatrix M) {
  const std::size_t n = M.size();
  Rational det = 1;
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t piv = c;
    while (piv < n && M[piv][c] == 0) ++piv;
    if (piv == n) return 0;
    if (piv != c) {
      std::swap(M[piv], M[c]);
      det = -det;
    }
    det *= M[c][c];
    for (std::size_t r = c + 1; r < n; ++r) {
      if (M[r][c] == 0) continue;
      const Rational f = M[r][c] / M[c][c];
      for (std::size_t k = c; k < n; ++k) M[r][k] -= f * M[c][k];
    }
  }
  return det;
}

}  // namespace

// With p(s) = a_0 s^n + a_1 s^(n-1) + ... + a_n and a_0 > 0: Hurwitz iff every leading principal
// minor of the Hurwitz matrix H_ij = a_(2j - i) (1-based; a_k = 0 outside 0..n) is positive.
bool hurwitz(QPoly p) {
  if (p.is_zero()) return false;
  const int n = p.degree();
  if (n == 0) return true;  // a nonzero constant has no root
  if (p.coefficient(n) < 0) p *= Rational(-1);
  auto a = [&](int k) { return k < 0 || k > n ? Rational(0) : p.coefficient(n - k); };
  RationalMatrix H(static_cast<std::size_t>(n), std::vector<Rational>(static_cast<std::size_t>(n)));
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) H[i - 1][j - 1] = a(2 * j - i);
  for (int k = 1; k <= n; ++k) {
    RationalMatrix minor(static_cast<std::size_t>(k), std::vector<Rational>(static_cast<std::size_t>(k)));
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) minor[i][j] = H[i][j];
    if (determinant(minor) <= 0) return false;
  }
  return true;
}

}  // namespace pbound::check
