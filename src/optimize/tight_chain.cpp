#include "optimize/tight_chain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "exact/input_error.h"
#include "exact/linear_algebra.h"
#include "numeric/jets.h"
#include "numeric/saturation_jet.h"
#include "numeric/scalar_traits.h"
#include "exact/matrix_algebra.h"

namespace pbound {

namespace {
// The same closed loop in the coordinates r = K x: A -> K A K^{-1}, b -> K b, k_i -> e_i.
ClosedLoop in_argument_coordinates(const ClosedLoop& loop, const ChainFeedback& f) {
  const int n = f.n;
  RationalMatrix KA(n, std::vector<Rational>(n, Rational(0)));
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < n; ++c)
      for (int m = 0; m < n; ++m) KA[i][c] += f.k[i][m] * loop.A[m][c];
  ClosedLoop out = loop;
  for (int c = 0; c < n; ++c) {  // column c of K A K^{-1} is K A (K^{-1} e_c)
    std::vector<Rational> e(n, Rational(0));
    e[c] = 1;
    std::vector<Rational> col = solve(f.k, e);
    for (int i = 0; i < n; ++i) {
      Rational s = 0;
      for (int m = 0; m < n; ++m) s += KA[i][m] * col[m];
      out.A[i][c] = s;
    }
  }
  for (int i = 0; i < n; ++i) {
    Rational s = 0;
    for (int m = 0; m < n; ++m) s += f.k[i][m] * loop.b[m];
    out.b[i] = s;
  }
  auto& law = std::get<NestedSaturationLaw>(out.law);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < n; ++c) law.k[i][c] = Rational(i == c ? 1 : 0);
  return out;
}

// r_i = w_i - a_{i-1} sigma_{i-1}(w_{i-1}), w the box's coordinates (exactly).
template <class T>
void arguments_to_r(const ChainFeedback& f, const std::vector<SaturationJet<T>>& sat, const T* w, T* r) {
  for (int i = 0; i < f.n; ++i) {
    r[i] = w[i];
    if (i > 0) r[i] -= T(Interval::enclose(f.a[i - 1])) * sat[i - 1].value(w[i - 1], true);
  }
}

template <class T>
std::vector<SaturationJet<T>> saturation_jets(const ChainFeedback& f) {
  std::vector<SaturationJet<T>> out;
  for (const auto& s : f.sigma) out.emplace_back(s);
  return out;
}

// Baumann's optimal center for the lower bound of the mean-value form in one coordinate
// (Baumann 1988, "Optimal centered forms"), given the box [a, b] and the gradient's range
// [gl, gu] over it. The coordinate's term G (W - c) has lower end min(gu (a - c), gl (b - c));
// the two are equal at c = (gu a - gl b) / (gu - gl). Where G excludes 0 the center is the
// face on which F is smallest (a when G >= 0), where the term's lower end is 0: F's
// monotonicity in that coordinate, used without naming it. The upper end of the term is
// max(gu (b - c), gl (a - c)): the same formula with a and b swapped, so the upper bound's
// center is this function of the mirrored box [b, a]. The center is continuous in (gl, gu),
// so a checker that recomputes it from its own gradient with other rounding lands next to it;
// any point of the box is sound (rounding only moves the center, which is clamped into the box).
double baumann_center(double a, double b, double gl, double gu) {
  if (gl >= 0) return a;
  if (gu <= 0) return b;
  double c = (gu * a - gl * b) / (gu - gl);  // gu - gl > 0 here
  double lo = std::min(a, b), hi = std::max(a, b);
  return std::isfinite(c) ? std::min(std::max(c, lo), hi) : lo + 0.5 * (hi - lo);
}

class ChainTightEvaluator : public TightEvaluator {
 public:
  ChainTightEvaluator(const ChainFeedback& f, const ClosedLoop& argument_loop, int order)
      : f_(f), order_(order), grad_(argument_loop, order), point_(argument_loop, order), tm_(argument_loop, order), n_(f.n),
        sat_grad_(saturation_jets<IntervalGrad>(f)), sat_(saturation_jets<Interval>(f)), sat_tm_(saturation_jets<TaylorModel2>(f)) {
    for (const auto& sigma : f.sigma) {  // the breakpoints on the whole line (odd: mirrored)
      std::vector<Interval> b;
      for (const auto& pc : sigma.pieces()) {
        b.push_back(Interval::enclose(pc.from));
        b.push_back(-Interval::enclose(pc.from));
      }
      breakpoints_.push_back(b);
    }
  }

  Interval enclose(const std::vector<double>& lo, const std::vector<double>& hi, Interval* at_mid) override {
    const IntervalGrad F = gradient_over(lo, hi);
    if (at_mid) {
      std::vector<double> c(n_);
      for (int i = 0; i < n_; ++i) c[i] = lo[i] + 0.5 * (hi[i] - lo[i]);
      *at_mid = at_point(c);
    }
    smear_.assign(n_, 0.0);
    for (int i = 0; i < n_ && i < F.dim; ++i)
      smear_[i] = std::max(std::fabs(F.g[i].lo()), std::fabs(F.g[i].hi())) * (hi[i] - lo[i]);
    bool lower_at_vertex = false, upper_at_vertex = false;
    Interval ends(face_form(F, lo, hi, false, lower_at_vertex).lo(), face_form(F, lo, hi, true, upper_at_vertex).hi()), out;
    if (!intersect(ends, F.v, out)) out = hull(ends, F.v);  // both contain the range; disjoint would be a bug: stay safe
    // The Taylor model can only tighten the ends that decide |F|'s bound (the upper end where F
    // is positive, the lower where negative), and not an end taken at a vertex (F there, exact
    // up to rounding), nor a box the search closes anyway.
    const bool upper_decides = out.hi() > 0, lower_decides = out.lo() < 0;
    if ((!upper_decides || upper_at_vertex) && (!lower_decides || lower_at_vertex)) return out;
    if (std::max(std::fabs(out.lo()), std::fabs(out.hi())) <= enough_ || !in_one_piece(lo, hi)) return out;
    Interval both;
    if (intersect(out, model_over(lo, hi).range(), both)) out = both;  // both contain the range
    return out;
  }

  void enough_below(double level) override { enough_ = level; }

  // Every level's argument stays in one polynomial piece over the box: no breakpoint strictly
  // inside (lo_i, hi_i) (breakpoints enclosed outward), and the center strictly inside, so that
  // the Taylor model's jets, which choose the piece by the center, choose that piece.
  bool in_one_piece(const std::vector<double>& lo, const std::vector<double>& hi) const {
    for (int i = 0; i < n_; ++i) {
      if (lo[i] == hi[i]) continue;
      const double c = lo[i] + 0.5 * (hi[i] - lo[i]);
      if (!(lo[i] < c && c < hi[i])) return false;
      for (const Interval& b : breakpoints_[i])
        if (b.hi() > lo[i] && b.lo() < hi[i]) return false;
    }
    return true;
  }

  // A second-order Taylor model of F_j over the box (interval/taylor_model.h), the variables
  // w_i = c_i + h_i t_i, t_i in [-1, 1], covering the box. Precondition: in_one_piece.
  TaylorModel2 model_over(const std::vector<double>& lo, const std::vector<double>& hi) {
    std::vector<TaylorModel2> w(n_), x(n_);
    for (int i = 0; i < n_; ++i) {
      double c = lo[i] + 0.5 * (hi[i] - lo[i]);
      double h = WidenedRounding::succ(std::max(hi[i] - c, c - lo[i]));
      w[i] = TaylorModel2::variable(c, h, i, n_);
    }
    arguments_to_r(f_, sat_tm_, w.data(), x.data());
    std::vector<TaylorModel2> D(order_ + 1);
    tm_.derivatives_at_arguments(x.data(), w.data(), D.data());
    return D[order_];
  }

  // F_j and its gradient over the box (the jets on IntervalGrad, w_i seeded by e_i).
  IntervalGrad gradient_over(const std::vector<double>& lo, const std::vector<double>& hi) {
    std::vector<IntervalGrad> w(n_), x(n_);
    for (int i = 0; i < n_; ++i) w[i] = IntervalGrad::variable(Interval(lo[i], hi[i]), i, n_);
    arguments_to_r(f_, sat_grad_, w.data(), x.data());
    std::vector<IntervalGrad> D(order_ + 1);
    grad_.derivatives_at_arguments(x.data(), w.data(), D.data());
    return D[order_];
  }

  // The mean-value form over the face of the box where F is largest (upper) or smallest, F
  // the jet over the whole box: where F.g[i] excludes 0, F is monotone in w_i over the box,
  // so its max is on the face w_i = hi_i (rising) or lo_i (falling), its min on the opposite
  // one (all such coordinates at once: move them one by one). The form's upper (lower) end
  // then bounds F over the whole box; the gradient recomputed over the face is narrower, and
  // the center is Baumann's for that end.
  Interval face_form(const IntervalGrad& F, const std::vector<double>& lo, const std::vector<double>& hi, bool upper,
                     bool& at_vertex) {
    std::vector<double> flo = lo, fhi = hi;
    // A coordinate is pinned only when the gradient's distance from 0 times the width is more
    // than 2^-20 of F's scale over the box, so that the checker's gradient (other rounding)
    // excludes 0 too (check/chain_jets.cpp pins wherever its own excludes 0; pinning more
    // only tightens).
    double scale = std::max(std::fabs(F.v.lo()), std::fabs(F.v.hi()));
    for (int i = 0; i < n_ && i < F.dim; ++i) scale += std::max(std::fabs(F.g[i].lo()), std::fabs(F.g[i].hi())) * (hi[i] - lo[i]);
    const double margin = std::ldexp(scale, -20);
    bool pinned = false;
    at_vertex = true;
    for (int i = 0; i < n_; ++i) {
      const double w = hi[i] - lo[i];
      const bool rising = i < F.dim && F.g[i].lo() * w > margin, falling = i < F.dim && -F.g[i].hi() * w > margin;
      if (!rising && !falling) {
        at_vertex = at_vertex && w == 0;
        continue;
      }
      flo[i] = fhi[i] = rising == upper ? hi[i] : lo[i];
      pinned = true;
    }
    const IntervalGrad G = pinned ? gradient_over(flo, fhi) : F;
    std::vector<double> c(n_);
    for (int i = 0; i < n_; ++i) {
      Interval g = i < G.dim ? G.g[i] : Interval(0.0);
      c[i] = upper ? baumann_center(fhi[i], flo[i], g.lo(), g.hi()) : baumann_center(flo[i], fhi[i], g.lo(), g.hi());
    }
    Interval mv = mean_value(G, flo, fhi, c), out;
    if (!intersect(mv, G.v, out)) out = hull(mv, G.v);  // both contain F over the face
    return out;
  }

  // F(center) + sum_i G_i (W_i - center_i): contains F over the box for every center in it.
  Interval mean_value(const IntervalGrad& F, const std::vector<double>& lo, const std::vector<double>& hi,
                      const std::vector<double>& center) {
    Interval mv = at_point(center);
    for (int i = 0; i < n_ && i < F.dim; ++i) mv += F.g[i] * (Interval(lo[i], hi[i]) - Interval(center[i]));
    return mv;
  }

  bool last_smear(std::vector<double>& smear) const override {
    smear = smear_;
    return !smear_.empty();
  }

  Interval at_point(const std::vector<double>& v) override {
    std::vector<Interval> w(v.begin(), v.end()), x(n_), D(order_ + 1);
    arguments_to_r(f_, sat_, w.data(), x.data());
    point_.derivatives_at_arguments(x.data(), w.data(), D.data());
    return D[order_];
  }

 private:
  const ChainFeedback& f_;
  int order_;
  JetEvaluator<IntervalGrad> grad_;
  JetEvaluator<Interval> point_;
  JetEvaluator<TaylorModel2> tm_;
  int n_;
  std::vector<SaturationJet<IntervalGrad>> sat_grad_;
  std::vector<SaturationJet<Interval>> sat_;
  std::vector<SaturationJet<TaylorModel2>> sat_tm_;
  std::vector<std::vector<Interval>> breakpoints_;  // per level
  double enough_ = -1;  // enclosures of magnitude <= this are not refined (enough_below)
  std::vector<double> smear_;
};
}  // namespace

ChainTightObjective::ChainTightObjective(const ChainFeedback& f, const std::vector<Rational>& S_sigma, int p, int order)
    : box_(f, S_sigma), f_(f), loop_(chain_closed_loop(f, p)), argument_loop_(in_argument_coordinates(loop_, f)),
      order_(order) {
  if (f.n > IntervalGrad::kMaxDim)
    throw InputError("n", "is " + std::to_string(f.n) + ": tight bounds (the branch-and-bound) support chains of at most " +
                              std::to_string(IntervalGrad::kMaxDim) + " integrators; the recursion's certificate has no such limit");
  for (const Rational& s : S_sigma) hi_.push_back(Interval::enclose(s).hi());
}

std::vector<double> ChainTightObjective::lower() const {
  std::vector<double> lo;
  for (double h : hi_) lo.push_back(-h);
  return lo;
}
std::vector<double> ChainTightObjective::upper() const { return hi_; }

std::unique_ptr<TightEvaluator> ChainTightObjective::evaluator() const {
  return std::make_unique<ChainTightEvaluator>(f_, argument_loop_, order_);
}

std::optional<TaylorModel2> ChainTightObjective::taylor_model(const std::vector<double>& lo, const std::vector<double>& hi) const {
  ChainTightEvaluator ev(f_, argument_loop_, order_);
  if (!ev.in_one_piece(lo, hi)) return std::nullopt;
  return ev.model_over(lo, hi);
}

std::vector<std::vector<double>> ChainTightObjective::breakpoints() const {
  std::vector<std::vector<double>> out;
  for (const auto& sigma : f_.sigma) {
    std::vector<double> b;
    for (const auto& pc : sigma.pieces())
      for (double d : {pc.from.get_d(), -pc.from.get_d()}) b.push_back(d);
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
    out.push_back(b);
  }
  return out;
}

std::vector<Rational> ChainTightObjective::state(const std::vector<double>& w) const {
  std::vector<Rational> wq(w.begin(), w.end()), x(w.size());
  box_.to_state(wq.data(), x.data());
  return x;
}

ExactValue ChainTightObjective::exact(const std::vector<double>& w) const {
  JetEvaluator<Rational> jet(loop_, order_);
  return jet.derivatives(state(w))[order_];
}

}  // namespace pbound
