#pragma once
// The mirror leaf of a tight chain log (docs/tight-bounds.md, "Symmetry"): the lower half
// w_k <= 0 of a box symmetric about 0 is the mirror image of its upper half, and
// |F_j(-w)| = |F_j(w)|, so the upper half's leaves bound |F_j| over the whole box.
#include <vector>

#include "check/checker.h"
#include "exact/rational.h"

namespace pbound::check {

// Throws Mismatch unless the root box [lo, hi] is symmetric about 0 (lo = -hi exactly, with
// lo_k < 0) and the cited tight.spec makes F_j odd: every saturation is the odd extension of
// its pieces on r >= 0 with sigma(0) = 0, in the chain's linear loop (the premises of the
// argument in docs/tight-bounds.md, each re-checked here from the spec, not from the log).
void check_chain_mirror(const Earlier& e, const std::vector<Rational>& lo, const std::vector<Rational>& hi, int k);

}  // namespace pbound::check
