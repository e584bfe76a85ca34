#include "optimize/tight_skew.h"

#include <cmath>

#include "exact/input_error.h"

namespace pbound {

namespace {
using Poly = SkewTightObjective::Poly;

Poly interval_poly(const MPoly& P, const Rational& beta) {
  Poly out;
  for (const auto& [e, c] : P.terms()) {
    Rational v = c(beta);
    if (v != 0) out.push_back({Interval::enclose(v), e});
  }
  return out;
}

// x^k over an interval, tight (even powers of an interval around 0 start at 0).
Interval ipow(const Interval& x, int k) {
  if (k == 0) return Interval(1.0);
  Interval r = x;
  for (int i = 1; i < k; ++i) r = r * x;
  if (k % 2 == 0 && x.contains_zero()) return Interval(0.0, r.hi());
  if (k % 2 == 0) return abs(r);
  return r;
}

Interval eval(const Poly& P, const std::vector<Interval>& v) {
  Interval s(0.0);
  for (const auto& t : P) {
    Interval m = t.c;
    for (std::size_t i = 0; i < t.e.size(); ++i)
      if (t.e[i]) m = m * ipow(v[i], t.e[i]);
    s += m;
  }
  return s;
}

class SkewTightEvaluator : public TightEvaluator {
 public:
  SkewTightEvaluator(const Poly& p, const std::vector<Poly>& g, int n) : p_(p), g_(g), n_(n) {}

  Interval enclose(const std::vector<double>& lo, const std::vector<double>& hi, Interval* at_mid) override {
    std::vector<Interval> B(n_ + 1);
    std::vector<double> c(n_ + 1);
    for (int i = 0; i <= n_; ++i) {
      B[i] = Interval(lo[i], hi[i]);
      c[i] = lo[i] + 0.5 * (hi[i] - lo[i]);
    }
    if (at_mid) *at_mid = at_point(c);
    Interval g(0.0);
    for (int i = 0; i <= n_; ++i) g += ipow(B[i], 2);
    if (g.hi() < 1.0 || g.lo() > 1.0) return Interval(0.0);  // no point of the hemisphere here
    std::vector<Interval> C(c.begin(), c.end());
    Interval mv = eval(p_, C);
    for (int i = 0; i <= n_; ++i) mv += eval(g_[i], B) * (B[i] - C[i]);
    Interval out;
    if (!intersect(mv, eval(p_, B), out)) out = hull(mv, eval(p_, B));  // disjoint would be a bug: stay safe
    return out;
  }

  // P at the projection (w, sqrt(1 - |w|^2)) of v onto the hemisphere (rigorous).
  Interval at_point(const std::vector<double>& v) override {
    std::vector<Interval> P(n_ + 1);
    Interval r2(0.0);
    for (int i = 0; i < n_; ++i) {
      P[i] = Interval(v[i]);
      r2 += P[i] * P[i];
    }
    if (r2.hi() > 1.0) return Interval(0.0);  // not above a point of the hemisphere: no information
    Interval t = Interval(1.0) - r2;
    P[n_] = sqrt(Interval(std::max(0.0, t.lo()), t.hi()));
    return eval(p_, P);
  }

 private:
  const Poly& p_;
  const std::vector<Poly>& g_;
  int n_;
};
}  // namespace

SkewTightObjective::SkewTightObjective(const SkewCertificate& cert, const Rational& beta, int order)
    : n_(cert.field.n), order_(order), beta_(beta) {
  if (cert.field.q != 1)
    throw InputError("alpha", "tight bounds for skew-symmetric systems need 2 alpha - 1 to be an integer");
  const MPoly& U = cert.U.at(order);
  poly_ = interval_poly(U, beta);
  for (int i = 0; i <= n_; ++i) grad_.push_back(interval_poly(U.partial(i), beta));
  P_ = U;
}

std::vector<double> SkewTightObjective::lower() const {
  std::vector<double> lo(n_ + 1, -1.0);
  lo[n_] = 0;
  return lo;
}
std::vector<double> SkewTightObjective::upper() const { return std::vector<double>(n_ + 1, 1.0); }

std::unique_ptr<TightEvaluator> SkewTightObjective::evaluator() const {
  return std::make_unique<SkewTightEvaluator>(poly_, grad_, n_);
}

std::vector<Rational> SkewTightObjective::hemisphere_point(const std::vector<double>& v) const {
  // The projection of v onto H, then stereographic coordinates u = w / (1 + tau) rounded to
  // dyadics, and back: w = 2u/(1 + |u|^2), tau = (1 - |u|^2)/(1 + |u|^2), exactly on the sphere.
  double r2 = 0;
  for (int i = 0; i < n_; ++i) r2 += v[i] * v[i];
  double scale = r2 > 1 ? 1 / std::sqrt(r2) : 1.0;
  double tau = r2 >= 1 ? 0.0 : std::sqrt(1 - r2);
  std::vector<Rational> u(n_);
  Rational U = 0;
  for (int i = 0; i < n_; ++i) {
    u[i] = round_dyadic(Rational(v[i] * scale / (1 + tau)), 40, Rounding::Nearest);
    U += u[i] * u[i];
  }
  while (U > 1) {  // rounding left the closed hemisphere: shrink u exactly until it is back
    U = 0;
    for (auto& x : u) {
      x *= Rational((1L << 40) - 1, 1L << 40);
      U += x * x;
    }
  }
  std::vector<Rational> p(n_ + 1);
  for (int i = 0; i < n_; ++i) p[i] = 2 * u[i] / (1 + U);
  p[n_] = (1 - U) / (1 + U);
  return p;
}

Rational SkewTightObjective::exact(const std::vector<double>& v) const { return P_(hemisphere_point(v), beta_); }

std::vector<Rational> SkewTightObjective::state(const std::vector<double>& v) const {
  std::vector<Rational> p = hemisphere_point(v);
  if (p[n_] == 0) return {};
  std::vector<Rational> x(n_);
  for (int i = 0; i < n_; ++i) x[i] = p[i] / p[n_];  // s = tau (q = 1), x = w / s
  return x;
}

}  // namespace pbound
