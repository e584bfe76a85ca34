#pragma once
// Rendering of a chain certificate: human-readable text and the --json object.
#include <nlohmann/json.hpp>
#include <ostream>

#include "certify/chain_certificate.h"

namespace pbound {

nlohmann::json chain_report_json(const ChainCertificate& cert);
void print_chain_report(std::ostream& out, const ChainCertificate& cert);

}  // namespace pbound
