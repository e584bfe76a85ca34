#include "proof/emit/lti_facts.h"

#include "json/exact_json.h"
#include "proof/emit/chain_facts.h"
#include "proof/emit/skew_facts.h"
#include "proof/emit/tight_facts.h"

namespace pbound {

namespace {
using nlohmann::json;

// lti.spec and lti.reduction: the system and its exact reduction to z = M x.
void add_reduction_facts(ProofLog& log, const LtiReduction& R) {
  log.add({"lti_spec", "lti.spec", {},
           {{"A", exact_json(R.A)}, {"b", exact_json(R.b)}}});
  const bool chain = R.kind == LtiCase::IntegratorChain;
  json d = {{"case", chain ? "integrator_chain" : "skew_symmetric"},
            {"chi", R.chi.exact_coefficients()},
            {"critical", R.critical.exact_coefficients()},
            {"stable", R.stable.exact_coefficients()},
            {"Pi", exact_json(R.Pi)},
            {"A2", exact_json(R.A2)},
            {"B2", exact_json(R.B2)},
            {"T", exact_json(R.T)},
            {"M", exact_json(R.M)},
            {"F", exact_json(R.F)},
            {"g", exact_json(R.g)}};
  if (!chain) d["D"] = exact_json(R.D);
  log.add({"lti_reduction", "lti.reduction",
           {"lti_spec"}, d});
}

// The reduced system's facts, its problem statement (id spec_id) citing the reduction and
// followed by the link, then the feedback in the original coordinates.
void add_linked_facts(ProofLog& log, const LtiCertificate& c, const std::vector<Fact>& sub, const std::string& spec_id) {
  for (Fact f : sub) {
    const bool spec = f.id == spec_id;
    if (spec) f.cites.push_back("lti_reduction");
    log.add(f);
    if (spec)
      log.add({"lti_link", "lti.link",
               {"lti_reduction", spec_id}, json::object()});
  }
  json fb;
  if (c.chain) {
    fb = {{"case", "integrator_chain"}, {"k", exact_json(c.feedback.k)}, {"a", exact_json(c.chain->feedback.a)}};
  } else {
    fb = {{"case", "skew_symmetric"}, {"beta", exact_string(c.skew->beta_used)}, {"alpha", exact_string(c.skew->problem.alpha)},
          {"form", exact_json(c.feedback.form)}};
  }
  log.add({"lti_feedback", "lti.feedback", {"lti_reduction", "lti_link"}, fb});
}
}  // namespace

ProofLog lti_proof_log(const LtiCertificate& c) {
  ProofLog log;
  add_reduction_facts(log, c.problem.reduction);
  ProofLog sub = c.chain ? chain_proof_log(*c.chain) : skew_proof_log(*c.skew);
  add_linked_facts(log, c, sub.facts(), "spec");
  return log;
}

ProofLog lti_tight_proof_log(const LtiCertificate& c, const TightRequest& req, const std::vector<TightOrder>& orders) {
  ProofLog log;
  add_reduction_facts(log, c.problem.reduction);
  if (c.chain)
    add_linked_facts(log, c, tight_chain_facts(*c.chain, c.chain->feedback, req, orders), "tight.spec");
  else
    add_linked_facts(log, c, tight_skew_facts(*c.skew, c.skew->beta_used, req, orders), "tight.skew.spec");
  return log;
}

}  // namespace pbound
