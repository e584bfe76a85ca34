#pragma once
// What a gain buys: the local decay rate of the closed loop, -max Re(eig) of its linearization
// at the origin (every saturation in its linear zone). Floating point (Eigen), for display
// beside a tuned design only: it is not part of any certificate.
#include "certify/chain_feedback.h"
#include "certify/skew_problem.h"
#include "exact/poly.h"

namespace pbound {

// Chains: x' = J x + e_n g'x with g the gradient of nu at 0 (exact, then eigenvalues in double).
double chain_decay_rate(const ChainFeedback& f);
// Skew systems: x' = (A - beta b (D b)') x, D the metric (identity when empty).
double skew_decay_rate(const SkewProblem& problem, const Rational& beta);
// -max Re of the roots of p (degree >= 1; +inf for a constant): the stable factor of an LTI
// system, whose eigenvalues the closed loop keeps (a cascade: docs/lti.md), so an LTI loop's
// rate is the min of this and the reduced system's.
double polynomial_decay_rate(const QPoly& p);

}  // namespace pbound
