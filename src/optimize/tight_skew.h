#pragma once
// The tight-bound objective for skew-symmetric systems (Theorem 2): U^(j) as the exact
// polynomial P_j(w, tau) of the hemisphere field (certify/hemisphere_field.h) at a given beta,
// maximized over the closed hemisphere H = {|w|^2 + tau^2 = 1, tau in [0, 1]} (2 alpha - 1 an
// integer, i.e. q = 1). Every state is a point of H with tau > 0 and U^(j)(x) = P_j(w, tau);
// the boundary tau = 0 is |x| = infinity, where P_j is the limit of U^(j) along rays, so
// sup over states = max over H (P_j is continuous and the states are dense in H). See
// docs/tight-bounds.md.
//
// Search variables: v = (w_1..w_n, tau) in the box [-1, 1]^n x [0, 1]. A box whose interval of
// |w|^2 + tau^2 misses 1 holds no point of H: its enclosure is reported as [0, 0] (a bound over
// the empty set), so it is closed at once. Otherwise the enclosure is the mean-value form of
// P_j over the box with the exact partial derivatives enclosed by interval evaluation. Points:
// v is projected onto H (tau = sqrt(1 - |w|^2), rigorous), and the exact value is taken at a
// rational point of H near it (inverse stereographic projection of a rational point), which
// is a state unless tau = 0 (then a limit at infinity).
#include "certify/skew_certificate.h"
#include "optimize/tight_objective.h"

namespace pbound {

class SkewTightObjective : public TightObjective {
 public:
  // Throws InputError("alpha", ...) unless 2 alpha - 1 is an integer.
  SkewTightObjective(const SkewCertificate& cert, const Rational& beta, int order);
  int dim() const override { return n_ + 1; }
  std::vector<double> lower() const override;
  std::vector<double> upper() const override;
  std::unique_ptr<TightEvaluator> evaluator() const override;
  Rational exact(const std::vector<double>& v) const override;
  // The state x = w / tau at the rational hemisphere point near v; empty when tau = 0.
  std::vector<Rational> state(const std::vector<double>& v) const override;
  // The rational point of H used for v.
  std::vector<Rational> hemisphere_point(const std::vector<double>& v) const;

  struct Term {
    Interval c;
    std::vector<int> e;
  };
  using Poly = std::vector<Term>;

 private:
  int n_, order_;
  MPoly P_;               // at beta, coefficients constant
  Rational beta_;
  Poly poly_;             // P_j with interval coefficients
  std::vector<Poly> grad_;  // its partial derivatives
};

}  // namespace pbound
