#include "check/chain_leaf.h"

#include <exception>

namespace pbound::check {

// Accepted: the mean-value forms fit, or (single pieces) their intersection with the Taylor
// model's range does. The Taylor model alone fitting implies the latter; it is the cheaper of
// the two and fits on most leaves, so it is tried first. A Taylor model that fails (exponent
// overflow on damaged data) matters only where the mean-value forms do not fit, as before.
DInterval enclose_leaf(const CheckChain& c, int j, const std::vector<Rational>& lo, const std::vector<Rational>& hi,
                       const Rational& claim_lo, const Rational& claim_hi) {
  auto inside = [&](const DInterval& e) { return claim_lo <= e.lo.exact() && e.hi.exact() <= claim_hi; };
  const std::optional<std::vector<int>> pieces = single_pieces(c, lo, hi);
  std::optional<DInterval> taylor;
  std::exception_ptr taylor_failed;
  if (pieces) {
    try {
      taylor = enclose_chain_taylor(c, j, lo, hi, *pieces);
    } catch (...) {
      taylor_failed = std::current_exception();
    }
    if (taylor && inside(*taylor)) return *taylor;
  }
  DInterval mine = enclose_chain(c, j, lo, hi), both;
  if (!pieces || inside(mine)) return mine;
  if (taylor_failed) std::rethrow_exception(taylor_failed);
  return intersect(mine, *taylor, both) ? both : mine;  // both contain F over the box; disjoint cannot happen
}

}  // namespace pbound::check
