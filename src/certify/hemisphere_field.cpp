#include "certify/hemisphere_field.h"

#include <cmath>
#include <stdexcept>

#include "exact/nth_root.h"

namespace pbound {

// Derivation (Section 3.2, closed loop x' = A x + b u, u = nu(x) = -beta b'x G^(-alpha)).
//  * G = 1 + |x|^2 gives G' = 2 x'(A x + b u) = 2 (b'x) u, because x'Ax = 0 for A' = -A.
//  * s = G^(-1/2): s' = -(1/2) G^(-3/2) G' = -s^3 (b'x) u = -s^2 (b'w) u, since b'x = (b'w)/s.
//  * w = x s: w' = s x' + s' x = s (A x + b u) - s^2 (b'w) u x = A w + s u (b - w (b'w)).
//  * u = -beta (b'w) s^(-1) s^(2 alpha) = -beta (b'w) s^gamma with gamma = 2 alpha - 1 >= 0.
//  * gamma = m/q in lowest terms, tau = s^(1/q), s = tau^q, s^gamma = tau^m, and
//    tau' = (1/q) tau^(1-q) s' = -(1/q) tau^(1-q) tau^(2q) (b'w) u = (beta/q) (b'w)^2 tau^(q+1+m).
// Every right-hand side is a polynomial in (w, tau) with coefficients in Q[beta]; the map
// x -> (w, tau) is smooth on R^n, so along every trajectory d/dt P(w, tau) = (L P)(w, tau)
// with L the Lie derivative of this field, and U^(j)(t) = (L^j u)(w(t), tau(t)).
HemisphereField hemisphere_field(const RationalMatrix& A, const std::vector<Rational>& b, const Rational& alpha,
                                 const std::vector<Rational>& metric) {
  const int n = static_cast<int>(b.size());
  if (static_cast<int>(A.size()) != n) throw std::logic_error("hemisphere_field: A and b disagree on n");
  Rational gamma = 2 * alpha - 1;
  gamma.canonicalize();
  if (gamma < 0) throw std::logic_error("hemisphere_field: alpha < 1/2");
  if (!gamma.get_den().fits_sint_p() || !gamma.get_num().fits_sint_p() || gamma > 64)
    throw std::logic_error("hemisphere_field: 2 alpha - 1 too large");
  if (!metric.empty() && static_cast<int>(metric.size()) != n) throw std::logic_error("hemisphere_field: metric of the wrong size");
  HemisphereField f;
  f.n = n;
  f.metric = metric;
  f.q = static_cast<int>(gamma.get_den().get_si());
  f.m = static_cast<int>(gamma.get_num().get_si());
  const int nv = n + 1;
  const QPoly beta = QPoly::monomial(Rational(1), 1);
  auto tau_pow = [&](int k) {
    Exponents e(static_cast<std::size_t>(nv), 0);
    e[static_cast<std::size_t>(n)] = k;
    return MPoly::term(nv, e, QPoly(1));
  };
  MPoly bw(nv);
  for (int i = 0; i < n; ++i) bw += MPoly::variable(nv, i) * QPoly::constant(b[i] * metric_weight(metric, i));  // b'D w
  f.u = bw * tau_pow(f.m) * (beta * Rational(-1));
  MPoly tu = tau_pow(f.q) * f.u;  // s u
  for (int i = 0; i < n; ++i) {
    MPoly wi(nv);
    for (int k = 0; k < n; ++k)
      if (A[i][k] != 0) wi += MPoly::variable(nv, k) * QPoly::constant(A[i][k]);
    MPoly dir = MPoly::constant(nv, QPoly::constant(b[i])) - MPoly::variable(nv, i) * bw;
    wi += tu * dir;
    f.field.push_back(wi);
  }
  Rational invq(1, f.q);
  f.field.push_back(bw * bw * tau_pow(f.q + 1 + f.m) * (beta * invq));
  return f;
}

std::vector<std::string> HemisphereField::names() const {
  std::vector<std::string> v;
  for (int i = 1; i <= n; ++i) v.push_back("w" + std::to_string(i));
  v.push_back(q == 1 ? "s" : "tau");
  return v;
}

std::optional<std::vector<Rational>> hemisphere_point(const HemisphereField& f, const std::vector<Rational>& x) {
  if (static_cast<int>(x.size()) != f.n) throw std::logic_error("hemisphere_point: wrong dimension");
  Rational G = 1;
  for (int i = 0; i < f.n; ++i) G += metric_weight(f.metric, i) * x[i] * x[i];
  auto root = exact_root(G, 2 * f.q);  // G^(1/(2q)) = 1/tau
  if (!root) return std::nullopt;
  Rational tau = 1 / *root;
  Rational s = tau;
  for (int k = 1; k < f.q; ++k) s *= tau;
  std::vector<Rational> v;
  for (const auto& xi : x) v.push_back(xi * s);
  v.push_back(tau);
  return v;
}

std::vector<double> hemisphere_point(const HemisphereField& f, const std::vector<double>& x) {
  if (static_cast<int>(x.size()) != f.n) throw std::logic_error("hemisphere_point: wrong dimension");
  // |x| via scaling to avoid overflow for huge states: G = 1 + |x|^2.
  double mx = 1;
  for (double xi : x) mx = std::max(mx, std::fabs(xi));
  double g = 1 / (mx * mx);
  for (int i = 0; i < f.n; ++i) g += metric_weight(f.metric, i).get_d() * (x[i] / mx) * (x[i] / mx);
  double s = 1 / (mx * std::sqrt(g));  // G^(-1/2)
  std::vector<double> v;
  for (double xi : x) v.push_back(xi * s);
  v.push_back(std::pow(s, 1.0 / f.q));
  return v;
}

}  // namespace pbound
