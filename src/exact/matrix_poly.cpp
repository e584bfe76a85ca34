#include "exact/matrix_poly.h"
#include "exact/matrix_algebra.h"

#include <stdexcept>

namespace pbound {

// Faddeev-LeVerrier: M_0 = 0, c_n = 1; M_k = A M_{k-1} + c_{n-k+1} I, c_{n-k} = -tr(A M_k)/k.
// Exact over Q (only divisions by the integers k = 1..n).
QPoly characteristic_polynomial(const RationalMatrix& A) {
  const int n = static_cast<int>(A.size());
  if (n < 1) throw std::invalid_argument("characteristic_polynomial: empty matrix");
  std::vector<Rational> c(static_cast<std::size_t>(n) + 1);
  c[static_cast<std::size_t>(n)] = 1;
  RationalMatrix M(static_cast<std::size_t>(n), std::vector<Rational>(static_cast<std::size_t>(n)));
  for (int k = 1; k <= n; ++k) {
    M = multiply(A, M);
    for (int i = 0; i < n; ++i) M[i][i] += c[static_cast<std::size_t>(n - k + 1)];
    RationalMatrix AM = multiply(A, M);
    Rational tr;
    for (int i = 0; i < n; ++i) tr += AM[i][i];
    c[static_cast<std::size_t>(n - k)] = -tr / k;
  }
  return QPoly(c);
}

RationalMatrix evaluate_at(const QPoly& p, const RationalMatrix& A) {
  const int n = static_cast<int>(A.size());
  RationalMatrix R(static_cast<std::size_t>(n), std::vector<Rational>(static_cast<std::size_t>(n)));
  const auto& cf = p.coefficients();
  for (std::size_t k = cf.size(); k-- > 0;) {
    R = multiply(A, R);
    for (int i = 0; i < n; ++i) R[i][i] += cf[k];
  }
  return R;
}

}  // namespace pbound
