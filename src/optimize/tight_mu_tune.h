#pragma once
// `tune --free mu_max`: also choose mu_1^max..mu_{n-1}^max within the paper's constraints
// (Section 3.1: mu_{n-1}^max < 1/2, mu_i^max < L_{mu_{i+1}}/2) to make a score largest (the
// local decay rate, or -lambda). The constraints are a box in t in (0, 1)^(n-1):
//   mu_{n-1}^max = t_{n-1} / 2,   mu_i^max = t_i L_{mu_{i+1}} / 2,
// searched derivative-free (NLopt COBYLA, deterministic) with every candidate judged by a full
// tuning of lambda (tight, optimize/tight_tune.h, or the recursion's lambda_min). Each
// candidate's lambda is certified, so the best one is too, whatever the search does.
#include <functional>
#include <vector>

#include "optimize/tight_tune.h"

namespace pbound {

struct MuTuneResult {
  std::vector<Rational> spec_mu, mu;  // the spec's (or default) mu^max, and the best found
  TightTuneResult at_spec, best;      // the tight tuning at each
  int candidates = 0;                 // designs judged (the spec's included)
};

// judge (in): the tuned lambda of a design (status CERTIFIED when one was certified);
// score (in): how good a certified design is, larger is better.
using MuJudge = std::function<TightTuneResult(const ChainProblem&)>;
using MuScore = std::function<double(const ChainProblem&, const TightTuneResult&)>;
MuTuneResult tune_mu(const ChainProblem& problem, const MuJudge& judge, const MuScore& score, int max_candidates);

// Tight tuning of lambda for each design, the smallest lambda best.
MuTuneResult tune_mu_tight(const ChainProblem& problem, const TightRequest& req, double bracket, int max_candidates);

}  // namespace pbound
