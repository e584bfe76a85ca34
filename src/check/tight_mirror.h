#pragma once
// The mirror leaf of a tight chain log (docs/tight-bounds.md, "Symmetry"): the lower half
// w_k <= 0 of a box symmetric about 0 is the mirror image of its upper half, and
// |F_j(-w)| = |F_j(w)|, so the upper half's leaves bound |F_j| over the whole box.
#include <vector>

#include "check/checker.h"
#include "exact/rational.h"

namespace pbound::check {

// Throws Mismatch unless the root box [lo, hi] is symmetric about 0 (lo = -hi exactly, with
// lo_k < 0). F_j is odd, the argument's other premise: the chain's loop is linear, the checker
// builds every saturation on r < 0 as the odd extension of its pieces on r >= 0
// (chain_from_spec), and sigma(0) = 0 holds because tight.spec's check decided the first piece
// is alpha r (check/saturation_membership.h).
void check_chain_mirror(const Earlier& e, const std::vector<Rational>& lo, const std::vector<Rational>& hi, int k);

}  // namespace pbound::check
