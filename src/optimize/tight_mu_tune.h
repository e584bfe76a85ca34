#pragma once
// `tune --tight --free mu_max`: also choose mu_1^max..mu_{n-1}^max within the paper's
// constraints (Section 3.1: mu_{n-1}^max < 1/2, mu_i^max < L_{mu_{i+1}}/2) to make the tight
// lambda smallest. The constraints are a box in t in (0, 1)^(n-1):
//   mu_{n-1}^max = t_{n-1} / 2,   mu_i^max = t_i L_{mu_{i+1}} / 2,
// searched derivative-free (NLopt COBYLA, deterministic) with every candidate judged by a full
// tight tuning of lambda (optimize/tight_tune.h). Each candidate's lambda is certified, so the
// best one is too, whatever the search does.
#include <vector>

#include "optimize/tight_tune.h"

namespace pbound {

struct MuTuneResult {
  std::vector<Rational> spec_mu, mu;  // the spec's (or default) mu^max, and the best found
  TightTuneResult at_spec, best;      // the tight tuning at each
  int candidates = 0;                 // designs judged (the spec's included)
};

MuTuneResult tune_mu_tight(const ChainProblem& problem, const TightRequest& req, double bracket, int max_candidates);

}  // namespace pbound
