#include "check/tight_mirror.h"

#include "check/chain_jets.h"
#include "check/tight_tree.h"

namespace pbound::check {

void check_chain_mirror(const Earlier& e, const std::vector<Rational>& lo, const std::vector<Rational>& hi, int k) {
  const CheckChain& c = parsed_once<CheckChain>(named_fact(e, "tight.spec").data, chain_from_spec);
  if (static_cast<int>(lo.size()) != c.n || k < 0 || k >= c.n) throw Mismatch("mirror leaf: no such coordinate");
  for (int i = 0; i < c.n; ++i)
    if (lo[i] != -hi[i]) throw Mismatch("mirror leaf: the box is not symmetric about 0");
  if (!(lo[k] < 0)) throw Mismatch("mirror leaf: the box has no lower half");
}

}  // namespace pbound::check
