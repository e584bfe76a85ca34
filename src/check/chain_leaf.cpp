#include "check/chain_leaf.h"

namespace pbound::check {

DInterval enclose_leaf(const CheckChain& c, int j, const std::vector<Rational>& lo, const std::vector<Rational>& hi,
                       const Rational& claim_lo, const Rational& claim_hi) {
  auto inside = [&](const DInterval& e) { return claim_lo <= e.lo.exact() && e.hi.exact() <= claim_hi; };
  DInterval mine = enclose_chain(c, j, lo, hi);
  if (inside(mine)) return mine;
  const std::optional<std::vector<int>> pieces = single_pieces(c, lo, hi);
  if (!pieces) return mine;
  DInterval both, taylor = enclose_chain_taylor(c, j, lo, hi, *pieces);
  return intersect(mine, taylor, both) ? both : mine;  // both contain F over the box; disjoint cannot happen
}

}  // namespace pbound::check
