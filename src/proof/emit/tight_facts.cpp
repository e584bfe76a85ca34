#include "proof/emit/tight_facts.h"

#include "proof/emit/proof_log_writer.h"
#include "optimize/tight_skew.h"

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

json shard_json(const TightRequest& req) { return {{"k", req.shard->k}, {"n", req.shard->n}}; }
// Slab 1 of 1 is the whole domain, which the format writes without a shard.
bool names_a_shard(const TightRequest& req) { return req.shard && req.shard->n > 1; }

Fact spec_fact(const ChainCertificate& cert, const ChainFeedback& f) {
  json k = json::array(), sig = json::array();
  for (const auto& row : f.k) k.push_back(rationals(row));
  for (const auto& s : f.sigma) sig.push_back(saturation_json(s));
  std::vector<Rational> R;
  for (int j = 1; j <= cert.problem.p; ++j) R.push_back(bound_for_order(cert.problem, j));
  // lambda, R_0 and mu^max are what the checker derives the gains k, a from (check/chain_gains.h).
  json d = {{"system", "integrator_chain"}, {"n", f.n}, {"p", cert.problem.p}, {"lambda", q(f.lambda)},
            {"R0", q(cert.problem.R[0])}, {"mu_max", rationals(cert.problem.mu_max)},
            {"k", k}, {"a", rationals(f.a)}, {"sigma", sig}, {"R", rationals(R)}};
  return {"tight.spec", "tight.spec", {}, d};
}

Fact domain_fact(const ChainCertificate& cert, const TightRequest& req, const BnbResult& r) {
  json d = {{"reduction", "chain.clamp"},
            {"doc", "docs/where-the-sup-lives.md#integrator-chains"},
            {"S", rationals(saturation_ends(cert))},
            {"domain_lo", doubles(r.domain_lo)},
            {"domain_hi", doubles(r.domain_hi)},
            {"lo", doubles(r.root_lo)},
            {"hi", doubles(r.root_hi)}};
  if (names_a_shard(req)) d["shard"] = shard_json(req);
  return {"tight.domain", "tight.domain", {"tight.spec"}, d};
}

// One order's cover as facts, for either family (prefix "tight" or "tight.skew"): a leaf fact
// per leaf of the bisection tree (leaf_data adds the family's fields), the witness, and the
// bound citing them, the tree in preorder as a list of "L" and [dim, at] entries.
void cover_facts(std::vector<Fact>& out, const std::string& prefix, const TightOrder& t, const json& witness_data,
                 const std::function<void(const BnbLeaf&, json&)>& leaf_data) {
  const BnbResult& r = t.bnb;
  if (r.tree.empty() || r.leaves.empty()) throw std::logic_error("tight facts: the cover was not recorded");
  std::vector<long> leaf_of(r.tree.size(), -1);
  for (std::size_t i = 0; i < r.leaves.size(); ++i) leaf_of[r.leaves[i].node] = static_cast<long>(i);
  json tree = json::array();
  std::vector<std::string> cites = {prefix + ".domain"};
  std::function<void(long)> walk = [&](long node) {
    const BnbNode& nd = r.tree[node];
    if (nd.mirror) {  // the mirror image of its sibling: no leaf fact (check/tight_tree.cpp)
      tree.push_back("M");
      return;
    }
    if (nd.dim < 0) {
      const BnbLeaf& L = r.leaves.at(leaf_of.at(node));
      std::string id = fmt::format("{}.leaf[{},{}]", prefix, t.order, node);
      json d = {{"order", t.order}, {"lo", doubles(L.lo)}, {"hi", doubles(L.hi)},
                {"enclosure", json::array({q(L.enclosure.lo()), q(L.enclosure.hi())})}};
      leaf_data(L, d);
      out.push_back({id, prefix + ".leaf", {prefix + ".spec"}, d});
      cites.push_back(id);
      tree.push_back("L");
      return;
    }
    tree.push_back(json::array({nd.dim, q(nd.at)}));
    walk(nd.left);
    walk(nd.left + 1);
  };
  walk(0);
  std::string wid = fmt::format("{}.witness[{}]", prefix, t.order);
  json w = witness_data;
  w["order"] = t.order;
  if (!w.contains("lower")) w["value"] = q(r.witness_value);  // else an algebraic value's proven lower bound
  out.push_back({wid, prefix + ".witness", {prefix + ".spec"}, w});
  cites.push_back(wid);
  out.push_back({fmt::format("{}.bound[{}]", prefix, t.order), prefix + ".bound", cites,
                 {{"order", t.order}, {"tree", tree}, {"upper", q(r.upper)}, {"lower", q(r.lower)}, {"R", q(t.R)},
                  {"status", status_name(t.status)}}});
}

// No point of the box [lo, hi] of (w, tau) has |w|_D^2 + tau^(2q) = 1 (D the metric, empty: I):
// the exact range of sum D_i w_i^2 + tau^(2q) over the box misses 1 (the box ends are doubles,
// so exact rationals).
bool misses_hemisphere(const std::vector<double>& lo, const std::vector<double>& hi, int qh, const std::vector<Rational>& metric) {
  Rational least = 0, most = 0;
  for (std::size_t i = 0; i < lo.size(); ++i) {
    const bool tau = i + 1 == lo.size();
    const int k = tau ? 2 * qh : 2;
    const Rational weight = tau ? Rational(1) : metric_weight(metric, static_cast<int>(i));
    Rational a = 1, b = 1;
    for (int t = 0; t < k; ++t) a *= Rational(lo[i]), b *= Rational(hi[i]);
    if (!(lo[i] <= 0 && hi[i] >= 0)) least += weight * std::min(a, b);
    most += weight * std::max(a, b);
  }
  return least > 1 || most < 1;
}

// Skew-symmetric systems: the spec (with the diagonal metric D, when not I), and the
// hemisphere's box.
Fact skew_spec_fact(const SkewCertificate& cert, const Rational& beta) {
  const SkewProblem& pr = cert.problem;
  json A = json::array();
  for (const auto& row : pr.A) A.push_back(rationals(row));
  json d = {{"system", "skew_symmetric"}, {"n", pr.n}, {"p", pr.p}, {"A", A}, {"b", rationals(pr.b)}, {"R", rationals(pr.R)},
            {"alpha", q(pr.alpha)}, {"beta", q(beta)}, {"q", cert.field.q}, {"m", cert.field.m}};
  if (!pr.metric.empty()) d["metric"] = rationals(pr.metric);
  return {"tight.skew.spec", "tight.skew.spec", {}, d};
}

Fact skew_domain_fact(const SkewCertificate& cert, const TightRequest& req, const BnbResult& r) {
  json d = {{"reduction", "skew.hemisphere"}, {"doc", "docs/tight-bounds.md#domains-rule-tightdomain"},
            {"q", cert.field.q},              {"domain_lo", doubles(r.domain_lo)},
            {"domain_hi", doubles(r.domain_hi)}, {"lo", doubles(r.root_lo)},
            {"hi", doubles(r.root_hi)}};
  if (names_a_shard(req)) d["shard"] = shard_json(req);
  return {"tight.skew.domain", "tight.skew.domain", {"tight.skew.spec"}, d};
}
}  // namespace

std::vector<Fact> tight_chain_facts(const ChainCertificate& cert, const ChainFeedback& f, const TightRequest& req,
                                    const std::vector<TightOrder>& orders) {
  std::vector<Fact> out;
  out.push_back(spec_fact(cert, f));
  if (orders.empty()) return out;
  out.push_back(domain_fact(cert, req, orders[0].bnb));
  for (const auto& t : orders)
    cover_facts(out, "tight", t, {{"w", doubles(t.bnb.witness)}, {"x", rationals(t.witness_state)}}, [](const BnbLeaf&, json&) {});
  return out;
}

std::vector<Fact> tight_skew_facts(const SkewCertificate& cert, const Rational& beta, const TightRequest& req,
                                   const std::vector<TightOrder>& orders) {
  std::vector<Fact> out;
  out.push_back(skew_spec_fact(cert, beta));
  if (orders.empty()) return out;
  out.push_back(skew_domain_fact(cert, req, orders[0].bnb));
  for (const auto& t : orders) {
    json x = t.witness_state.empty() ? json(nullptr) : rationals(t.witness_state);  // empty: tau = 0, a limit at infinity
    json witness = {{"point", rationals(t.witness_point)}, {"x", x}};
    if (t.witness_point.empty() && !t.witness_state.empty()) {
      // q > 1 and tau = (1 + |x|^2)^(-1/(2q)) irrational: no rational point, an algebraic value.
      // The state, an interval isolating tau, and the rational lower bound the bound rests on.
      const RealRoot& tau = t.bnb.witness_value.root();
      witness = {{"point", nullptr}, {"x", x}, {"tau", json::array({q(tau.lo), q(tau.hi)})}, {"lower", q(t.bnb.lower)}};
    }
    const int qh = cert.field.q;
    const std::vector<Rational>& metric = cert.problem.metric;
    std::vector<Interval> weights;
    for (int i = 0; i < cert.problem.n; ++i) weights.push_back(Interval::enclose(metric_weight(metric, i)));
    cover_facts(out, "tight.skew", t, witness, [qh, &metric, &weights](const BnbLeaf& L, json& d) {
      if (misses_hemisphere(L.lo, L.hi, qh, metric)) {
        d["empty"] = true;  // its enclosure bounds nothing
        return;
      }
      // The box the enclosure is of (the search's, optimize/tight_skew.h), when narrower.
      const auto narrowed = narrow_to_hemisphere(L.lo, L.hi, qh, weights);
      if (narrowed && (narrowed->first != L.lo || narrowed->second != L.hi)) {
        d["narrowed_lo"] = doubles(narrowed->first);
        d["narrowed_hi"] = doubles(narrowed->second);
      }
    });
  }
  return out;
}

namespace {
ProofLog as_log(std::vector<Fact> facts) {
  ProofLog log;  // checks ids, citations and rules as the facts are added
  for (Fact& x : facts) log.add(std::move(x));
  return log;
}
}  // namespace

ProofLog tight_chain_log(const ChainCertificate& cert, const ChainFeedback& f, const TightRequest& req,
                            const std::vector<TightOrder>& orders) {
  return as_log(tight_chain_facts(cert, f, req, orders));
}

ProofLog tight_skew_log(const SkewCertificate& cert, const Rational& beta, const TightRequest& req,
                           const std::vector<TightOrder>& orders) {
  return as_log(tight_skew_facts(cert, beta, req, orders));
}

}  // namespace pbound
