#pragma once
// The tight-bound objective for skew-symmetric systems (Theorem 2): U^(j) as the exact
// polynomial P_j(w, tau) of the hemisphere field (certify/hemisphere_field.h) at a given beta,
// maximized over the closed hemisphere H = {|w|^2 + tau^(2q) = 1, tau in [0, 1]}, where
// 2 alpha - 1 = m/q in lowest terms. Every state is a point of H with tau > 0 and
// U^(j)(x) = P_j(w, tau); the boundary tau = 0 is |x| = infinity, where P_j is the limit of
// U^(j) along rays, so sup over states = max over H (P_j is continuous and the states are
// dense in H). See docs/tight-bounds.md. With a diagonal metric D (lti specs, Case 2) every
// |.|^2 below is |.|_D^2 and the box of w_i is [-c_i, c_i], c_i >= 1/sqrt(D_i) (docs/lti.md, 6).
//
// Search variables: v = (w_1..w_n, tau) in the box [-1, 1]^n x [0, 1]. A box whose interval of
// |w|^2 + tau^(2q) misses 1 holds no point of H: its enclosure is reported as [0, 0] (a bound
// over the empty set), so it is closed at once. Otherwise the enclosure is the mean-value form
// of P_j, with the exact partial derivatives enclosed by interval evaluation, over the box
// narrowed to H (narrow_to_hemisphere, below), which the leaf's fact records.
// Points: v is projected onto H along tau (tau = (1 - |w|^2)^(1/(2q)), rigorous), and the exact
// value is taken at an exact point of H near it (point()):
//   q = 1: a rational point of H (inverse stereographic projection of a dyadic point), a state
//          unless tau = 0 (then a limit at infinity); the value is rational;
//   q > 1: the dyadic state x nearest w / tau^q, with tau = (1 + |x|^2)^(-1/(2q)) the root of
//          G t^(2q) - 1 (G = 1 + |x|^2) and w = x tau^q, so the value P_j(x t^q, t) at t = tau
//          is a rational polynomial at an algebraic number (exact/exact_value.h); at infinity
//          (|w| >= 1) a rational point (w, 0) of H (stereographic projection on |w| = 1).
#include <optional>

#include "certify/skew_certificate.h"
#include "exact/real_roots.h"
#include "optimize/tight_objective.h"

namespace pbound {

// The box [lo, hi] of (w_1..w_n, tau) narrowed to a box inside it that holds every point of it
// on the hemisphere |w|_D^2 + tau^(2q) = 1 (D: the metric's weights, enclosed; one per w_i): on H
// each term D_i w_i^2 (and tau^(2q)) is 1 minus the others, so |w_i| (and tau) lies between the
// roots of 1 minus the others' range (outward rounded; two passes). An end it moves lies one
// double beyond that root, so each slab it cuts off the box misses H even closed, which a
// checker proves exactly (rule tight.skew.leaf). nullopt when the box holds no point of H.
std::optional<std::pair<std::vector<double>, std::vector<double>>> narrow_to_hemisphere(
    const std::vector<double>& lo, const std::vector<double>& hi, int q, const std::vector<Interval>& D);

// The exact point of the closed hemisphere that a search point stands for.
struct SkewPoint {
  std::vector<Rational> x;        // its state, exactly (empty: a point at infinity, tau = 0)
  std::vector<Rational> w_tau;    // (w, tau), when rational (always for q = 1 and at infinity)
  std::optional<RealRoot> tau;    // q > 1 with a finite state: tau, the root of G t^(2q) - 1 in (0, 1]
};

class SkewTightObjective : public TightObjective {
 public:
  // With a diagonal metric D (skew_problem.h; from lti specs, Case 2) the hemisphere is
  // |w|_D^2 + tau^(2q) = 1, the box of w_i is [-c_i, c_i] with c_i >= 1/sqrt(D_i) (exactly
  // checked), the emptiness test weighs w_i^2 by D_i, the rational points (q = 1) are those of
  // the stereographic projection in the metric, G = 1 + |x|_D^2 (q > 1).
  SkewTightObjective(const SkewCertificate& cert, const Rational& beta, int order);
  int dim() const override { return n_ + 1; }
  std::vector<double> lower() const override;
  std::vector<double> upper() const override;
  std::unique_ptr<TightEvaluator> evaluator() const override;
  ExactValue exact(const std::vector<double>& v) const override;
  // The state of point(v); empty at infinity.
  std::vector<Rational> state(const std::vector<double>& v) const override;
  SkewPoint point(const std::vector<double>& v) const;
  // point(v).w_tau: the rational point of H used for v (empty when tau is irrational).
  std::vector<Rational> hemisphere_point(const std::vector<double>& v) const;

  struct Term {
    Interval c;
    std::vector<int> e;
  };
  using Poly = std::vector<Term>;

 private:
  int n_, q_, order_;
  MPoly P_;               // at beta, coefficients constant
  Rational beta_;
  Poly poly_;             // P_j with interval coefficients
  std::vector<Poly> grad_;  // its partial derivatives
  std::vector<Rational> D_;        // the metric's weights (1 for the Euclidean metric)
  std::vector<Interval> Dbox_;     // enclosed
  std::vector<double> half_width_;  // of the box of each w_i: >= 1/sqrt(D_i)
};

}  // namespace pbound
