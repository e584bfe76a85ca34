#pragma once
// Tight certificates for integrator chains: for each order j = 1..p, max |F_j| over the
// ChainBox enclosed by branch-and-bound (optimize/branch_and_bound.h), and a three-valued
// verdict against R_j:
//   CERTIFIED  the proven upper bound is <= R_j;
//   VIOLATED   a state with |F_j| > R_j, confirmed by exact rational jets;
//   UNDECIDED  the budget ran out with lower <= R_j < upper.
// And tuning on these verdicts: the smallest lambda >= 1 with every order CERTIFIED, as a
// bracket [refuted, certified] (optimize/tight_tune.h).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "certify/chain_certificate.h"
#include "certify/skew_certificate.h"
#include "optimize/branch_and_bound.h"
#include "optimize/exact_bounds.h"
#include "optimize/shard.h"

namespace pbound {

enum class TightStatus { Certified, Violated, Undecided };
std::string status_name(TightStatus s);  // "CERTIFIED", "VIOLATED", "UNDECIDED"

struct TightOrder {
  int order = 0;
  Rational R;
  TightStatus status = TightStatus::Undecided;  // the branch-and-bound's own verdict (what proof logs record)
  BnbResult bnb;
  std::vector<Rational> witness_state;  // original coordinates, exact (empty: a limit at infinity)
  std::vector<Rational> witness_point;  // skew systems: the exact hemisphere point (w, tau)
  // The exact certificate's bound at the same gain (exact_bounds.h), when the problem has one:
  // both bounds are proven, so the verdict (combined_status) uses the better one.
  std::optional<ExactOrderBound> exact;
  bool searched = true;      // false: decide_only and the exact bound already holds, no search ran
  double seconds = 0;        // wall time of this order (search and refinement)
  // Before the refinement towards the verdict (an order at its gap that still straddles R_j):
  // the proven bound and boxes then, so that the progress the refinement made is measured.
  std::optional<Rational> upper_at_gap;
  long boxes_at_gap = 0;
};

// The verdict from both proven bounds: CERTIFIED when the search's upper bound or the exact
// certificate's is <= R_j, VIOLATED on an exact witness above R_j, else UNDECIDED.
TightStatus combined_status(const TightOrder& t);
// The best proven upper bound: min(search, exact certificate).
Rational combined_upper(const TightOrder& t);

struct TightRequest {
  BnbOptions bnb;             // gap, budgets, threads, cover recording, shard box
  long seed_evals = 3000;     // sup-search evaluations per order that seed the lower bound (0: none)
  bool decide_only = false;   // stop at the verdict (tuning) instead of at the gap
  std::optional<Shard> shard;       // certify one slab of the domain only
  bool stop_at_violation = false;  // skip the orders after a VIOLATED one (tuning)
  // Progress of each order's search (bnb.progress_seconds apart): `what` names it ("U^(2)",
  // after progress_label, which tuning sets to the gain being judged).
  std::function<void(const std::string& what, const BnbProgress&)> progress;
  std::string progress_label;
};

// The chain feedback at `lambda` for the problem's saturations, mu^max and R_0.
ChainFeedback chain_feedback_at(const ChainCertificate& cert, const Rational& lambda);
// S_{sigma_i}, i = 1..n.
std::vector<Rational> saturation_ends(const ChainCertificate& cert);

// Every order 1..p of the feedback f, each against bound_for_order(problem, j).
std::vector<TightOrder> tight_chain_orders(const ChainCertificate& cert, const ChainFeedback& f,
                                           const TightRequest& req);

// Skew-symmetric systems: every order 0..p (the amplitude is not bounded by construction
// here) at gain beta, over the closed hemisphere (optimize/tight_skew.h), against R_j.
std::vector<TightOrder> tight_skew_orders(const SkewCertificate& cert, const Rational& beta, const TightRequest& req);

// By combined_status: CERTIFIED when all are, VIOLATED when one is, UNDECIDED otherwise.
TightStatus overall(const std::vector<TightOrder>& orders);

}  // namespace pbound
