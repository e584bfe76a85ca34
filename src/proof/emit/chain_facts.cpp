#include "proof/emit/chain_facts.h"

#include "proof/emit/json_exact.h"

namespace pbound {

namespace {
using nlohmann::json;

std::string idx(const std::string& name, int i, int j) { return name + "[" + std::to_string(i) + "," + std::to_string(j) + "]"; }
std::string level(const std::string& name, int i) { return name + std::to_string(i); }
std::string pj_id(int j) { return "P[" + std::to_string(j) + "]"; }

json witness_json(const ExtremumWitness& w) {
  switch (w.kind) {
    case ExtremumWitness::Kind::Rational: return {{"kind", "rational"}, {"r", exact_string(w.point)}};
    case ExtremumWitness::Kind::Algebraic:
      return {{"kind", "algebraic"}, {"polynomial", poly_json(w.root.poly)}, {"isolating_interval", interval_json(w.root.lo, w.root.hi)}};
    case ExtremumWitness::Kind::Infinity: return {{"kind", "infinity"}};
  }
  return {};
}

// The data every extremum-based constant carries.
json constant_json(const Constant& c) {
  return {{"value", rational_json(c.value)},
          {"enclosure", interval_json(c.enclosure.lo, c.enclosure.hi)},
          {"extremum", rational_json(c.extremum.bound)},
          {"extremum_enclosure", interval_json(c.extremum.enclosure.lo, c.extremum.enclosure.hi)},
          {"scale", rational_json(c.scale)},
          {"witness", witness_json(c.extremum.where)}};
}

json spec_json(const ChainProblem& pr) {
  json spec = {{"n", pr.n}, {"p", pr.p}, {"against_min_R", pr.against_min_R}, {"R", rationals_json(pr.R)},
               {"mu_max", rationals_json(pr.mu_max)}, {"mu_max_defaulted", pr.mu_max_defaulted}};
  if (pr.lambda) spec["lambda"] = rational_json(*pr.lambda);
  json sats = json::array();
  for (const auto& s : pr.sigma) {
    json pieces = json::array();
    for (const auto& pc : s.pieces())
      pieces.push_back({{"from", exact_string(pc.from)}, {"to", pc.to ? exact_string(*pc.to) : "inf"}, {"coefficients", poly_json(pc.poly)}});
    sats.push_back(pieces);
  }
  spec["saturations"] = sats;
  return spec;
}

json membership_json(int i, const Membership& m, const Saturation& sigma) {
  json bps = json::array();
  for (const auto& b : m.breakpoints) bps.push_back({{"r", exact_string(b.r)}, {"derivatives", rationals_json(b.derivatives)}});
  json trans = json::array();
  for (std::size_t k : m.transition_pieces) {
    const auto& pc = sigma.pieces()[k];
    trans.push_back({{"from", exact_string(pc.from)}, {"to", exact_string(*pc.to)}});
  }
  const auto& sp = m.params;
  return {{"level", i}, {"sigma_max", exact_string(sp.sigma_max)}, {"L", exact_string(sp.L)}, {"S", exact_string(sp.S)},
          {"alpha", exact_string(sp.alpha)}, {"breakpoints", bps}, {"transition_pieces", trans}};
}
}  // namespace

ProofLog chain_proof_log(const ChainCertificate& cert) {
  ProofLog log;
  const ChainProblem& pr = cert.problem;
  const ChainConstants& K = cert.constants;
  const Assertion2& A = cert.bounds;
  const int n = pr.n, p = pr.p;
  log.add({"spec", "chain.spec", {}, spec_json(pr)});

  for (int i = 1; i <= n; ++i) {
    const auto& m = cert.membership[i - 1];
    log.add({level("sigma", i), "chain.saturation",
             {"spec"}, membership_json(i, m, pr.sigma[i - 1])});
  }
  for (int i = 1; i <= n; ++i)
    for (int a = 1; a <= p; ++a) {
      const Constant& c = K.sigma_bar[i - 1][a - 1];
      json d = constant_json(c);
      d["level"] = i;
      d["order"] = a;
      log.add({level("sigma", i) + ".bar" + std::to_string(a), "chain.sigma_bar",
               {level("sigma", i)}, d});
    }
  // mu_i's constraint involves L_{mu_{i+1}}: the levels are recorded from the top down.
  for (int i = n - 1; i >= 1; --i) {
    std::vector<std::string> cites = {"spec", level("sigma", i)};
    if (i + 1 < n) cites.push_back(level("mu", i + 1));
    log.add({level("mu", i), "chain.mu_params",
             cites,
             {{"level", i}, {"mu_max", exact_string(pr.mu_max[i - 1])}, {"L", exact_string(K.L_mu[i - 1])}, {"S", exact_string(K.S_mu[i - 1])}}});
  }
  for (int i = 1; i < n; ++i) {
    std::string mi = level("mu", i);
    for (int a = 1; a <= p; ++a)
      log.add({mi + ".bar" + std::to_string(a), "chain.mu_bar",
               {mi, level("sigma", i), level("sigma", i) + ".bar" + std::to_string(a)},
               {{"level", i}, {"order", a}, {"value", exact_string(K.mu_bar[i - 1][a - 1])}}});
    json d = constant_json(K.b_mu[i - 1]);
    d["level"] = i;
    d["T"] = exact_string(K.b_mu_range[i - 1]);
    std::vector<std::string> bc = {mi, level("sigma", i)};
    if (i > 1) bc.push_back(level("mu", i - 1));
    log.add({level("b_mu", i), "chain.b_mu", bc, d});
  }
  const std::string sn = level("sigma", n);
  log.add({"alpha_tilde", "chain.alpha_tilde", {"spec", sn},
           {{"value", exact_string(K.alpha_tilde)}}});
  for (int q = 1; q <= p; ++q)
    log.add({level("mu_tilde", q), "chain.mu_tilde",
             {"spec", sn, sn + ".bar" + std::to_string(q)}, {{"order", q}, {"value", exact_string(K.mu_tilde_n[q - 1])}}});
  if (n >= 2) {
    json du = constant_json(*K.b_under);
    du["T"] = exact_string(K.b_under_range);
    log.add({"b_under", "chain.b_under",
             {"spec", sn}, du});
    log.add({"b_over", "chain.b_over",
             {sn}, constant_json(*K.b_over)});
    log.add({"Delta", "chain.Delta", {"b_under", "b_over", "spec", sn},
             {{"value", exact_string(K.Delta)}}});
  }

  for (int j = 1; j <= p; ++j) {
    for (int i = 1; i <= n; ++i) {
      std::vector<std::string> yc;
      if (j == 1) {
        yc = {"spec"};
        if (i < n) {
          yc.insert(yc.end(), {"Delta", "alpha_tilde", sn, level("mu", n - 1)});
          for (int l = i + 1; l <= n - 1; ++l) yc.push_back(level("b_mu", l));
        }
      } else {
        for (int b = i + 1; b <= n; ++b) yc.push_back(idx("Y", b, j - 1));
        yc.push_back("alpha_tilde");
        yc.push_back(pj_id(j - 1));
      }
      const QPoly& y = A.Y[i - 1][j - 1];
      log.add({idx("Y", i, j), "chain.Y", yc,
               {{"level", i}, {"order", j}, {"s_coefficients", poly_json(y)}}});
      std::vector<std::string> zc = {idx("Y", i, j)};
      if (i >= 2) {
        for (int a = 1; a <= j; ++a) zc.push_back(level("mu", i - 1) + ".bar" + std::to_string(a));
        for (int k = 1; k <= j; ++k) zc.push_back(idx("Z", i - 1, k));
      }
      const QPoly& z = A.Z[i - 1][j - 1];
      log.add({idx("Z", i, j), "chain.Z", zc,
               {{"level", i}, {"order", j}, {"s_coefficients", poly_json(z)}}});
    }
    std::vector<std::string> pc;
    for (int q = 1; q <= j; ++q) {
      std::vector<std::string> gc;
      for (int k = 1; k <= j - q + 1; ++k) gc.push_back(idx("Z", n, k));
      const QPoly& G = A.G[j - 1][q - 1];
      log.add({idx("G", q, j), "chain.G", gc,
               {{"q", q}, {"order", j}, {"s_coefficients", poly_json(G)}}});
      pc.push_back(idx("G", q, j));
      pc.push_back(level("mu_tilde", q));
    }
    const QPoly& P = A.P[j - 1];
    log.add({pj_id(j), "chain.P",
             pc, {{"order", j}, {"s_coefficients", poly_json(P)}}});
  }
  log.add({"amplitude", "chain.amplitude", {"spec", sn},
           {{"R0", exact_string(pr.R[0])}}});

  const LambdaMin& lm = cert.lambda_min;
  std::vector<std::string> lc = {"spec"};
  for (int j = 1; j <= p; ++j) lc.push_back(pj_id(j));
  json ld = {{"upper", exact_string(lm.upper)}, {"is_one", lm.is_one}, {"binding_order", lm.binding_order}};
  if (!lm.is_one) {
    ld["polynomial_in_lambda"] = poly_json(lm.exact.poly);
    ld["isolating_interval"] = interval_json(lm.exact.lo, lm.exact.hi);
  }
  log.add({"lambda_min", "chain.lambda_min", lc, ld});

  for (const auto& v : cert.verdicts)
    log.add({"verdict[" + std::to_string(v.order) + "]", "chain.verdict",
             {"spec", pj_id(v.order)},
             {{"order", v.order}, {"lambda", exact_string(cert.lambda_used)}, {"value", exact_string(v.value)}, {"R", exact_string(v.R)},
              {"holds", v.holds}}});
  return log;
}

}  // namespace pbound
