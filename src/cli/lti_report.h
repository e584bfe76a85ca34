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

struct LtiCertifyOptions {
  std::string lambda, beta, proof_log;  // --lambda (Case 1) or --beta (Case 2); empty: none
  bool json = false, paper_min_R = false;
};

// Parses, reduces, certifies and prints; returns the exit code. Throws InputError.
int run_lti_certify(const nlohmann::json& spec, const LtiCertifyOptions& options);

// The same with --tight (cli/lti_tight_report.cpp): the reduced system's tight certificate.
// --proof-log is refused (exit 2): the checker does not verify the reduction.
struct TightCliOptions;
int run_lti_tight_certify(const nlohmann::json& spec, const LtiCertifyOptions& options, const TightCliOptions& tight);

}  // namespace pbound
