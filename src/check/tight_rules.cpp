// Checkers of the "tight.*" rules (proof/build/tight_facts.h): every leaf of a branch-and-bound
// cover is re-enclosed with the checker's own arithmetic (check/chain_jets.h on
// check/dyadic_interval.h: 62-bit integer mantissas rounded outward by integer shifts), the
// witness is re-evaluated in exact rationals, and the cover is replayed as a bisection tree
// from the domain's box, so the claimed bound is the max over boxes that tile the domain.
#include <functional>

#include "check/chain_jets.h"
#include "check/checker.h"
#include "check/exact_data.h"
#include "check/read_exact.h"
#include "check/tight_cover.h"
#include <map>

namespace pbound::check {

namespace {
using nlohmann::json;

Rational rat(const json& v, const std::string& what) { return rational_of(v, what); }
std::vector<Rational> rats(const json& v, std::size_t n, const std::string& what) { return rationals_of(v, n, what); }
const json& field(const Fact& f, const char* key) {
  if (!f.data.is_object() || !f.data.contains(key)) throw Mismatch(f.id + ": missing data '" + key + "'");
  return f.data[key];
}
int order_of(const Fact& f, const CheckChain& c) {
  const json& o = field(f, "order");
  if (!o.is_number_integer() || o.get<int>() < 0 || o.get<int>() > c.p)
    throw Mismatch(f.id + ": the order must be in 0..p (the domain reduction holds for j <= p only)");
  return o;
}
// The parsed spec of the cited tight.spec fact; the last one is kept (a log has one spec and
// thousands of leaves), and reused only when its data are equal.
const CheckChain& parsed(const json& data) {
  thread_local json last_data;
  thread_local CheckChain last;
  thread_local bool have = false;
  if (!have || data != last_data) {
    last = chain_from_spec(data);
    last_data = data;
    have = true;
  }
  return last;
}
const CheckChain& spec_of(const Fact& f, const Earlier& e) { return parsed(e.cited(f, "tight.spec").data); }
Rational abs_max(const Rational& a, const Rational& b) { return std::max(abs_q(a), abs_q(b)); }

void check_spec(const Fact& f, const Earlier&) {
  CheckChain c = chain_from_spec(f.data);
  for (const Rational& R : rats(field(f, "R"), c.p, f.id + " R"))
    if (R <= 0) throw Mismatch(f.id + ": every R_j must be positive");
}

// docs/where-the-sup-lives.md (integrator chains): for j <= p, F_j(x) = F_j(clamp(x)) with
// every argument w_i clamped to |w_i| <= S_i, where sigma_i is constant on |r| >= S_i. So the
// sup over all states is the max over any box containing [-S_i, S_i] in each w_i.
void check_domain(const Fact& f, const Earlier& e) {
  const CheckChain& c = spec_of(f, e);
  if (field(f, "reduction") != "chain.clamp") throw Mismatch(f.id + ": unknown domain reduction");
  std::vector<Rational> S = rats(field(f, "S"), c.n, f.id + " S");
  std::vector<Rational> dlo = rats(field(f, "domain_lo"), c.n, f.id), dhi = rats(field(f, "domain_hi"), c.n, f.id);
  std::vector<Rational> lo = rats(field(f, "lo"), c.n, f.id), hi = rats(field(f, "hi"), c.n, f.id);
  for (int i = 0; i < c.n; ++i) {
    const auto& last = c.sigma_pos[i].back();
    if (S[i] < last.from) throw Mismatch(f.id + ": sigma_" + std::to_string(i + 1) + " is not constant beyond S");
    if (!(dlo[i] <= -S[i] && S[i] <= dhi[i])) throw Mismatch(f.id + ": the domain does not contain [-S, S]");
    if (!(dlo[i] <= lo[i] && lo[i] < hi[i] && hi[i] <= dhi[i])) throw Mismatch(f.id + ": the box is not in the domain");
  }
  bool whole = lo == dlo && hi == dhi;
  if (!f.data.contains("shard") && !whole) throw Mismatch(f.id + ": the box is not the whole domain and no shard is named");
}

void check_leaf(const Fact& f, const Earlier& e) {
  const CheckChain& c = spec_of(f, e);
  int j = order_of(f, c);
  std::vector<Rational> lo = rats(field(f, "lo"), c.n, f.id), hi = rats(field(f, "hi"), c.n, f.id);
  for (int i = 0; i < c.n; ++i)
    if (!(lo[i] <= hi[i])) throw Mismatch(f.id + ": empty box");
  std::vector<Rational> claim = rats(field(f, "enclosure"), 2, f.id + " enclosure");
  DInterval mine = enclose_chain(c, j, lo, hi);
  if (!(claim[0] <= mine.lo.exact() && mine.hi.exact() <= claim[1]))
    throw Mismatch(f.id + ": the claimed enclosure does not contain the checker's [" + exact_string(mine.lo.exact()) + ", " +
                   exact_string(mine.hi.exact()) + "]");
}

void check_witness(const Fact& f, const Earlier& e) {
  const CheckChain& c = spec_of(f, e);
  int j = order_of(f, c);
  std::vector<Rational> w = rats(field(f, "w"), c.n, f.id + " w"), x;
  Rational v = exact_chain(c, j, w, x);
  if (x != rats(field(f, "x"), c.n, f.id + " x")) throw Mismatch(f.id + ": the state x(w) differs");
  if (v != rat(field(f, "value"), f.id + " value")) throw Mismatch(f.id + ": U^(j) at the witness is " + exact_string(v));
}

void check_bound(const Fact& f, const Earlier& e) {
  const CheckChain& c = parsed(e.get("tight.spec").data);
  int j = order_of(f, c);
  const Fact& dom = e.cited(f, "tight.domain");
  std::vector<Rational> lo = rats(dom.data.at("lo"), c.n, dom.id), hi = rats(dom.data.at("hi"), c.n, dom.id);
  // Replay the tree: the cited leaves, in order, must be its leaves' boxes exactly.
  const json& tree = field(f, "tree");
  if (!tree.is_array()) throw Mismatch(f.id + ": the tree is not a list");
  std::vector<const Fact*> leaves;
  const Fact* witness = nullptr;
  for (const auto& id : f.cites) {
    const Fact& g = e.cited(f, id);
    if (g.rule == "tight.leaf") leaves.push_back(&g);
    if (g.rule == "tight.witness") witness = &g;
  }
  if (!witness) throw Mismatch(f.id + ": no witness cited");
  std::size_t pos = 0, next_leaf = 0;
  Rational upper = 0;
  std::function<void(std::vector<Rational>, std::vector<Rational>, int)> replay = [&](std::vector<Rational> a,
                                                                                    std::vector<Rational> b, int depth) {
    if (depth > 4000 || pos >= tree.size()) throw Mismatch(f.id + ": the tree ends early");
    const json& node = tree[pos++];
    if (node == "L") {
      if (next_leaf >= leaves.size()) throw Mismatch(f.id + ": more tree leaves than cited leaves");
      const Fact& L = *leaves[next_leaf++];
      if (L.data.value("order", -1) != j) throw Mismatch(L.id + ": a leaf of another order");
      if (rats(L.data.at("lo"), c.n, L.id) != a || rats(L.data.at("hi"), c.n, L.id) != b)
        throw Mismatch(L.id + ": its box is not the tree's leaf box");
      std::vector<Rational> en = rats(L.data.at("enclosure"), 2, L.id);
      upper = std::max(upper, abs_max(en[0], en[1]));
      return;
    }
    if (!node.is_array() || node.size() != 2 || !node[0].is_number_integer()) throw Mismatch(f.id + ": malformed tree node");
    int d = node[0];
    if (d < 0 || d >= c.n) throw Mismatch(f.id + ": split along a missing coordinate");
    Rational at = rat(node[1], f.id + " split");
    if (!(a[d] < at && at < b[d])) throw Mismatch(f.id + ": a split point outside its box");
    std::vector<Rational> b1 = b, a2 = a;
    b1[d] = at;
    a2[d] = at;
    replay(a, b1, depth + 1);
    replay(a2, b, depth + 1);
  };
  replay(lo, hi, 0);
  if (pos != tree.size() || next_leaf != leaves.size()) throw Mismatch(f.id + ": the tree and the cited leaves differ");
  if (upper != rat(field(f, "upper"), f.id)) throw Mismatch(f.id + ": upper is not the max over the leaves, " + exact_string(upper));
  if (witness->data.value("order", -1) != j) throw Mismatch(f.id + ": the witness is of another order");
  Rational lower = abs_q(rat(witness->data.at("value"), witness->id));
  if (lower != rat(field(f, "lower"), f.id)) throw Mismatch(f.id + ": lower is not |U^(j)| at the witness");
  std::vector<Rational> R = rats(e.get("tight.spec").data.at("R"), c.p, "R");
  Rational Rj = j >= 1 ? R[j - 1] : Rational(0);
  if (j >= 1 && rat(field(f, "R"), f.id) != Rj) throw Mismatch(f.id + ": R_j differs from the spec");
  std::string status = field(f, "status");
  // (a shard's verdict covers its slab only; combine_tight_shards gives the whole domain's)
  std::string expect = upper <= Rj ? "CERTIFIED" : lower > Rj ? "VIOLATED" : "UNDECIDED";
  if (status != expect) throw Mismatch(f.id + ": the status should be " + expect);
}
}  // namespace

json tight_final_claims(const std::vector<Fact>& facts, const Earlier& e) {
  const int p = integer(e.get("tight.spec").data, "p");
  std::map<int, const Fact*> bounds;
  for (const auto& f : facts)
    if (f.rule == "tight.bound") bounds[f.data.value("order", -1)] = &f;
  expect(!bounds.empty(), "the log bounds no order");
  json orders = json::array();
  for (const auto& [j, f] : bounds) {
    expect(j >= 0 && j <= p, "a bound of an order outside 0..p");
    orders.push_back({{"order", j}, {"status", f->data.at("status")}, {"upper", f->data.at("upper")}, {"lower", f->data.at("lower")}});
  }
  json claims = {{"system", "tight_chain"}, {"orders", orders}};
  // A shard's bounds hold on its slab only: the whole domain needs all N logs (tight_cover.h).
  if (e.has("tight.domain") && e.get("tight.domain").data.contains("shard")) claims["shard"] = e.get("tight.domain").data["shard"];
  return claims;
}

RuleCheckers tight_rule_checkers() {
  return {{"tight.spec", check_spec},
          {"tight.domain", check_domain},
          {"tight.leaf", check_leaf},
          {"tight.witness", check_witness},
          {"tight.bound", check_bound}};
}

}  // namespace pbound::check
