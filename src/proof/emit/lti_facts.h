#pragma once
// The proof log of an LTI certificate (docs/lti.md): the system, the exact reduction to the
// certified coordinates z = M x, then the chain or skew certificate of (F, g), and the link
// between the two (the sub-certificate's system is (F, g)).
#include <vector>

#include "certify/lti_certificate.h"
#include "optimize/tight_certify.h"
#include "proof/emit/proof_log_writer.h"

namespace pbound {

ProofLog lti_proof_log(const LtiCertificate& cert);

// The tight certificate of an LTI spec (docs/lti.md, "Tight bounds"): the same lti.spec and
// lti.reduction facts, then the reduced system's tight facts (proof/emit/tight_facts.h), its
// tight.spec / tight.skew.spec linked to the reduction by lti.link. orders: the reduced
// system's, witnesses in its coordinates z (optimize/lti_tight.h, lti_reduced_orders), run with
// keep_cover. Precondition for Case 2: D = I (no metric), as tight_skew_facts requires.
ProofLog lti_tight_proof_log(const LtiCertificate& cert, const TightRequest& req, const std::vector<TightOrder>& orders);

}  // namespace pbound
