#include "optimize/tight_skew.h"

#include <cmath>
#include <stdexcept>

#include "exact/input_error.h"
#include "interval/interval_root.h"
#include "exact/rational_convert.h"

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

}  // namespace

std::optional<std::pair<std::vector<double>, std::vector<double>>> narrow_to_hemisphere(
    const std::vector<double>& lo, const std::vector<double>& hi, int q, const std::vector<Interval>& D) {
  const std::size_t N = lo.size();
  std::vector<Interval> B(N), term(N);
  for (std::size_t i = 0; i < N; ++i) B[i] = Interval(lo[i], hi[i]);
  for (int pass = 0; pass < 2; ++pass) {
    Interval sum(0.0);
    for (std::size_t i = 0; i < N; ++i) {
      term[i] = i + 1 == N ? ipow(B[i], 2 * q) : D[i] * ipow(B[i], 2);
      sum += term[i];
    }
    if (sum.hi() < 1.0 || sum.lo() > 1.0) return std::nullopt;
    for (std::size_t i = 0; i < N; ++i) {
      const unsigned long k = i + 1 == N ? static_cast<unsigned long>(2 * q) : 2;
      Interval least(0.0), most(0.0);  // the other terms' smallest and largest sums, outward
      for (std::size_t l = 0; l < N; ++l)
        if (l != i) least += Interval(term[l].lo()), most += Interval(term[l].hi());
      const Interval weight = i + 1 == N ? Interval(1.0) : D[i];
      const double room = ((Interval(1.0) - Interval(least.lo())) / weight).hi();      // >= |v_i|^k on H
      const double floor_room = ((Interval(1.0) - Interval(most.hi())) / weight).lo();  // <= |v_i|^k on H
      const double outer = root_interval(Interval(0.0, std::max(0.0, room)), k).hi();
      const double inner = floor_room > 0 ? root_interval(Interval(floor_room), k).lo() : 0.0;  // rounded down
      double a = std::max(B[i].lo(), -outer), b = std::min(B[i].hi(), outer);
      if (a >= 0) a = std::max(a, inner);
      else if (b <= 0) b = std::min(b, -inner);
      if (a > b) return std::nullopt;
      B[i] = Interval(a, b);
    }
  }
  std::pair<std::vector<double>, std::vector<double>> out{lo, hi};
  for (std::size_t i = 0; i < N; ++i) {  // a moved end one double further out, inside [lo, hi]
    if (B[i].lo() > lo[i]) out.first[i] = std::max(lo[i], std::nextafter(B[i].lo(), -HUGE_VAL));
    if (B[i].hi() < hi[i]) out.second[i] = std::min(hi[i], std::nextafter(B[i].hi(), HUGE_VAL));
  }
  return out;
}

namespace {
class SkewTightEvaluator : public TightEvaluator {
 public:
  SkewTightEvaluator(const Poly& p, const std::vector<Poly>& g, const std::vector<Interval>& D, int n, int q)
      : p_(p), g_(g), D_(D), n_(n), q_(q) {}

  // P_j over the box's points of H: over the box narrowed to H (narrow_to_hemisphere, the box a
  // leaf's fact records), by the mean-value form at its midpoint.
  Interval enclose(const std::vector<double>& lo, const std::vector<double>& hi, Interval* at_mid) override {
    std::vector<double> c(n_ + 1);
    for (int i = 0; i <= n_; ++i) c[i] = lo[i] + 0.5 * (hi[i] - lo[i]);
    if (at_mid) *at_mid = at_point(c);
    smear_.clear();
    const auto narrowed = narrow_to_hemisphere(lo, hi, q_, D_);
    if (!narrowed) return Interval(0.0);  // no point of the hemisphere here
    std::vector<Interval> B(n_ + 1), C(n_ + 1);
    for (int i = 0; i <= n_; ++i) {
      const double a = narrowed->first[i], b = narrowed->second[i];
      B[i] = Interval(a, b);
      C[i] = Interval(a + 0.5 * (b - a));
    }
    Interval mv = eval(p_, C);
    smear_.assign(n_ + 1, 0.0);
    for (int i = 0; i <= n_; ++i) {
      Interval gi = eval(g_[i], B);
      mv += gi * (B[i] - C[i]);
      smear_[i] = std::max(std::fabs(gi.lo()), std::fabs(gi.hi())) * (B[i].hi() - B[i].lo());
    }
    Interval out;
    if (!intersect(mv, eval(p_, B), out)) out = hull(mv, eval(p_, B));  // disjoint would be a bug: stay safe
    return out;
  }

  bool last_smear(std::vector<double>& smear) const override {
    smear = smear_;
    return !smear_.empty();
  }

  // P at the projection (w, (1 - |w|_D^2)^(1/(2q))) of v onto the hemisphere (rigorous).
  Interval at_point(const std::vector<double>& v) override {
    std::vector<Interval> P(n_ + 1);
    Interval r2(0.0);
    for (int i = 0; i < n_; ++i) {
      P[i] = Interval(v[i]);
      r2 += D_[i] * (P[i] * P[i]);
    }
    if (r2.hi() > 1.0) return Interval(0.0);  // not above a point of the hemisphere: no information
    Interval t = Interval(1.0) - r2;
    P[n_] = root_interval(Interval(std::max(0.0, t.lo()), t.hi()), static_cast<unsigned long>(2 * q_));
    return eval(p_, P);
  }

 private:
  const Poly& p_;
  const std::vector<Poly>& g_;
  const std::vector<Interval>& D_;  // the metric's weights, enclosed
  int n_, q_;
  std::vector<double> smear_;  // of the last box enclosed (empty: it held no point of H)
};

// A rational point of the unit sphere of R^k near the unit vector d (d[axis] >= 0): the
// stereographic coordinates u_i = d_i / (1 + d_axis) (i != axis) rounded to dyadics, and back,
// p_i = 2 u_i / (1 + |u|^2), p_axis = (1 - |u|^2) / (1 + |u|^2), so |p| = 1 exactly and p_axis >= 0.
// With weights W (W[axis] = 1; empty: all 1) the same on the ellipsoid sum_i W_i p_i^2 = 1, with
// |u|^2 = sum_i W_i u_i^2: 4 |u|^2 + (1 - |u|^2)^2 = (1 + |u|^2)^2 still.
std::vector<Rational> rational_sphere_point(const std::vector<double>& d, std::size_t axis, const std::vector<Rational>& W = {}) {
  auto weight = [&](std::size_t i) { return W.empty() ? Rational(1) : W[i]; };
  std::vector<Rational> u(d.size());
  Rational U = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (i == axis) continue;
    u[i] = round_dyadic(Rational(d[i] / (1 + d[axis])), 40, Rounding::Nearest);
    U += weight(i) * u[i] * u[i];
  }
  while (U > 1) {  // rounding left the closed half-sphere p_axis >= 0: shrink u exactly until it is back
    U = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
      u[i] *= Rational((1L << 40) - 1, 1L << 40);
      U += weight(i) * u[i] * u[i];
    }
  }
  std::vector<Rational> p(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) p[i] = 2 * u[i] / (1 + U);
  p[axis] = (1 - U) / (1 + U);
  return p;
}

// P(x t^q, t) as a polynomial in t: the term c w^e tau^k becomes c x^e t^(q |e| + k).
QPoly along_state(const MPoly& P, const Rational& beta, const std::vector<Rational>& x, int q) {
  std::vector<Rational> coef;
  const std::size_t n = x.size();
  for (const auto& [e, c] : P.terms()) {
    Rational m = c(beta);
    int deg = e[n];
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < e[i]; ++k) m *= x[i];
      deg += q * e[i];
    }
    if (static_cast<int>(coef.size()) <= deg) coef.resize(static_cast<std::size_t>(deg) + 1);
    coef[static_cast<std::size_t>(deg)] += m;
  }
  return QPoly(coef);
}
}  // namespace

SkewTightObjective::SkewTightObjective(const SkewCertificate& cert, const Rational& beta, int order)
    : n_(cert.field.n), q_(cert.field.q), order_(order), beta_(beta) {
  for (int i = 0; i < n_; ++i) {
    D_.push_back(metric_weight(cert.field.metric, i));
    Dbox_.push_back(Interval::enclose(D_.back()));
    // |w_i| <= 1/sqrt(D_i) on H: a double at least that (checked exactly), the box's half-width.
    double c = std::sqrt(1 / D_.back().get_d());
    while (Rational(c) * Rational(c) * D_.back() < 1) c = std::nextafter(c, HUGE_VAL);
    half_width_.push_back(c);
  }
  const MPoly& U = cert.U.at(order);
  poly_ = interval_poly(U, beta);
  for (int i = 0; i <= n_; ++i) grad_.push_back(interval_poly(U.partial(i), beta));
  P_ = U;
}

std::vector<double> SkewTightObjective::lower() const {
  std::vector<double> lo(n_ + 1, 0.0);
  for (int i = 0; i < n_; ++i) lo[i] = -half_width_[i];
  return lo;
}
std::vector<double> SkewTightObjective::upper() const {
  std::vector<double> hi = half_width_;
  hi.push_back(1.0);
  return hi;
}

std::unique_ptr<TightEvaluator> SkewTightObjective::evaluator() const {
  return std::make_unique<SkewTightEvaluator>(poly_, grad_, Dbox_, n_, q_);
}

SkewPoint SkewTightObjective::point(const std::vector<double>& v) const {
  double r2 = 0;  // |w|_D^2
  for (int i = 0; i < n_; ++i) r2 += D_[i].get_d() * v[i] * v[i];
  bool euclidean = true;
  for (const auto& d : D_) euclidean = euclidean && d == 1;
  SkewPoint out;
  if (q_ == 1) {
    // The projection of v onto H, then a rational point of the sphere |w|^2 + tau^2 = 1 near it.
    double scale = r2 > 1 ? 1 / std::sqrt(r2) : 1.0;
    std::vector<double> d(v.begin(), v.begin() + n_);
    for (double& di : d) di *= scale;
    d.push_back(r2 >= 1 ? 0.0 : std::sqrt(1 - r2));
    std::vector<Rational> W = D_;
    W.push_back(Rational(1));
    out.w_tau = rational_sphere_point(d, static_cast<std::size_t>(n_), W);
    const Rational& tau = out.w_tau[n_];
    if (tau != 0)
      for (int i = 0; i < n_; ++i) out.x.push_back(out.w_tau[i] / tau);  // s = tau (q = 1), x = w / s
    return out;
  }
  if (r2 >= 1 && euclidean) {
    // At infinity: a rational point of |w| = 1 near w / |w|, stereographic from the pole
    // opposite the largest coordinate (kept away from it), and tau = 0.
    std::vector<double> d(v.begin(), v.begin() + n_);
    std::size_t axis = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      d[i] /= std::sqrt(r2);
      if (std::fabs(d[i]) > std::fabs(d[axis])) axis = i;
    }
    const bool flip = d[axis] < 0;
    if (flip) d[axis] = -d[axis];
    out.w_tau = rational_sphere_point(d, axis);
    if (flip) out.w_tau[axis] = -out.w_tau[axis];
    out.w_tau.push_back(Rational(0));
    return out;
  }
  // A dyadic state near w / tau^q (tau^q = sqrt(1 - |w|^2) on the projection), and its exact
  // hemisphere point: tau = G^(-1/(2q)), the only root of G t^(2q) - 1 in [0, 1] (G >= 1).
  // In a metric D != I the ellipsoid |w|_D = 1 may have no rational point (3 w1^2 + 3 w2^2 = 1
  // has none), so a point at infinity is replaced by a finite state far out along it (tau^q =
  // 2^-20): its value is the exact value at a state, a valid lower bound.
  const double s = r2 >= 1 ? std::ldexp(1.0, -20) : std::sqrt(1 - r2);
  const double shrink = r2 >= 1 ? std::sqrt(1 - s * s) / std::sqrt(r2) : 1.0;
  Rational G = 1;
  for (int i = 0; i < n_; ++i) {
    out.x.push_back(round_dyadic(Rational(v[i] * shrink / s), 40, Rounding::Nearest));
    G += D_[i] * out.x.back() * out.x.back();
  }
  std::vector<Rational> f(static_cast<std::size_t>(2 * q_) + 1);
  f[0] = -1;
  f.back() = G;
  std::vector<RealRoot> roots = isolate_roots(QPoly(f), Rational(0), Rational(1));
  if (roots.size() != 1) throw std::logic_error("skew tight: G t^(2q) - 1 must have one root in [0, 1]");
  out.tau = roots.front();
  if (out.tau->lo == out.tau->hi) {  // G^(1/(2q)) rational: the point is rational too
    Rational t = out.tau->lo, sq = 1;
    for (int k = 0; k < q_; ++k) sq *= t;
    for (const auto& xi : out.x) out.w_tau.push_back(xi * sq);
    out.w_tau.push_back(t);
  }
  return out;
}

std::vector<Rational> SkewTightObjective::hemisphere_point(const std::vector<double>& v) const { return point(v).w_tau; }

ExactValue SkewTightObjective::exact(const std::vector<double>& v) const {
  SkewPoint p = point(v);
  if (!p.w_tau.empty()) return P_(p.w_tau, beta_);
  return ExactValue(along_state(P_, beta_, p.x, q_), *p.tau);
}

std::vector<Rational> SkewTightObjective::state(const std::vector<double>& v) const { return point(v).x; }

}  // namespace pbound
