#include "optimize/lti_tight.h"
#include "exact/matrix_algebra.h"


namespace pbound {

namespace {
void map_witness(const LtiReduction& R, TightOrder& t) { t.witness_state = lti_state(R, t.witness_state); }
}  // namespace

std::vector<Rational> lti_state(const LtiReduction& R, const std::vector<Rational>& z) {
  if (z.empty()) return z;
  return multiply(R.E, z);
}

std::vector<TightOrder> lti_reduced_orders(const LtiCertificate& cert, const TightRequest& req) {
  return cert.chain ? tight_chain_orders(*cert.chain, cert.chain->feedback, req)
                    : tight_skew_orders(*cert.skew, cert.skew->beta_used, req);
}

std::vector<TightOrder> lti_tight_orders(const LtiCertificate& cert, const TightRequest& req) {
  std::vector<TightOrder> orders = lti_reduced_orders(cert, req);
  lift_witnesses(cert.problem.reduction, orders);
  return orders;
}

void lift_witnesses(const LtiReduction& R, std::vector<TightOrder>& orders) {
  for (auto& t : orders) map_witness(R, t);
}

void lift_witnesses(const LtiReduction& R, TightTuneResult& r) {
  lift_witnesses(R, r.orders);
  if (r.refuting) map_witness(R, *r.refuting);
}

}  // namespace pbound
