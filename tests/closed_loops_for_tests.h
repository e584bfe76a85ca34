#pragma once
// The paper's closed loops (Section 4), built from the files in examples/, for the jet and
// measure tests.
#include "certify/chain_feedback.h"
#include "numeric/closed_loop.h"
#include "input/spec.h"
#include "test_support.h"

namespace pbound::testing {

inline ChainFeedback paper_chain_feedback(const Rational& lambda) {
  ChainProblem pr = parse_chain_problem(load_spec_file(source_path("examples/triple_integrator.json")));
  std::vector<SaturationParams> params;
  for (const Saturation& s : pr.sigma) params.push_back(check_membership(s, pr.p, "sigma").params);
  return chain_feedback(pr.sigma, params, pr.mu_max, pr.R[0], lambda);
}

inline ClosedLoop paper_triple_loop(const Rational& lambda = q(13, 2)) {
  return chain_closed_loop(paper_chain_feedback(lambda), 2);
}

inline SkewProblem paper_oscillator_problem() {
  return parse_skew_problem(load_spec_file(source_path("examples/harmonic_oscillator.json")));
}

inline ClosedLoop paper_oscillator_loop(const Rational& beta) {
  return skew_closed_loop(paper_oscillator_problem(), beta);
}

}  // namespace pbound::testing
