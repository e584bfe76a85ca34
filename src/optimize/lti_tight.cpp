#include "optimize/lti_tight.h"


namespace pbound {

namespace {
void map_witness(const LtiReduction& R, TightOrder& t) { t.witness_state = lti_state(R, t.witness_state); }
}  // namespace

std::vector<Rational> lti_state(const LtiReduction& R, const std::vector<Rational>& z) {
  if (z.empty()) return z;
  return multiply(R.E, z);
}

std::vector<TightOrder> lti_tight_orders(const LtiCertificate& cert, const TightRequest& req) {
  std::vector<TightOrder> orders = cert.chain ? tight_chain_orders(*cert.chain, cert.chain->feedback, req)
                                              : tight_skew_orders(*cert.skew, cert.skew->beta_used, req);
  for (auto& t : orders) map_witness(cert.problem.reduction, t);
  return orders;
}

void lift_witnesses(const LtiReduction& R, TightTuneResult& r) {
  for (auto& t : r.orders) map_witness(R, t);
  if (r.refuting) map_witness(R, *r.refuting);
}

}  // namespace pbound
