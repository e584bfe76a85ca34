#include "cli/certify_run.h"

#include "cli/chain_report.h"
#include "cli/lti_report.h"
#include "cli/skew_report.h"
#include "cli/tight_report.h"
#include "proof/emit/chain_facts.h"
#include "proof/emit/lti_facts.h"
#include "proof/emit/skew_facts.h"
#include "proof/emit/tight_facts.h"
#include "input/spec.h"

namespace pbound {

namespace {
// The paper's min-R variant is a spec key: setting it here also records it in a design file.
void apply_paper_min_R(nlohmann::json& spec, const std::string& type) {
  if (type == "skew_symmetric") throw InputError("--paper-min-R", "applies to integrator_chain systems only");
  if (type == "lti") {
    LtiProblem pr = parse_lti_problem(spec);
    if (!pr.chain) throw InputError("--paper-min-R", "applies to integrator chains (Case 1) only");
  }
  spec["against_min_R"] = true;
}

ProofLog exact_proof_log(const CertifiedLoop& c) {
  if (c.lti) return lti_proof_log(*c.lti);
  return c.chain ? chain_proof_log(*c.chain) : skew_proof_log(*c.skew);
}

// What the tight facts of an lti spec cannot state is refused before the search
// (docs/tight-bounds.md, "Limits").
void require_tight_log_support(const CertifiedLoop& c) {
  if (!c.lti || !c.skew) return;
  require_rational_hemisphere(*c.skew);
}

// The tight proof facts are of the certified coordinates (witnesses not lifted yet).
ProofLog tight_proof_log(const CertifiedLoop& c, const TightRequest& req, const std::vector<TightOrder>& orders) {
  if (c.lti) return lti_tight_proof_log(*c.lti, req, orders);
  return c.chain ? tight_chain_log(*c.chain, c.chain->feedback, req, orders) : tight_skew_log(*c.skew, c.skew->beta_used, req, orders);
}

nlohmann::json exact_report_json(const CertifiedLoop& c) {
  return c.lti ? lti_report_json(*c.lti) : c.chain ? chain_report_json(*c.chain) : skew_report_json(*c.skew);
}
}  // namespace

Certification certify_spec(nlohmann::json& spec, const CertifySettings& s) {
  const std::string type = system_type(spec);
  if (type == "ssy_double_integrator" || type == "oscillator_saturated")
    throw InputError("system.type", "'" + echo_input(type) + "' has no certificate: the paper shows this feedback is not " +
                                        "p-bounded for p >= 1 (Remark 1, Section 2.3); see pbound measure --radius");
  if (s.paper_min_R) apply_paper_min_R(spec, type);
  Certification out{certified_loop(spec, s.lambda, s.beta), {}, {}};
  CertifiedLoop& c = out.loop;
  if (!s.tight) {
    if (!s.proof_log.empty()) write_proof_log(s.proof_log, exact_proof_log(c));
    out.report = exact_report_json(c);
    return out;
  }
  TightRequest req = *s.tight;
  req.bnb.keep_cover = !s.proof_log.empty();
  if (!s.proof_log.empty()) require_tight_log_support(c);
  std::vector<TightOrder> orders = tight_orders_of(c, req);
  if (!s.proof_log.empty()) write_proof_log(s.proof_log, tight_proof_log(c, req, orders));
  set_tight(c, std::move(orders));
  c.certificate_note = "computed now (--tight)";
  const nlohmann::json base = exact_report_json(c);
  out.note = c.lti ? lti_reduction_note(*c.lti) : "";
  out.report = c.chain ? chain_tight_json(*c.chain, c.tight, req, base, out.note) : skew_tight_json(*c.skew, c.tight, req, base, out.note);
  return out;
}

}  // namespace pbound
