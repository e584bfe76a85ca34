#pragma once
// Tight certificates for LTI specs (docs/lti.md, "Tight bounds"): the tight certificate of the
// reduced system, whose bounds are exactly those of the original system. Along every trajectory
// of the original closed loop U(t) = nu_c(z(t)) with z = M x a trajectory of the reduced closed
// loop, whatever the stable part does, and M is onto; so sup over states of |U^(j)| is the same
// number for both, and a witness z of the reduced system is the witness x = E z (M E = I) of
// the original one, with the same U^(j).
//
// Case 1 (integrator chain): the chain's tight orders (optimize/tight_certify.h). Case 2
// (skew-symmetric in the rational metric D): the skew objective's over the hemisphere
// |w|_D^2 + tau^(2q) = 1 (optimize/tight_skew.h).
#include <vector>

#include "certify/lti_certificate.h"
#include "optimize/tight_certify.h"
#include "optimize/tight_tune.h"

namespace pbound {

// x = E z: the state of the original system with certified coordinates z (empty stays empty:
// a witness at infinity).
std::vector<Rational> lti_state(const LtiReduction& reduction, const std::vector<Rational>& z);

// The orders of the reduced system at the certificate's gain, witnesses in its own coordinates z
// (what the reduced system's tight proof facts record).
std::vector<TightOrder> lti_reduced_orders(const LtiCertificate& cert, const TightRequest& req);
// The same with the witnesses mapped to x = E z.
std::vector<TightOrder> lti_tight_orders(const LtiCertificate& cert, const TightRequest& req);
void lift_witnesses(const LtiReduction& reduction, std::vector<TightOrder>& orders);

// A tuning result of the reduced system (tune_chain_tight, tune_mu_tight, tune_skew_tight) with
// its witnesses mapped to x = E z; the gains and bounds are the original system's as they are.
void lift_witnesses(const LtiReduction& reduction, TightTuneResult& result);

}  // namespace pbound
