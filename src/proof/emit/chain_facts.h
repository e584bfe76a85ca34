#pragma once
// The proof log of a chain certificate (Theorem 1): one fact per constant, bound polynomial,
// threshold and verdict, with the rule ids of proof/format/rules.h and the exact data the
// checker re-derives them from.
#include "certify/chain_certificate.h"
#include "proof/emit/proof_log_writer.h"

namespace pbound {

ProofLog chain_proof_log(const ChainCertificate& cert);

}  // namespace pbound
