#pragma once
// The checker's enclosure of F_j over a leaf box of a tight chain log (rule tight.leaf): the
// mean-value forms (check/chain_jets.h), and, where they do not fit in the claim and every
// saturation argument stays in one polynomial piece over the box, intersected with the range
// of a second-order Taylor model. Either is an enclosure, so their intersection is one; the
// claim only decides how much work is done, never what is accepted.
#include "check/chain_jets.h"

namespace pbound::check {

DInterval enclose_leaf(const CheckChain& c, int j, const std::vector<Rational>& lo, const std::vector<Rational>& hi,
                       const Rational& claim_lo, const Rational& claim_hi);

}  // namespace pbound::check
