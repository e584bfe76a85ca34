#pragma once
// The part of a tight proof log that does not depend on the system (integrator chains:
// check/tight_rules.cpp; skew-symmetric systems: check/tight_skew_rules.cpp): the slab a
// domain fact names, the bisection tree of a bound fact replayed against its cited leaves, the
// bound as the max of the leaves' |enclosure|, the witnessed lower bound, the verdict, and the
// final claims of the log. Each family names its own rules (TightRules).
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "check/checker.h"
#include "check/dyadic_interval.h"
#include "exact/rational.h"

namespace pbound::check {

struct TightRules {
  std::string system;   // the claims' "system": "tight_chain", "tight_skew"
  std::string spec;     // the id (and rule) of the spec fact: "tight.spec"
  std::string domain;   // the id (and rule) of the domain fact: "tight.domain"
  std::string leaf, witness, bound;  // rule ids
  // The witness rule may prove a rational "lower" <= |U^(j)| instead of giving the value exactly
  // (skew systems with q > 1, whose value at a state is algebraic); its checker proves it.
  bool witness_may_claim_lower = false;
  int first_order = 1;  // every order first_order..p is bounded exactly once (chains: 1, the amplitude is R_0 by construction)
  // A mirror leaf "M" (the lower child of the root, split at 0 along coordinate k) is allowed
  // when this is set (docs/tight-bounds.md, "Symmetry"): the family's F_j is odd, so |F_j| over
  // the lower half w_k <= 0 of a box symmetric about 0 is |F_j| over the upper half. Chains: the
  // loop is linear, the checker builds every saturation on r < 0 as the odd extension of its
  // pieces on r >= 0 (chain_from_spec), and sigma(0) = 0 because tight.spec's check decided the
  // first piece is alpha r (check/saturation_membership.h).
  bool odd_feedback = false;
  // A box [a, b] in the log's coordinates that holds the point of a checked witness fact of
  // this family (n coordinates); the bound requires it inside the log's box.
  std::function<std::pair<std::vector<Rational>, std::vector<Rational>>(const Fact& witness, const Earlier&, std::size_t n)> witness_box;
};
// A leaf's claim [claim_lo, claim_hi] is about every point of its box (of its domain, for skew
// systems the hemisphere), so it holds when it holds on pieces that cover the box:
// `enclose(a, b)` (a DInterval containing U^(j) over the points of [a, b] in the domain, or
// nullopt when [a, b] is proven to hold none) inside the claim on the box, or, recursively, on
// its two halves split at the midpoint of the widest side, up to kLeafPieces pieces in all
// (docs/tight-bounds.md, "Slack policy": a finer method than the checker's own whole-box
// enclosure only costs time). Throws Mismatch with the whole box's enclosure otherwise.
constexpr int kLeafPieces = 64;
template <class Enclose>
void require_claim_on_pieces(const std::vector<Rational>& lo, const std::vector<Rational>& hi, const Rational& claim_lo,
                             const Rational& claim_hi, const Enclose& enclose) {
  std::function<bool(const std::vector<Rational>&, const std::vector<Rational>&, int)> holds = [&](const auto& a, const auto& b, int pieces) {
    const std::optional<DInterval> mine = enclose(a, b);
    if (!mine || (claim_lo <= mine->lo.exact() && mine->hi.exact() <= claim_hi)) return true;
    std::size_t widest = 0;
    for (std::size_t i = 1; i < a.size(); ++i)
      if (b[i] - a[i] > b[widest] - a[widest]) widest = i;
    if (pieces < 2 || b[widest] == a[widest]) return false;
    std::vector<Rational> mid_hi = b, mid_lo = a;
    mid_hi[widest] = mid_lo[widest] = (a[widest] + b[widest]) / 2;
    return holds(a, mid_hi, pieces / 2) && holds(mid_lo, b, pieces - pieces / 2);
  };
  if (holds(lo, hi, kLeafPieces)) return;
  const std::optional<DInterval> whole = enclose(lo, hi);  // not nullopt: the whole box would have held
  const DInterval& mine = *whole;
  throw Mismatch("the claimed enclosure does not contain the checker's [" + exact_string(mine.lo.exact()) + ", " +
                 exact_string(mine.hi.exact()) + "], nor do those of " + std::to_string(kLeafPieces) + " pieces of the box");
}

const TightRules& chain_tight_rules();
const TightRules& skew_tight_rules();
// The family whose spec rule this is, or nullptr.
const TightRules* tight_rules_for_spec(const std::string& spec_rule);

// parse(data), kept for the next call with the same data: a log has one spec and thousands of
// leaves that need it parsed (per thread and per T). "The same" is the same JSON text, not
// nlohmann's equality, which holds between 1 and 1.0: a field the parse refuses for its type
// must be refused whatever was parsed before, by this thread, in this or an earlier log.
template <class T, class Parse>
const T& parsed_once(const nlohmann::json& data, Parse parse) {
  thread_local std::string last_text;
  thread_local T last;
  thread_local bool have = false;
  std::string text = data.dump();
  if (!have || text != last_text) {
    have = false;  // a parse that throws leaves nothing cached
    last = parse(data);
    last_text = std::move(text);
    have = true;
  }
  return last;
}

// The earlier fact `id` (a spec or domain id), whose rule must be `id` too: an id alone
// could name a fact of another rule that was checked for something else. Throws Mismatch.
const Fact& named_fact(const Earlier& e, const std::string& id);

// A domain fact's box: domain_lo <= lo < hi <= domain_hi in each of the n coordinates, and
// [lo, hi] the whole domain unless the fact names a shard. Returns {lo, hi}.
std::pair<std::vector<Rational>, std::vector<Rational>> check_slab(const Fact& f, int n);

// A bound fact of order j over the cited domain's box [lo, hi] (n coordinates): the tree,
// replayed from [lo, hi], has the cited leaf facts (rule r.leaf, order j) as its leaves in
// preorder with exactly its leaf boxes; upper = max of their |enclosure|; lower = |value| of
// the cited witness (or its proven "lower", see witness_may_claim_lower) (rule r.witness, order j),
// whose point lies in [lo, hi]; lower <= upper (so a larger value refutes the leaves); the
// status against R_j (R_j absent: compared with 0 and no "R" field checked). Throws Mismatch.
void check_tight_bound(const Fact& f, const Earlier& e, const TightRules& r, int j, int n, const std::optional<Rational>& Rj);

// The final claims: every order's status and bounds, and the shard when the domain names one.
// Throws Mismatch unless every order r.first_order..p is bounded by exactly one bound fact.
nlohmann::json tight_claims(const std::vector<Fact>& facts, const Earlier& e, const TightRules& r);

}  // namespace pbound::check
