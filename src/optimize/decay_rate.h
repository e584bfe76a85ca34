#pragma once
// What a gain buys: the local decay rate of the closed loop, -max Re(eig) of its linearization
// at the origin (every saturation in its linear zone). Floating point (Eigen), for display
// beside a tuned design only: it is not part of any certificate.
#include "certify/chain_feedback.h"
#include "certify/skew_problem.h"

namespace pbound {

// Chains: x' = J x + e_n g'x with g the gradient of nu at 0 (exact, then eigenvalues in double).
double chain_decay_rate(const ChainFeedback& f);
// Skew systems: x' = (A - beta b (D b)') x, D the metric (identity when empty).
double skew_decay_rate(const SkewProblem& problem, const Rational& beta);

}  // namespace pbound
