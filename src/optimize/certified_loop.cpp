#include "optimize/certified_loop.h"

#include <algorithm>

#include "optimize/decay_rate.h"
#include "optimize/exact_bounds.h"
#include "optimize/lti_tight.h"
#include "catalog/failing_feedbacks.h"
#include "input/gains.h"
#include "input/spec.h"

namespace pbound {

namespace {
void take_exact(CertifiedLoop& c, const std::vector<ExactOrderBound>& exact) {
  for (const auto& e : exact) {
    OrderBound o{e.upper, e.holds, e.source, std::nullopt, e.holds ? TightStatus::Certified : TightStatus::Undecided};
    c.orders.push_back(o);
    c.bound.push_back(e.upper);
  }
}

void set_chain(const ChainCertificate& cert, CertifiedLoop& c) {
  c.gain_name = "lambda";
  c.gain = cert.lambda_used;
  c.gain_value = exact_string(cert.lambda_used);
  c.R = cert.problem.R;
  c.certified_coordinates = chain_closed_loop(cert.feedback, cert.problem.p);
  c.compact = ChainBox(cert.feedback, saturation_ends(cert));
  take_exact(c, chain_exact_bounds(cert, cert.lambda_used));
  c.certificate = "recursion";
  c.chain = cert;
}

void set_skew(const SkewCertificate& cert, CertifiedLoop& c) {
  c.gain_name = "beta";
  c.gain = cert.beta_used;
  c.gain_value = exact_string(cert.beta_used);
  c.R = cert.problem.R;
  c.certified_coordinates = skew_closed_loop(cert.problem, cert.beta_used);
  c.compact = Compactified{cert.problem.n};
  take_exact(c, skew_exact_bounds(cert, cert.beta_used));
  c.certificate = "hemisphere";
  c.skew = cert;
}

void certify_chain(const json& spec, const GainOptions& g, CertifiedLoop& c) {
  ChainProblem pr = parse_chain_problem(spec);
  apply_gain(pr, g);
  set_chain(chain_certificate(pr), c);
  c.loop = c.certified_coordinates;
}

void certify_skew(const json& spec, const GainOptions& g, CertifiedLoop& c) {
  SkewProblem pr = parse_skew_problem(spec);
  apply_gain(pr, g);
  set_skew(skew_certificate(pr), c);
  c.loop = c.certified_coordinates;
}

void certify_lti(const json& spec, const GainOptions& g, CertifiedLoop& c) {
  LtiProblem pr = parse_lti_problem(spec);
  set_lti_gain(pr, g.lambda, g.beta);
  LtiCertificate cert = lti_certificate(pr);
  if (cert.chain) set_chain(*cert.chain, c);
  else set_skew(*cert.skew, c);
  c.loop = lti_closed_loop(cert);
  c.lift = pr.reduction.E;
  c.lti = std::move(cert);
}

void failing(ClosedLoop loop, const GainOptions& g, CertifiedLoop& c) {
  reject_gains(g);
  c.loop = std::move(loop);
  c.certified_coordinates = c.loop;
}
}  // namespace

bool CertifiedLoop::all_hold() const {
  if (orders.empty()) return false;
  for (const auto& o : orders)
    if (!o.holds) return false;
  return true;
}

CertifiedLoop certified_loop(const json& spec, const std::string& lambda, const std::string& beta) {
  CertifiedLoop c;
  c.system_type = system_type(spec);
  const GainOptions g{lambda, beta};
  if (c.system_type == "integrator_chain") certify_chain(spec, g, c);
  else if (c.system_type == "skew_symmetric") certify_skew(spec, g, c);
  else if (c.system_type == "lti") certify_lti(spec, g, c);
  else if (c.system_type == "ssy_double_integrator") failing(parse_ssy_double_integrator(spec), g, c);
  else if (c.system_type == "oscillator_saturated") failing(parse_oscillator_saturated(spec), g, c);
  else
    throw InputError("system.type", "unknown system type '" + echo_input(c.system_type) +
                                        "' (integrator_chain, skew_symmetric, lti, ssy_double_integrator, oscillator_saturated)");
  return c;
}

void add_proven_bound(CertifiedLoop& c, int j, const Rational& upper, const Rational& lower, const std::string& source) {
  OrderBound& o = c.orders.at(static_cast<std::size_t>(j));
  if (!o.lower || lower > *o.lower) o.lower = lower;
  if (lower > c.R[j]) o.status = TightStatus::Violated;  // a witnessed value above R_j: the bound cannot hold
  if (upper < o.upper) {
    o.upper = upper;
    o.source = source;
    c.bound[j] = upper;
  }
  if (upper <= c.R[j]) {
    o.holds = true;
    o.status = TightStatus::Certified;
  }
}

std::vector<TightOrder> tight_orders_of(const CertifiedLoop& c, const TightRequest& req) {
  if (!c.certified()) throw InputError("--tight", "'" + c.system_type + "' has no certificate, so no tight bounds");
  if (c.lti) return lti_reduced_orders(*c.lti, req);
  if (c.chain) return tight_chain_orders(*c.chain, c.chain->feedback, req);
  return tight_skew_orders(*c.skew, c.skew->beta_used, req);
}

void set_tight(CertifiedLoop& c, std::vector<TightOrder> orders) {
  if (c.lti) lift_witnesses(c.lti->problem.reduction, orders);
  for (const TightOrder& t : orders)
    if (t.searched) add_proven_bound(c, t.order, t.bnb.upper, t.bnb.lower, "tight");
  c.tight = std::move(orders);
  c.certificate = "tight";
}

void add_tight(CertifiedLoop& c, const TightRequest& req) { set_tight(c, tight_orders_of(c, req)); }

double local_decay_rate(const CertifiedLoop& c) {
  double rate = 0;
  if (c.chain) rate = chain_decay_rate(c.chain->feedback);
  else if (c.skew) rate = skew_decay_rate(c.skew->problem, c.skew->beta_used);
  else return 0;
  if (c.lti) rate = std::min(rate, polynomial_decay_rate(c.lti->problem.reduction.stable));
  return rate;
}

std::vector<double> lift_state(const CertifiedLoop& c, const std::vector<double>& z) {
  if (c.lift.empty() || z.empty()) return z;
  std::vector<double> x(c.lift.size(), 0.0);
  for (std::size_t i = 0; i < c.lift.size(); ++i)
    for (std::size_t k = 0; k < z.size(); ++k) x[i] += c.lift[i][k].get_d() * z[k];
  return x;
}

}  // namespace pbound
