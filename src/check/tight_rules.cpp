// Checkers of the "tight.*" rules (proof/emit/tight_facts.h): every leaf of a branch-and-bound
// cover is re-enclosed with the checker's own arithmetic (check/chain_jets.h on
// check/dyadic_interval.h: 62-bit integer mantissas rounded outward by integer shifts), the
// witness is re-evaluated in exact rationals, and the cover is replayed as a bisection tree
// from the domain's box (check/tight_tree.h), so the claimed bound is the max over boxes that
// tile the domain.
#include "check/chain_gains.h"
#include "check/chain_jets.h"
#include "check/chain_leaf.h"
#include "check/checker.h"
#include "check/read_exact.h"
#include "check/tight_tree.h"

namespace pbound::check {

namespace {
using nlohmann::json;

const CheckChain& parsed(const json& data) { return parsed_once<CheckChain>(data, chain_from_spec); }
const CheckChain& spec_of(const Fact& f, const Earlier& e) { return parsed(e.cited(f, "tight.spec").data); }

// The closed loop is Theorem 1's: every saturation is in S(p) (decided exactly), the parameters
// meet the theorem's hypotheses, and the gains k_i, a_i are the ones the checker derives from
// lambda, R_0, mu^max and the saturations' 4-tuples (check/chain_gains.h). The clamp of the
// domain and the GAS of the loop rest on that structure, so gains given any other way fail.
void check_spec(const Fact& f, const Earlier&) {
  const CheckChain& c = parsed(f.data);
  if (field(f.data, "system") != "integrator_chain") throw Mismatch(f.id + ": not an integrator_chain");
  for (const Rational& R : rationals_of(field(f.data, "R"), c.p, f.id + " R"))
    if (R <= 0) throw Mismatch(f.id + ": every R_j must be positive");
  std::vector<SaturationTuple> tuples;
  for (int i = 0; i < c.n; ++i) {
    std::vector<SaturationPieceQ> pieces;
    for (const auto& pc : c.sigma_pos[i]) pieces.push_back({pc.from, pc.to_inf ? Bound() : Bound(pc.to), QPoly(pc.c)});
    tuples.push_back(decide_membership(pieces, c.p));
  }
  const Rational lambda = rational_of(field(f.data, "lambda"), f.id + " lambda");
  ChainGains g = theorem1_gains(tuples, rationals_of(field(f.data, "mu_max"), c.n - 1, f.id + " mu_max"),
                                rational_of(field(f.data, "R0"), f.id + " R0"), lambda);
  for (int i = 0; i < c.n; ++i)
    if (g.k[i] != c.k[i]) throw Mismatch(f.id + ": k_" + std::to_string(i + 1) + " is not Theorem 1's gain at lambda = " + exact_string(lambda));
  if (g.a != c.a) throw Mismatch(f.id + ": the a_i are not Theorem 1's at lambda = " + exact_string(lambda));
}

// docs/where-the-sup-lives.md (integrator chains): for j <= p, F_j(x) = F_j(clamp(x)) with
// every argument w_i clamped to |w_i| <= S_i, where sigma_i is constant on |r| >= S_i. So the
// sup over all states is the max over any box containing [-S_i, S_i] in each w_i.
void check_domain(const Fact& f, const Earlier& e) {
  const CheckChain& c = spec_of(f, e);
  if (field(f.data, "reduction") != "chain.clamp") throw Mismatch(f.id + ": unknown domain reduction");
  // The clamp's premise (step 2 of the argument): in r = K x each r_i' involves only r_l, l > i,
  // and u, so K A K^-1 is strictly upper triangular. Theorem 1's gains (checked with the spec)
  // have it by construction; it is decided again here because the reduction rests on it.
  for (int i = 0; i < c.n; ++i)
    for (int col = 0; col <= i; ++col)
      if (c.Ar[i][col] != 0) throw Mismatch(f.id + ": K A K^-1 is not strictly upper triangular, so the clamp does not hold");
  std::vector<Rational> S = rationals_of(field(f.data, "S"), c.n, f.id + " S");
  std::vector<Rational> dlo = rationals_of(field(f.data, "domain_lo"), c.n, f.id), dhi = rationals_of(field(f.data, "domain_hi"), c.n, f.id);
  for (int i = 0; i < c.n; ++i) {
    const auto& last = c.sigma_pos[i].back();
    if (S[i] < last.from) throw Mismatch(f.id + ": sigma_" + std::to_string(i + 1) + " is not constant beyond S");
    if (!(dlo[i] <= -S[i] && S[i] <= dhi[i])) throw Mismatch(f.id + ": the domain does not contain [-S, S]");
  }
  check_slab(f, c.n);
}

void check_leaf(const Fact& f, const Earlier& e) {
  const CheckChain& c = spec_of(f, e);
  int j = integer_in(f.data, "order", 0, c.p);
  std::vector<Rational> lo = rationals_of(field(f.data, "lo"), c.n, f.id), hi = rationals_of(field(f.data, "hi"), c.n, f.id);
  for (int i = 0; i < c.n; ++i)
    if (!(lo[i] <= hi[i])) throw Mismatch(f.id + ": empty box");
  std::vector<Rational> claim = rationals_of(field(f.data, "enclosure"), 2, f.id + " enclosure");
  require_claim_on_pieces(lo, hi, claim[0], claim[1], [&](const std::vector<Rational>& a, const std::vector<Rational>& b) {
    return enclose_leaf(c, j, a, b, claim[0], claim[1]);
  });
}

void check_witness(const Fact& f, const Earlier& e) {
  const CheckChain& c = spec_of(f, e);
  int j = integer_in(f.data, "order", 0, c.p);
  std::vector<Rational> w = rationals_of(field(f.data, "w"), c.n, f.id + " w"), x;
  Rational v = exact_chain(c, j, w, x);
  if (x != rationals_of(field(f.data, "x"), c.n, f.id + " x")) throw Mismatch(f.id + ": the state x(w) differs");
  if (v != rational_of(field(f.data, "value"), f.id + " value")) throw Mismatch(f.id + ": U^(j) at the witness is " + exact_string(v));
}

void check_bound(const Fact& f, const Earlier& e) {
  const CheckChain& c = parsed(named_fact(e, "tight.spec").data);
  int j = integer_in(f.data, "order", 0, c.p);
  std::optional<Rational> Rj;  // order 0 (not bounded for chains) is compared with 0
  if (j >= 1) Rj = rationals_of(e.get("tight.spec").data.at("R"), c.p, "R")[j - 1];
  check_tight_bound(f, e, chain_tight_rules(), j, c.n, Rj);
}
}  // namespace

// The amplitude is no bound fact: |U| = a_n |sigma_n| <= a_n sigma_n^max = R_0, with equality
// where sigma_n saturates (the checked gains have a_n = R_0 / sigma_n^max).
json tight_final_claims(const std::vector<Fact>& facts, const Earlier& e) {
  json claims = tight_claims(facts, e, chain_tight_rules());
  claims["amplitude"] = named_fact(e, "tight.spec").data.at("R0");
  claims["lambda"] = named_fact(e, "tight.spec").data.at("lambda");  // the gain the checked k, a are of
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
