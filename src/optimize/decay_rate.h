#pragma once
// What a gain buys: the local decay rate of the closed loop, -max Re(eig) of its linearization
// at the origin (every saturation in its linear zone). The double versions (Eigen) steer the
// tuning; decay_rate_enclosure brackets the value a design claims, exactly.
#include <Eigen/Core>

#include "certify/chain_feedback.h"
#include "certify/skew_problem.h"
#include "exact/linear_algebra.h"
#include "exact/poly.h"

namespace pbound {

// -max Re(eig(M)) in double (-inf when Eigen fails), and a rational matrix in double.
double spectral_decay(const Eigen::MatrixXd& M);
Eigen::MatrixXd to_eigen(const RationalMatrix& A);

// The linearizations at 0, exact: chains x' = (J + e_n g') x, g the gradient of nu at 0;
// skew systems x' = (A - beta b (D b)') x.
RationalMatrix chain_linearization(const ChainFeedback& f);
RationalMatrix skew_linearization(const SkewProblem& problem, const Rational& beta);

// lower < -max Re(root of p) <= upper, with upper - lower <= rel_width * max(|upper|, 2^-40):
// p(s - a) is Hurwitz exactly when every root has Re < -a (Routh, exact), so each end is
// decided exactly; the ends are dyadic. Precondition: degree(p) >= 1, rel_width > 0.
struct DecayEnclosure {
  Rational lower, upper;
};
DecayEnclosure polynomial_decay_enclosure(const QPoly& p, double rel_width = 1e-9);
// The same for the eigenvalues of M (its characteristic polynomial).
DecayEnclosure decay_rate_enclosure(const RationalMatrix& M, double rel_width = 1e-9);

// Chains: x' = J x + e_n g'x with g the gradient of nu at 0 (exact, then eigenvalues in double).
double chain_decay_rate(const ChainFeedback& f);
// Skew systems: x' = (A - beta b (D b)') x, D the metric (identity when empty).
double skew_decay_rate(const SkewProblem& problem, const Rational& beta);
// -max Re of the roots of p (degree >= 1; +inf for a constant; from the exact enclosure when
// the coefficients leave the doubles): the stable factor of an LTI system, whose eigenvalues the closed loop keeps (a cascade: docs/lti.md), so an LTI loop's
// rate is the min of this and the reduced system's.
double polynomial_decay_rate(const QPoly& p);

}  // namespace pbound
