#include "exact/sign_conditions.h"

#include "exact/real_roots.h"

namespace pbound {

namespace {
int sgn(const Rational& x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

// Removes the factor (r - a)^m of Q with m maximal; returns m. Precondition: Q != 0.
int deflate(QPoly& Q, const Rational& a) {
  int m = 0;
  while (Q.degree() >= 1 && Q(a) == 0) {
    // Synthetic division by (r - a).
    const auto& c = Q.coefficients();
    std::vector<Rational> q(c.size() - 1);
    Rational carry(0);
    for (std::size_t k = c.size() - 1; k >= 1; --k) {
      carry = c[k] + carry * a;
      q[k - 1] = carry;
    }
    Q = QPoly(q);
    ++m;
  }
  return m;
}
}  // namespace

bool nonnegative_on(const QPoly& Q0, const Rational& a, const Rational& b) {
  if (Q0.is_zero()) return true;
  if (a == b) return Q0(a) >= 0;
  // Q = (r-a)^ma (r-b)^mb R with R(a), R(b) != 0; on (a, b) the sign of Q is (-1)^mb sign R.
  QPoly R = Q0;
  deflate(R, a);
  int mb = deflate(R, b);
  int flip = mb % 2 == 1 ? -1 : 1;
  if (flip * sgn(R(a)) < 0) return false;
  for (const auto& r : isolate_roots(R, a, b, 8))
    if (r.multiplicity % 2 == 1) return false;  // R changes sign inside (a, b)
  return true;
}

bool positive_on_half_open(const QPoly& Q0, const Rational& a, const Rational& b) {
  if (Q0.is_zero() || Q0(b) <= 0) return false;
  // Q = (r-a)^m R with R(a) != 0; positive on (a, b] iff R has no root in [a, b] and R(a) > 0.
  QPoly R = Q0;
  deflate(R, a);
  return R(a) > 0 && count_roots(R, a, b) == 0;
}

}  // namespace pbound
