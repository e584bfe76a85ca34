#pragma once
// The checker's own decision that every root of a rational polynomial has a negative real part
// (the stable factor of an LTI reduction), by the Hurwitz criterion on exact determinants: a
// different route from the producer's Routh array (exact/half_plane.h), so that one mistake
// cannot sit in both.
#include "exact/poly.h"

namespace pbound::check {

// Every root of p has Re < 0 (true for a nonzero constant; false for the zero polynomial).
bool hurwitz(QPoly p);

}  // namespace pbound::check
