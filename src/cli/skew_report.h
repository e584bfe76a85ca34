#pragma once
// Rendering of a skew-symmetric certificate (Theorem 2): human-readable text, the --json
// object, and the `pbound certify` entry point for specs of type "skew_symmetric".
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "certify/skew_certificate.h"

namespace pbound {

nlohmann::json skew_report_json(const SkewCertificate& cert);
// "c0 + c1 var + c2 var^2 ..." with the coefficients rounded up (8 digits); zero terms omitted.
std::string poly_decimal(const QPoly& P, const std::string& var);
void print_skew_report(std::ostream& out, const SkewCertificate& cert);

}  // namespace pbound
