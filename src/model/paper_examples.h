#pragma once
// The paper's worked examples (Section 4), as validated problems.
#include "certify/chain_certificate.h"
#include "model/skew_problem.h"

namespace pbound {

// Section 4.1: the triple integrator, p = 2, R = (2, 20, 18), sigma_1 = sigma_2 = sigma_3 = the
// quartic S(2) function, mu^max = (1/12, 2/5), lambda = 13/2. Same as examples/triple_integrator.json.
ChainProblem paper_triple_integrator();

// Section 4.2: the harmonic oscillator x1' = 5 x2, x2' = -5 x1 + u, alpha = 1/2, p = 1,
// R = (2, 2), no beta (certify finds the largest). Same as examples/harmonic_oscillator.json
// without its beta.
SkewProblem paper_harmonic_oscillator();

}  // namespace pbound
