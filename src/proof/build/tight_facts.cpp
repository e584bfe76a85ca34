#include "proof/build/tight_facts.h"

#include "proof/format/proof_log.h"

#include <fmt/format.h>
#include <functional>
#include <stdexcept>

namespace pbound {

namespace {
using nlohmann::json;

std::string q(const Rational& r) { return exact_string(r); }
std::string q(double d) { return exact_string(Rational(d)); }

json doubles(const std::vector<double>& v) {
  json a = json::array();
  for (double d : v) a.push_back(q(d));
  return a;
}
json rationals(const std::vector<Rational>& v) {
  json a = json::array();
  for (const auto& r : v) a.push_back(q(r));
  return a;
}

json saturation_json(const Saturation& s) {
  json pieces = json::array();
  for (const auto& pc : s.pieces()) {
    json c = json::array();
    for (const auto& x : pc.poly.coefficients()) c.push_back(q(x));
    pieces.push_back({{"from", q(pc.from)}, {"to", pc.to ? json(q(*pc.to)) : json(nullptr)}, {"coefficients", c}});
  }
  return pieces;
}

Fact spec_fact(const ChainCertificate& cert, const ChainFeedback& f) {
  json k = json::array(), sig = json::array();
  for (const auto& row : f.k) k.push_back(rationals(row));
  for (const auto& s : f.sigma) sig.push_back(saturation_json(s));
  std::vector<Rational> R;
  for (int j = 1; j <= cert.problem.p; ++j) R.push_back(bound_for_order(cert.problem, j));
  json d = {{"system", "integrator_chain"}, {"n", f.n}, {"p", cert.problem.p}, {"lambda", q(f.lambda)},
            {"k", k}, {"a", rationals(f.a)}, {"sigma", sig}, {"R", rationals(R)}};
  return {"tight.spec", "tight.spec",
          "the closed loop x_i' = x_{i+1}, x_n' = nu(x) with the nested saturations of Theorem 1 at lambda = " +
              decimal_string(f.lambda, 12),
          {}, d};
}

Fact domain_fact(const ChainCertificate& cert, const TightRequest& req, const BnbResult& r) {
  json d = {{"reduction", "chain.clamp"},
            {"doc", "docs/where-the-sup-lives.md#integrator-chains"},
            {"S", rationals(saturation_ends(cert))},
            {"domain_lo", doubles(r.domain_lo)},
            {"domain_hi", doubles(r.domain_hi)},
            {"lo", doubles(r.root_lo)},
            {"hi", doubles(r.root_hi)}};
  if (req.shard) d["shard"] = {{"k", req.shard->k}, {"n", req.shard->n}};
  return {"tight.domain", "tight.domain",
          "sup over all states of |U^(j)| (j <= p) = max over the box |w_i| <= S_{sigma_i} of the saturation arguments",
          {"tight.spec"}, d};
}
}  // namespace

std::vector<Fact> tight_chain_facts(const ChainCertificate& cert, const ChainFeedback& f, const TightRequest& req,
                                    const std::vector<TightOrder>& orders) {
  std::vector<Fact> out;
  out.push_back(spec_fact(cert, f));
  if (orders.empty()) return out;
  out.push_back(domain_fact(cert, req, orders[0].bnb));
  for (const auto& t : orders) {
    const BnbResult& r = t.bnb;
    if (r.tree.empty() || r.leaves.empty()) throw std::logic_error("tight facts: the cover was not recorded");
    std::vector<long> leaf_of(r.tree.size(), -1);
    for (std::size_t i = 0; i < r.leaves.size(); ++i) leaf_of[r.leaves[i].node] = static_cast<long>(i);
    // Preorder walk: the tree as a list of "L" and [dim, at] entries, the leaves in that order.
    json tree = json::array();
    std::vector<std::string> cites = {"tight.domain"};
    std::function<void(long)> walk = [&](long node) {
      const BnbNode& nd = r.tree[node];
      if (nd.dim < 0) {
        const BnbLeaf& L = r.leaves.at(leaf_of.at(node));
        std::string id = fmt::format("tight.leaf[{},{}]", t.order, node);
        out.push_back({id, "tight.leaf", fmt::format("U^({}) over the box lies in the enclosure", t.order), {"tight.spec"},
                       {{"order", t.order}, {"lo", doubles(L.lo)}, {"hi", doubles(L.hi)},
                        {"enclosure", json::array({q(L.enclosure.lo()), q(L.enclosure.hi())})}}});
        cites.push_back(id);
        tree.push_back("L");
        return;
      }
      tree.push_back(json::array({nd.dim, q(nd.at)}));
      walk(nd.left);
      walk(nd.left + 1);
    };
    walk(0);
    std::string wid = fmt::format("tight.witness[{}]", t.order);
    std::vector<double> w = r.witness;
    out.push_back({wid, "tight.witness", fmt::format("U^({}) at the witness state, exactly", t.order), {"tight.spec"},
                   {{"order", t.order}, {"w", doubles(w)}, {"x", rationals(t.witness_state)}, {"value", q(r.witness_value)}}});
    cites.push_back(wid);
    out.push_back({fmt::format("tight.bound[{}]", t.order), "tight.bound",
                   fmt::format("max |U^({})| over the domain is in [lower, upper]; verdict against R_{}", t.order, t.order),
                   cites,
                   {{"order", t.order}, {"tree", tree}, {"upper", q(r.upper)}, {"lower", q(r.lower)}, {"R", q(t.R)},
                    {"status", status_name(t.status)}}});
  }
  return out;
}

using nlohmann::json;

std::string tight_chain_log(const ChainCertificate& cert, const ChainFeedback& f, const TightRequest& req,
                            const std::vector<TightOrder>& orders) {
  ProofLog log;  // checks ids, citations and rules as the facts are added
  for (Fact& x : tight_chain_facts(cert, f, req, orders)) log.add(std::move(x));
  return log.jsonl();
}

}  // namespace pbound
