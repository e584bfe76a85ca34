#pragma once
// Rendering of an LTI certificate (certify/lti_certificate.h) and the `pbound certify` entry
// point for specs of type "lti".
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "certify/lti_certificate.h"

namespace pbound {

nlohmann::json lti_report_json(const LtiCertificate& cert);
void print_lti_report(std::ostream& out, const LtiCertificate& cert);

// Says whose bounds the tight certificate of an lti spec gives (the reduced system's) and why
// they hold for the original system; the witnesses are shown as states x = E z.
std::string lti_reduction_note(const LtiCertificate& cert);

}  // namespace pbound
