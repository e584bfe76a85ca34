#include "check/tight_tree.h"

#include <functional>
#include <map>

#include "check/read_exact.h"

namespace pbound::check {

namespace {
// The replay recurses once per split: deeper trees are refused before the stack is at risk.
constexpr int kMaxTreeDepth = 4000;
}  // namespace

using nlohmann::json;

namespace {
Rational abs_max(const Rational& a, const Rational& b) { return std::max(abs_q(a), abs_q(b)); }

using Box = std::pair<std::vector<Rational>, std::vector<Rational>>;

// A chain witness names its point: the saturation arguments w.
Box chain_witness_box(const Fact& w, const Earlier&, std::size_t n) {
  std::vector<Rational> v = rationals_of(field(w.data, "w"), n, w.id + " w");
  return {v, v};
}

// A skew witness names its point (w, tau), or gives the state x with tau in [t_lo, t_hi]: its
// point (x tau^q, tau) then lies in the box spanned by the two ends, each w_i = x_i tau^q being
// monotone in tau > 0.
Box skew_witness_box(const Fact& w, const Earlier& e, std::size_t n) {
  if (!field(w.data, "point").is_null()) {
    std::vector<Rational> v = rationals_of(field(w.data, "point"), n, w.id + " point");
    return {v, v};
  }
  const std::vector<Rational> x = rationals_of(field(w.data, "x"), n - 1, w.id + " x"), tau = rationals_of(field(w.data, "tau"), 2, w.id + " tau");
  const auto q = static_cast<unsigned long>(integer(named_fact(e, "tight.skew.domain").data, "q"));
  Box b{std::vector<Rational>(n), std::vector<Rational>(n)};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Rational at_lo = x[i] * power(tau[0], q), at_hi = x[i] * power(tau[1], q);
    b.first[i] = std::min(at_lo, at_hi), b.second[i] = std::max(at_lo, at_hi);
  }
  b.first[n - 1] = tau[0], b.second[n - 1] = tau[1];
  return b;
}
}  // namespace

const TightRules& chain_tight_rules() {
  static const TightRules r{"tight_chain", "tight.spec", "tight.domain", "tight.leaf", "tight.witness", "tight.bound", false, 1, true,
                            chain_witness_box};
  return r;
}
const TightRules& skew_tight_rules() {
  static const TightRules r{"tight_skew", "tight.skew.spec", "tight.skew.domain", "tight.skew.leaf", "tight.skew.witness",
                            "tight.skew.bound", true, 0, false, skew_witness_box};
  return r;
}
const TightRules* tight_rules_for_spec(const std::string& spec_rule) {
  for (const TightRules* r : {&chain_tight_rules(), &skew_tight_rules()})
    if (r->spec == spec_rule) return r;
  return nullptr;
}

const Fact& named_fact(const Earlier& e, const std::string& id) {
  const Fact& f = e.get(id);
  if (f.rule != id) throw Mismatch("the fact " + id + " is of rule " + f.rule);
  return f;
}

std::pair<std::vector<Rational>, std::vector<Rational>> check_slab(const Fact& f, int n) {
  const auto N = static_cast<std::size_t>(n);
  std::vector<Rational> dlo = rationals_of(field(f.data, "domain_lo"), N, f.id), dhi = rationals_of(field(f.data, "domain_hi"), N, f.id);
  std::vector<Rational> lo = rationals_of(field(f.data, "lo"), N, f.id), hi = rationals_of(field(f.data, "hi"), N, f.id);
  for (std::size_t i = 0; i < N; ++i)
    if (!(dlo[i] <= lo[i] && lo[i] < hi[i] && hi[i] <= dhi[i])) throw Mismatch(f.id + ": the box is not in the domain");
  if (!f.data.contains("shard")) {
    if (lo != dlo || hi != dhi) throw Mismatch(f.id + ": the box is not the whole domain and no shard is named");
    return {lo, hi};
  }
  // Slab k of N >= 2 along the first coordinate: whole in the others, the first slab starting
  // and the last ending where the domain does (the shards' tiling is checked when combined).
  const json& shard = f.data["shard"];
  expect_keys(shard, {"k", "n"}, f.id + ": the shard, which must be {\"k\": K, \"n\": N},");
  const int k = integer_of(field(shard, "k"), f.id + ": the shard's k"), N_shards = integer_of(field(shard, "n"), f.id + ": the shard's n");
  if (N_shards < 2 || k < 1 || k > N_shards) throw Mismatch(f.id + ": a shard must be slab K of N with 1 <= K <= N and N >= 2");
  for (std::size_t i = 1; i < N; ++i)
    if (lo[i] != dlo[i] || hi[i] != dhi[i]) throw Mismatch(f.id + ": a shard's slab is not the whole domain in coordinate " + std::to_string(i + 1));
  if ((k == 1) != (lo[0] == dlo[0]) || (k == N_shards) != (hi[0] == dhi[0]))
    throw Mismatch(f.id + ": only the first shard starts, and only the last ends, where the domain does");
  return {lo, hi};
}

void check_tight_bound(const Fact& f, const Earlier& e, const TightRules& r, int j, int n, const std::optional<Rational>& Rj) {
  e.cited(f, r.domain);
  const Fact& dom = named_fact(e, r.domain);
  const auto N = static_cast<std::size_t>(n);
  std::vector<Rational> lo = rationals_of(dom.data.at("lo"), N, dom.id), hi = rationals_of(dom.data.at("hi"), N, dom.id);
  // Replay the tree: the cited leaves, in order, must be its leaves' boxes exactly.
  const json& tree = field(f.data, "tree");
  if (!tree.is_array()) throw Mismatch(f.id + ": the tree is not a list");
  std::vector<const Fact*> leaves;
  const Fact* witness = nullptr;
  for (const auto& id : f.cites) {
    const Fact& g = e.get(id);  // (each is a cite: Earlier::cited would search them all again)
    if (g.rule == r.leaf) leaves.push_back(&g);
    if (g.rule == r.witness) {
      if (witness && witness != &g) throw Mismatch(f.id + ": two witnesses cited; a bound rests on one");
      witness = &g;
    }
  }
  if (!witness) throw Mismatch(f.id + ": no witness cited");
  std::size_t pos = 0, next_leaf = 0;
  Rational upper = 0;
  std::function<void(std::vector<Rational>, std::vector<Rational>, int)> replay = [&](std::vector<Rational> a,
                                                                                    std::vector<Rational> b, int depth) {
    if (depth > kMaxTreeDepth)
      throw Mismatch(f.id + ": the tree is more than " + std::to_string(kMaxTreeDepth) + " splits deep (the format's limit)");
    if (pos >= tree.size()) throw Mismatch(f.id + ": the tree ends early");
    const json& node = tree[pos++];
    if (node == "L") {
      if (next_leaf >= leaves.size()) throw Mismatch(f.id + ": more tree leaves than cited leaves");
      const Fact& L = *leaves[next_leaf++];
      if (integer_of(field(L.data, "order"), L.id + ": the order") != j) throw Mismatch(L.id + ": a leaf of another order");
      if (rationals_of(L.data.at("lo"), N, L.id) != a || rationals_of(L.data.at("hi"), N, L.id) != b)
        throw Mismatch(L.id + ": its box is not the tree's leaf box");
      std::vector<Rational> en = rationals_of(L.data.at("enclosure"), 2, L.id);
      upper = std::max(upper, abs_max(en[0], en[1]));
      return;
    }
    if (!node.is_array() || node.size() != 2) throw Mismatch(f.id + ": malformed tree node");
    const int d = integer_of(node[0], f.id + ": a split coordinate");
    if (d < 0 || d >= n) throw Mismatch(f.id + ": split along a missing coordinate");
    Rational at = rational_of(node[1], f.id + " split");
    const auto D = static_cast<std::size_t>(d);
    if (!(a[D] < at && at < b[D])) throw Mismatch(f.id + ": a split point outside its box");
    std::vector<Rational> b1 = b, a2 = a;
    b1[D] = at;
    a2[D] = at;
    replay(a, b1, depth + 1);
    replay(a2, b, depth + 1);
  };
  if (tree.size() >= 2 && tree[1] == "M") {  // the root's lower half mirrors its upper half
    const json& root = tree[0];
    if (!r.odd_feedback) throw Mismatch(f.id + ": a mirror leaf, but " + r.system + " logs have no symmetry rule");
    if (!root.is_array() || root.size() != 2) throw Mismatch(f.id + ": malformed tree node");
    const int k = integer_of(root[0], f.id + ": the mirror's coordinate");
    if (rational_of(root[1], f.id + " split") != 0) throw Mismatch(f.id + ": a mirror leaf needs the root split at 0");
    if (k < 0 || k >= n) throw Mismatch("mirror leaf: no such coordinate");
    for (std::size_t i = 0; i < N; ++i)  // so lo_k < 0 too: lo < hi in every coordinate (check_slab)
      if (lo[i] != -hi[i]) throw Mismatch("mirror leaf: the box is not symmetric about 0");
    std::vector<Rational> upper_half = lo;
    upper_half[static_cast<std::size_t>(k)] = 0;
    pos = 2;
    replay(upper_half, hi, 1);
  } else {
    replay(lo, hi, 0);
  }
  if (pos != tree.size() || next_leaf != leaves.size()) throw Mismatch(f.id + ": the tree and the cited leaves differ");
  if (upper != rational_of(field(f.data, "upper"), f.id)) throw Mismatch(f.id + ": upper is not the max over the leaves, " + exact_string(upper));
  if (integer_of(field(witness->data, "order"), witness->id + ": the order") != j) throw Mismatch(f.id + ": the witness is of another order");
  // The witness's value bounds the max over this log's box from below only if it lies there
  // (a shard's box is its slab).
  const auto [wa, wb] = r.witness_box(*witness, e, N);
  for (std::size_t i = 0; i < N; ++i)
    if (wa[i] < lo[i] || wb[i] > hi[i]) throw Mismatch(f.id + ": the witness lies outside the log's box in coordinate " + std::to_string(i + 1));
  // A witness whose value is algebraic (skew systems, q > 1) carries a proven rational lower
  // bound on its |U^(j)| instead of the value (check/tight_skew_rules.cpp).
  const bool claims_lower = r.witness_may_claim_lower && witness->data.contains("lower");
  Rational lower = claims_lower ? rational_of(witness->data.at("lower"), witness->id)
                                : abs_q(rational_of(witness->data.at("value"), witness->id));
  if (lower != rational_of(field(f.data, "lower"), f.id))
    throw Mismatch(f.id + (claims_lower ? ": lower is not the witness's lower" : ": lower is not |U^(j)| at the witness"));
  if (lower > upper) throw Mismatch(f.id + ": lower is above upper: the witness's value exceeds the bound over the covered box");
  const Rational R = Rj ? *Rj : Rational(0);
  if (Rj && rational_of(field(f.data, "R"), f.id) != R) throw Mismatch(f.id + ": R_j differs from the spec");
  const json& status = field(f.data, "status");
  // (a shard's verdict covers its slab only; combine_tight_shards gives the whole domain's)
  std::string expect = upper <= R ? "CERTIFIED" : lower > R ? "VIOLATED" : "UNDECIDED";
  if (status != expect) throw Mismatch(f.id + ": the status should be " + expect);
}

json tight_claims(const std::vector<Fact>& facts, const Earlier& e, const TightRules& r) {
  const int p = integer(named_fact(e, r.spec).data, "p");
  std::map<int, const Fact*> bounds;
  for (const auto& f : facts)
    if (f.rule == r.bound) {
      const int j = integer(f.data, "order");
      expect(j >= r.first_order && j <= p, "a bound of order " + std::to_string(j) + ", outside " + std::to_string(r.first_order) + "..p");
      expect(bounds.emplace(j, &f).second, "order " + std::to_string(j) + " is bounded twice");
    }
  json orders = json::array();
  for (int j = r.first_order; j <= p; ++j) {
    auto it = bounds.find(j);
    expect(it != bounds.end(), "the log does not bound order " + std::to_string(j));
    const Fact* f = it->second;
    orders.push_back({{"order", j}, {"status", f->data.at("status")}, {"upper", f->data.at("upper")}, {"lower", f->data.at("lower")}});
  }
  json claims = {{"system", r.system}, {"orders", orders}};
  // A shard's bounds hold on its slab only: the whole domain needs all N logs (tight_cover.h).
  if (e.has(r.domain) && e.get(r.domain).data.contains("shard")) claims["shard"] = e.get(r.domain).data["shard"];
  return claims;
}

}  // namespace pbound::check
