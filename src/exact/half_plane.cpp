#include "exact/half_plane.h"

#include <stdexcept>

#include "exact/real_roots.h"

namespace pbound {

bool is_hurwitz(const QPoly& p0) {
  if (p0.is_zero()) throw std::invalid_argument("is_hurwitz: zero polynomial");
  QPoly p = p0.coefficients().back() < 0 ? p0 * Rational(-1) : p0;
  const int n = p.degree();
  if (n == 0) return true;
  // Rows of the Routh array, highest power first: r0 = a_n, a_{n-2}, ...; r1 = a_{n-1}, a_{n-3}, ...
  std::vector<Rational> r0, r1;
  for (int k = n; k >= 0; k -= 2) r0.push_back(p.coefficient(k));
  for (int k = n - 1; k >= 0; k -= 2) r1.push_back(p.coefficient(k));
  // n + 1 rows; the first column must be positive throughout. A zero entry already means
  // "not Hurwitz" (for strict stability no special handling of zero rows is needed).
  for (int row = 1; row <= n; ++row) {
    if (r1.empty() || r1[0] <= 0) return false;
    std::vector<Rational> r2;
    for (std::size_t k = 0; k + 1 < r0.size(); ++k) {
      Rational next = k + 1 < r1.size() ? r1[k + 1] : Rational(0);
      r2.push_back((r1[0] * r0[k + 1] - r0[0] * next) / r1[0]);
    }
    r0 = r1;
    r1 = r2;
  }
  return true;
}

QPoly mirrored(const QPoly& p) { return p.compose_affine(Rational(-1), Rational(0)); }

QPoly square_free_part(const QPoly& p) {
  QPoly g = gcd(p, p.derivative());
  QPoly q = divide(p, g).quotient;
  return q * Rational(1 / q.coefficients().back());
}

bool all_roots_imaginary(const QPoly& p) {
  const int d = p.degree();
  if (d < 1) return true;
  QPoly m = mirrored(p);
  if (!(m == p || m == p * Rational(-1))) throw std::logic_error("all_roots_imaginary: p(-s) is not +-p(s)");
  // p(s) = s^e k(s^2) with e = d mod 2: the coefficients of p of parity d are those of k.
  std::vector<Rational> kc;
  for (int j = d % 2; j <= d; j += 2) kc.push_back(p.coefficient(j));
  QPoly k(kc);
  if (k.degree() < 1) return true;
  QPoly ks = square_free_part(k);
  // Every real root lies in [-B, B], B = 1 + max |k_i / k_deg| (Cauchy).
  Rational B = 0;
  for (const auto& c : ks.coefficients()) B = std::max(B, abs_q(c / ks.coefficients().back()));
  B += 1;
  return count_roots(ks, -B, Rational(0)) == ks.degree();
}

ImaginaryAxisSplit split_imaginary_axis(const QPoly& chi) {
  if (chi.is_zero()) throw std::invalid_argument("split_imaginary_axis: zero polynomial");
  ImaginaryAxisSplit s;
  s.critical = gcd(chi, mirrored(chi));
  auto div = divide(chi, s.critical);
  if (!div.remainder.is_zero()) throw std::logic_error("split_imaginary_axis: gcd does not divide");
  s.stable = div.quotient;
  s.right_half_plane_root = !is_hurwitz(s.stable) || !all_roots_imaginary(s.critical);
  return s;
}

}  // namespace pbound
