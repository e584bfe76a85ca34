#pragma once
// The proof log of an LTI certificate (docs/lti.md): the system, the exact reduction to the
// certified coordinates z = M x, then the chain or skew certificate of (F, g), and the link
// between the two (the sub-certificate's system is (F, g)).
#include "certify/lti_certificate.h"
#include "proof/format/proof_log.h"

namespace pbound {

ProofLog lti_proof_log(const LtiCertificate& cert);

}  // namespace pbound
