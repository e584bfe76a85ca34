#pragma once
// Tuning a Case 2 plant (docs/lti.md) by its local decay rate over the whole feedback family
//   nu(x2) = -beta (B2'Q x2) / (1 + x2'Q x2)^alpha,   Q = Q(theta) any invariant form > 0,
// written in the coordinate-free Krylov frame (certify/lti_transform.h, use_invariant_form), so
// that the same plant in any coordinates gets the same design.
//
// Why two stages. The linearization at 0 is A2 - B2 k' with k' = beta B2'Q(theta): it depends
// on gamma = beta theta only. Along gamma fixed, x2 = y / sqrt(c) with Q = c Q' maps the loop at
// (beta, theta) to one whose U^(j) are those at (c beta, theta / c) divided by sqrt(c): every
// bound scales like sqrt(beta). So
//  1. (linear stage) gamma maximizes the decay rate of the linearization over the family (the
//     stable factor's rate caps it; when the cap binds, the smallest gain that reaches it), a
//     problem on matrices only, searched in double over one positive scale per frequency;
//  2. (scale stage) beta is the largest gain whose certificate holds at theta = gamma / beta,
//     bracketed by judging certificates (the scaling only predicts where to look: every verdict
//     is a certificate's). This is the design that uses the bounds R_j fully at that decay rate.
// The decay rate a design claims is an exact enclosure (optimize/decay_rate.h).
#include <optional>
#include <vector>

#include "certify/lti_certificate.h"
#include "optimize/decay_rate.h"
#include "optimize/tight_certify.h"

namespace pbound {

struct FormTuneResult {
  TightStatus status = TightStatus::Undecided;  // CERTIFIED: a design was certified
  std::vector<Rational> theta;       // (out) the design's invariant_form (Krylov frame)
  Rational beta;                     // (out) the design's gain, certified at theta
  std::vector<Rational> gamma;       // (out) beta * theta: the linearization's gains
  DecayEnclosure decay;              // (out) the plant loop's local decay rate at the design, exact
  double family_optimum = 0;         // (out) the linear stage's best rate (double), capped
  bool capped = false;               // (out) the stable factor's rate is the binding one
  std::optional<Rational> refuted;   // (out) a larger beta (same gamma) whose certificate fails
  std::optional<TightOrder> refuting;  // (out) tight: its VIOLATED order (witness in x), if any
  std::vector<TightOrder> orders;      // (out) tight: the verdicts at the design
  std::vector<SkewVerdict> verdicts;   // (out) recursion: the hemisphere certificate's at the design
  bool stopped_by_budget = false;
  int designs = 0;                   // (out) certificates judged in the scale stage
  double seconds = 0;
};

// problem: a parsed lti spec in Case 2 (its R, alpha; its beta and form are replaced).
// tight: judge designs by tight certificates (decision mode); none: by the hemisphere
// certificate. bracket: the scale stage's relative width (refuted <= beta (1 + bracket)).
// Throws InputError("objective", ...) when the problem is not Case 2.
FormTuneResult tune_invariant_form(const LtiProblem& problem, const std::optional<TightRequest>& tight, double bracket);

// The reduced (skew) problem of a Case 2 reduction re-framed on invariant_form theta, with the
// lti problem's R and alpha and the gain beta: what `certify` runs on a spec with those keys.
SkewProblem framed_skew_problem(const LtiProblem& problem, const std::vector<Rational>& theta, const Rational& beta,
                                LtiReduction* framed = nullptr);

}  // namespace pbound
