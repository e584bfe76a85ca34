#pragma once
// The checker's enclosure of F_j over a leaf box of a tight chain log (rule tight.leaf): the
// mean-value forms (check/chain_jets.h), and, where every saturation argument stays in one
// polynomial piece over the box, the range of a second-order Taylor model, alone when it fits
// in the claim, else intersected with the mean-value forms. Either is an enclosure, so their
// intersection is one; the claim only decides how much work is done, never what is accepted.
#include "check/chain_jets.h"

namespace pbound::check {

DInterval enclose_leaf(const CheckChain& c, int j, const std::vector<Rational>& lo, const std::vector<Rational>& hi,
                       const Rational& claim_lo, const Rational& claim_hi);

}  // namespace pbound::check
