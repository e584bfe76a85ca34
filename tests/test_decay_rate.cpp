// The local decay rate shown beside tuned designs: -max Re(eig) of the closed loop linearized at 0.
#include <gtest/gtest.h>

#include "certify/chain_certificate.h"
#include "optimize/decay_rate.h"
#include "catalog/examples.h"
#include "test_support.h"

using pbound::testing::q;

TEST(DecayRate, OscillatorDampedByBetaDecaysAtHalfBeta) {
  // x1' = 5 x2, x2' = -5 x1 - beta x2: eigenvalues -beta/2 +- i sqrt(25 - beta^2/4).
  pbound::SkewProblem pr = pbound::paper_harmonic_oscillator();
  for (auto beta : {q(1, 10), q(7, 20), q(2)}) EXPECT_NEAR(pbound::skew_decay_rate(pr, beta), beta.get_d() / 2, 1e-12);
}

TEST(DecayRate, ChainLinearizationIsHurwitzAndSlowsAsLambdaGrows) {
  // Theorem 1's feedback is linear near 0 and stabilizing, and a larger lambda is a smaller gain.
  pbound::ChainCertificate c = pbound::chain_certificate(pbound::paper_triple_integrator());
  const auto& pr = c.problem;
  double previous = 1e300;
  for (auto lambda : {q(1), q(13, 2), q(18), q(100)}) {
    double d = pbound::chain_decay_rate(pbound::chain_feedback(pr.sigma, c.constants.sigma, pr.mu_max, pr.R[0], lambda));
    EXPECT_GT(d, 0) << "lambda = " << lambda;
    EXPECT_LT(d, previous) << "lambda = " << lambda;
    previous = d;
  }
}
