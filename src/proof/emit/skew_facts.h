#pragma once
// The proof log of a skew-symmetric certificate (Theorem 2, docs/skew-certificate.md).
#include "certify/skew_certificate.h"
#include "proof/emit/proof_log_writer.h"

namespace pbound {

ProofLog skew_proof_log(const SkewCertificate& cert);

}  // namespace pbound
