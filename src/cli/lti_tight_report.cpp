// `pbound certify SPEC --tight` for specs of type "lti": the tight certificate of the reduced
// system (optimize/lti_tight.h), rendered as for chains / skew systems plus one note saying
// whose bounds they are and why they hold for the original system.
#include <iostream>

#include "cli/lti_report.h"
#include "cli/tight_report.h"
#include "exact/input_error.h"
#include "optimize/lti_tight.h"
#include "proof/build/lti_facts.h"
#include "spec/spec.h"

namespace pbound {

namespace {
std::string reduction_note(const LtiCertificate& c) {
  const LtiReduction& R = c.problem.reduction;
  const std::string z = c.chain ? "z" : "y";
  return std::string("These are the bounds of the reduced ") + (c.chain ? "integrator chain" : "skew-symmetric system") + " " + z +
         " = M x (dimension " + std::to_string(R.r) + " of n = " + std::to_string(R.n) +
         "); they hold for the original system exactly: U(t) = nu_c(M x(t)) with M x(t) a trajectory of the reduced loop "
         "whatever the stable part does, and M is onto (docs/lti.md). Witnesses are shown as states x = E " + z + " (M E = I)" +
         (c.chain ? "." : "; a hemisphere point (w, tau) is the reduced system's, in the metric D.");
}
}  // namespace

int run_lti_tight_certify(const nlohmann::json& spec, const LtiCertifyOptions& o, const TightCliOptions& tight) {
  TightRequest req = tight_request(tight);  // bad options fail before any work
  req.bnb.keep_cover = !o.proof_log.empty();
  LtiProblem pr = parse_lti_problem(spec);
  set_lti_gain(pr, o.lambda, o.beta);
  if (o.paper_min_R) {
    if (!pr.chain) throw InputError("--paper-min-R", "applies to integrator chains (Case 1) only");
    pr.chain->against_min_R = true;
  }
  LtiCertificate cert = lti_certificate(pr);
  if (!o.proof_log.empty() && cert.skew) {
    if (!cert.skew->problem.metric.empty())  // docs/tight-bounds.md, "Limits"
      throw InputError("--proof-log", "with --tight is not supported for lti specs reduced in a metric D != I (the tight skew facts and checker use the Euclidean hemisphere)");
    require_rational_hemisphere(*cert.skew);
  }
  // The log records the reduced system's witnesses z; the report shows the states x = E z.
  std::vector<TightOrder> orders = lti_reduced_orders(cert, req);
  if (!o.proof_log.empty()) write_proof_log(o.proof_log, lti_tight_proof_log(cert, req, orders));
  lift_witnesses(cert.problem.reduction, orders);
  if (cert.chain)
    print_chain_tight(*cert.chain, orders, req, tight, o.json, lti_report_json(cert), reduction_note(cert));
  else
    print_skew_tight(*cert.skew, orders, req, tight, o.json, lti_report_json(cert), reduction_note(cert));
  return 0;
}

}  // namespace pbound
