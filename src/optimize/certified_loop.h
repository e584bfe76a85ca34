#pragma once
// A spec's closed loop together with its certificate, at the gain the user asked for (or the
// spec's, or the best certified one): what measure, simulate, report and export all start from.
//
// The loop is in the spec's own coordinates: for an `lti` spec the plant's (A, b) with the
// feedback nu(x) = nu_c(M x) (docs/lti.md), so simulations and exported code see the plant's
// states. The certificates themselves live on the certified coordinates z = M x (the reduced
// chain or skew system); `certified_coordinates` is that loop and `lift` maps its states back.
//
// Bounds: per order the best proven bound among the certificates computed (the exact one, and
// the tight one after add_tight): both are proven upper bounds on the same sup, so the smaller
// holds. `certificate` names the one the bounds come from.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "certify/chain_certificate.h"
#include "certify/lti_certificate.h"
#include "certify/skew_certificate.h"
#include "numeric/closed_loop.h"
#include "optimize/search_domain.h"
#include "optimize/tight_certify.h"

namespace pbound {

// One order's proven bound and where it comes from.
struct OrderBound {
  Rational upper;      // a proven upper bound on sup_t |U^(j)(t)| over every trajectory
  bool holds = false;  // upper <= R_j, decided exactly (c0 beta: on the exact c0)
  std::string source;  // "construction", "recursion", "hemisphere", "tight", or "proof log" (checked)
  std::optional<Rational> lower;  // a witnessed lower bound on the same sup (tight certificates)
  TightStatus status = TightStatus::Undecided;  // CERTIFIED when holds; VIOLATED on an exact witness above R_j
};

struct CertifiedLoop {
  std::string system_type;
  ClosedLoop loop;  // the spec's coordinates
  std::string gain_name, gain_value;  // "lambda" / "beta" and its exact text; empty for failing feedbacks
  Rational gain;
  // bound[j], j = 0..p: the best proven upper bound on sup_t |U^(j)(t)| (orders[j].upper).
  // Empty for the two feedbacks the paper shows to fail: they have no certificate.
  std::vector<Rational> bound;
  std::vector<OrderBound> orders;
  std::vector<Rational> R;  // the spec's R_0..R_p (empty for failing feedbacks)
  // "recursion" (chains: Assertion 2), "hemisphere" (skew systems: Theorem 2) or "tight"
  // (branch-and-bound, combined with the exact certificate order by order); empty: none.
  std::string certificate;
  std::string certificate_note;  // how the tight bounds were obtained (computed, re-checked from a log)
  std::optional<ChainCertificate> chain;  // lti Case 1: the reduced chain's certificate
  std::optional<SkewCertificate> skew;    // lti Case 2: the reduced skew system's
  std::optional<LtiCertificate> lti;
  std::optional<SearchDomain> compact;  // where the sup lives, in the certified coordinates
  ClosedLoop certified_coordinates;     // the loop the certificates are about (= loop unless lti)
  RationalMatrix lift;                  // lti: E (x = E z, M E = I); empty: the identity
  std::vector<TightOrder> tight;        // after add_tight: the orders, witnesses in the spec's coordinates

  bool certified() const { return !orders.empty(); }
  bool all_hold() const;
};

// Parses the spec and certifies it. lambda / beta: exact text overriding the spec's gain (empty:
// the spec's, else the smallest lambda / largest beta certified). Throws InputError on bad input.
CertifiedLoop certified_loop(const nlohmann::json& spec, const std::string& lambda, const std::string& beta);

// Computes the tight certificate at the loop's gain (branch-and-bound, optimize/tight_certify.h)
// and takes, order by order, the better of it and the exact certificate. Throws InputError for
// loops without a certificate.
void add_tight(CertifiedLoop& c, const TightRequest& req);
// The two halves of add_tight, for callers that write proof logs in between: the orders with
// witnesses in the certified coordinates (what tight proof facts record), then taking them
// (witnesses lifted to the spec's coordinates).
std::vector<TightOrder> tight_orders_of(const CertifiedLoop& c, const TightRequest& req);
void set_tight(CertifiedLoop& c, std::vector<TightOrder> orders);

// Takes a proven bound for order j from elsewhere (a checked proof log): kept when better.
void add_proven_bound(CertifiedLoop& c, int j, const Rational& upper, const Rational& lower, const std::string& source);

// -max Re of the eigenvalues of the loop linearized at 0 (optimize/decay_rate.h); for lti the
// min with the stable factor's. 0 for loops without a certificate.
double local_decay_rate(const CertifiedLoop& c);

// A state of the certified coordinates as a state of the spec's (x = E z for lti).
std::vector<double> lift_state(const CertifiedLoop& c, const std::vector<double>& z);

}  // namespace pbound
