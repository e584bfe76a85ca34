#pragma once
// The smallest lambda >= 1 whose tight certificate holds at every order, as a bracket:
// `lambda` is CERTIFIED at every order (each proven by branch-and-bound), and `refuted`, at
// most a relative `bracket` below it, has an order with an exact witness |F_j| > R_j, or
// lambda is the floor 1. Bisection between a refuted and a certified gain; the certified end
// starts at the recursion's lambda_min (certified by Assertion 2, hence by the tight bound
// whenever the budget suffices). The certified region need not be an interval in lambda:
// what is returned is exactly what was proven, a certified gain and a refuted neighbour.
#include <optional>
#include <vector>

#include "optimize/tight_certify.h"

namespace pbound {

struct TightTuneResult {
  TightStatus status = TightStatus::Undecided;  // CERTIFIED: a certified gain was found
  Rational gain;                     // lambda or beta, certified at every order
  std::vector<TightOrder> orders;    // the verdicts at lambda
  bool at_floor = false;             // lambda = 1: nothing more aggressive is allowed
  std::optional<Rational> refuted;   // a more aggressive gain with a violated order
  std::optional<TightOrder> refuting;  // that order, its witness and exact value
  bool bracket_reached = false;
  bool stopped_by_budget = false;    // the run's deadline (TightRequest::bnb.deadline) ended the bisection early
  int steps = 0;                     // gains judged
  double seconds = 0;
};

// Tuning needs verdicts only: each order stops at its verdict, and the orders after a VIOLATED
// one are skipped.
TightRequest decision_request(const TightRequest& request);

// bracket: relative width (refuted >= lambda (1 - bracket)).
TightTuneResult tune_chain_tight(const ChainCertificate& cert, const TightRequest& req, double bracket);

// Skew-symmetric systems: the largest beta with every order 0..p CERTIFIED, bracketed by a
// refuted beta at most a relative `bracket` above it. The certified end starts at the hemisphere
// certificate's beta_max; the refuted end is found by doubling.
TightTuneResult tune_skew_tight(const SkewCertificate& cert, const TightRequest& req, double bracket);

}  // namespace pbound
