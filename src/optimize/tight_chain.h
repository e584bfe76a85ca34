#pragma once
// The tight-bound objective for integrator chains: F_j over the ChainBox of saturation
// arguments w (docs/where-the-sup-lives.md: the sup over all states equals the max over this
// box, for j <= p). The box's ends are the S_{sigma_i} rounded outward to doubles (a larger
// box only adds states, so the max over it is still the sup).
//
// Enclosure over a box W (centered / mean-value form, first order with interval gradients):
//   F(W) is contained in F(c) + sum_i G_i (W_i - c_i)  for every c in W, G = grad F(W),
// with F(c) from interval jets at the point and G from the jets run on IntervalGrad with w_i
// seeded by e_i (interval/interval_grad.h). Two refinements, both valid for any box:
//  * faces: where G_i excludes 0, F is monotone in w_i over the box, so its max lies on the
//    face w_i = hi_i (G_i > 0) or lo_i (G_i < 0) and its min on the opposite one; the upper
//    end is taken from the form over the upper face (the gradient recomputed there, narrower),
//    the lower end from the lower face;
//  * centers: on each face the center is Baumann's optimal one for that end (the face itself
//    in a monotone coordinate, elsewhere the point that balances the term's two ends).
// On the hermite chains of benchmarks/tight_scaling.sh these need 30-45% fewer boxes to a
// 1% gap than the midpoint form over the box. The ends are intersected with the natural
// interval extension (the value part of the same IntervalGrad run). The mean-value term's
// width is |G| |W| with |G - grad F(c)| = O(|W|), so the overestimation over the true range is O(|W|^2)
// (tests/test_tight.cpp measures the ratio as boxes shrink).
//
// The jets run in the coordinates r = K x (r_i = k_i'x = w_i - a_{i-1} sigma_{i-1}(w_{i-1})),
// where the loop is r' = K A K^{-1} r + K b u and the saturation arguments are r_i plus the
// inner terms. Running them on x = K^{-1} r would lose the box: K's rows grow like lambda^i
// and k_i'x recombines wide intervals of x with large cancellation (the wrapping effect).
#include <optional>

#include "certify/chain_feedback.h"
#include "numeric/closed_loop.h"
#include "interval/taylor_model.h"
#include "optimize/search_domain.h"
#include "optimize/tight_objective.h"

namespace pbound {

class ChainTightObjective : public TightObjective {
 public:
  // order: j in 1..p (0 is allowed: the amplitude). S_sigma: S of each sigma_i.
  ChainTightObjective(const ChainFeedback& f, const std::vector<Rational>& S_sigma, int p, int order);
  int dim() const override { return box_.n(); }
  std::vector<double> lower() const override;
  std::vector<double> upper() const override;
  std::unique_ptr<TightEvaluator> evaluator() const override;
  ExactValue exact(const std::vector<double>& w) const override;  // always a rational
  std::vector<Rational> state(const std::vector<double>& w) const override;
  std::vector<std::vector<double>> breakpoints() const override;
  // F_j(-w) = -F_j(w): the saturations are odd and the loop linear (docs/tight-bounds.md), so
  // the half w_n >= 0 carries the max of |F_j|.
  int odd_coordinate() const override { return box_.n() - 1; }

  // The second-order Taylor model of F_j over [lo, hi] (whose range enclose() intersects the
  // mean-value forms with), or nullopt when some level's argument crosses a breakpoint.
  std::optional<TaylorModel2> taylor_model(const std::vector<double>& lo, const std::vector<double>& hi) const;

  const ChainBox& box() const { return box_; }
  const ClosedLoop& loop() const { return loop_; }
  int order() const { return order_; }

 private:
  ChainBox box_;
  ChainFeedback f_;
  ClosedLoop loop_;      // in x (search seeds, exact values)
  ClosedLoop argument_loop_;  // in r = K x (enclosures)
  int order_;
  std::vector<double> hi_;
};

}  // namespace pbound
