#include "proof/build/lti_facts.h"

#include "exact/exact_json.h"
#include "proof/build/chain_facts.h"
#include "proof/build/skew_facts.h"

namespace pbound {

ProofLog lti_proof_log(const LtiCertificate& c) {
  using nlohmann::json;
  const LtiReduction& R = c.problem.reduction;
  ProofLog log;
  log.add({"lti_spec", "lti.spec", "single-input LTI system of dimension " + std::to_string(R.n), {},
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
           "chi_A = (" + R.critical.to_string("s") + ") (" + R.stable.to_string("s") + "); z = M x solves z' = F z + g u (M A = F M, M b = g), " +
               (chain ? "F = J_" + std::to_string(R.r) + ", g = e_" + std::to_string(R.r)
                      : std::string("F'D + D F = 0 with D > 0")),
           {"lti_spec"}, d});
  ProofLog sub = chain ? chain_proof_log(*c.chain) : skew_proof_log(*c.skew);
  for (Fact f : sub.facts()) {
    if (f.id == "spec") f.cites.push_back("lti_reduction");
    log.add(f);
    if (f.id == "spec")
      log.add({"lti_link", "lti.link", "the certified system is the reduction's (F, g): its bounds on U^(j) are those of the LTI system",
               {"lti_reduction", "spec"}, json::object()});
  }
  log.add({"lti_feedback", "lti.feedback", c.feedback.formula, {"lti_reduction", "lti_link"}, {{"formula", c.feedback.formula}}});
  return log;
}

}  // namespace pbound
