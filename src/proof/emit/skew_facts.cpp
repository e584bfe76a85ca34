#include "proof/emit/skew_facts.h"

#include "certify/sphere_sup.h"
#include "exact/linear_algebra.h"
#include "proof/emit/json_exact.h"

namespace pbound {

namespace {
using nlohmann::json;

std::string uid(int j) { return "U[" + std::to_string(j) + "]"; }
std::string bound_id(int j) { return j == 0 ? std::string("amplitude") : "M[" + std::to_string(j) + "]"; }

json part_json(const BetaPowerBound& part, int q, const std::vector<Rational>& metric) {
  json monos = json::array();
  for (const auto& [e, c] : part.bound.rewritten) {
    MonomialSup ms = hemisphere_monomial_sup(e, q, metric);
    monos.push_back({{"exponents", e}, {"coefficient", exact_string(c)}, {"sup_power", exact_string(ms.power)}, {"root", ms.root},
                     {"sup_upper", exact_string(ms.upper)}, {"exact", ms.exact}});
  }
  return {{"beta_power", part.beta_power}, {"method", part.bound.method}, {"bound", exact_string(part.bound.upper)}, {"terms", monos}};
}
}  // namespace

ProofLog skew_proof_log(const SkewCertificate& cert) {
  ProofLog log;
  const SkewProblem& pr = cert.problem;
  const HemisphereField& f = cert.field;
  const int n = pr.n, p = pr.p;
  {
    json A = json::array();
    for (const auto& row : pr.A) A.push_back(rationals_json(row));
    json spec = {{"n", n}, {"p", p}, {"A", A}, {"b", rationals_json(pr.b)}, {"R", rationals_json(pr.R)}, {"alpha", exact_string(pr.alpha)}};
    if (pr.beta) spec["beta"] = exact_string(*pr.beta);
    if (!pr.metric.empty()) spec["metric"] = rationals_json(pr.metric);
    log.add({"spec", "skew.spec",
             {}, spec});
  }
  log.add({"skew_symmetry", "skew.skew_symmetry",
           {"spec"}, json::object()});
  log.add({"controllability", "skew.controllability", {"spec"},
           {{"rank", rank(kalman_matrix(pr.A, pr.b))}}});
  const auto names = f.names();
  {
    json comps = json::array();
    for (const auto& c : f.field) comps.push_back(mpoly_json(c));
    std::string vars;
    for (std::size_t i = 0; i < names.size(); ++i) vars += (i ? ", " : "") + names[i];
    log.add({"hemisphere_field", "skew.field",
             {"spec", "skew_symmetry"}, {{"q", f.q}, {"m", f.m}, {"variables", names}, {"u", mpoly_json(f.u)}, {"field", comps}}});
  }
  log.add({uid(0), "skew.lie", {"hemisphere_field"}, {{"order", 0}, {"terms", mpoly_json(cert.U[0])}}});
  for (int j = 1; j <= p; ++j) {
    const MPoly& Uj = cert.U[j];
    log.add({uid(j), "skew.lie",
             {uid(j - 1), "hemisphere_field"}, {{"order", j}, {"terms", mpoly_json(Uj)}}});
  }
  for (int j = 1; j <= p; ++j) {
    json parts = json::array();
    for (const auto& part : cert.M_parts[j - 1]) parts.push_back(part_json(part, f.q, pr.metric));
    const QPoly& Mj = cert.M[j - 1];
    log.add({bound_id(j), "skew.M",
             {uid(j), "hemisphere_field"}, {{"order", j}, {"beta_coefficients", Mj.exact_coefficients()}, {"per_beta_power", parts}}});
  }
  const AmplitudeBound& amp = cert.amplitude;
  log.add({"amplitude", "skew.amplitude",
           {"spec", "hemisphere_field"},
           {{"c0_power", exact_string(amp.c0_power)}, {"root", amp.root}, {"c0_upper", exact_string(amp.c0_upper)}, {"exact", amp.c0_exact}}});

  std::vector<std::string> bc = {"spec"};
  for (int j = 0; j <= p; ++j) {
    if (!cert.order_roots[static_cast<std::size_t>(j)]) continue;
    const RealRoot& r = *cert.order_roots[static_cast<std::size_t>(j)];
    std::string id = "beta_root[" + std::to_string(j) + "]";
    bc.push_back(log.add({id, "skew.beta_root",
                          {"spec", bound_id(j)},
                          {{"order", j}, {"polynomial", poly_json(r.poly)}, {"isolating_interval", interval_json(r.lo, r.hi)}}}));
  }
  for (int j = 0; j <= p; ++j) bc.push_back(bound_id(j));
  const BetaMax& bm = cert.beta_max;
  log.add({"beta_max", "skew.beta_max",
           bc,
           {{"binding_order", bm.binding_order}, {"polynomial", poly_json(bm.exact.poly)},
            {"isolating_interval", interval_json(bm.exact.lo, bm.exact.hi)}, {"lower", exact_string(bm.lower)}}});
  for (const auto& v : cert.verdicts) {
    int j = v.order;
    log.add({"verdict[" + std::to_string(j) + "]", "skew.verdict", {"spec", bound_id(j)},
             {{"order", j}, {"beta", exact_string(cert.beta_used)}, {"value", exact_string(v.value)}, {"R", exact_string(v.R)}, {"holds", v.holds}}});
  }
  return log;
}

}  // namespace pbound
