#pragma once
// The checker's own decision that a saturation given by polynomial pieces on r >= 0 (odd
// extension) is in S(p) (the paper's Definition 2) and bounded by sigma_max, with its 4-tuple
// (sigma_max, L, S, alpha): shared by the recursion's chain.saturation rule and the tight
// rules, which both rest on it (Theorem 1's gains use the 4-tuple; the clamp of the domain uses
// the constant zone).
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "check/sturm.h"
#include "exact/poly.h"

namespace pbound::check {

struct SaturationPieceQ {
  Rational from;
  Bound to;  // nullopt: +infinity
  QPoly poly;
};

struct SaturationTuple {
  Rational sigma_max, L, S, alpha;
  std::size_t linear_end = 0;        // pieces 0..linear_end are alpha r (L is their end)
  std::size_t saturation_begin = 0;  // pieces saturation_begin.. are sigma_max (S is its start)
};

// A saturation's pieces on r >= 0 as a spec gives them, [{from, to, coefficients}], the
// unbounded last piece's `to` spelled `infinity` ("inf" in chain.spec, null in tight.spec).
// Throws Mismatch naming `what`. Whether they make a saturation is decide_membership's.
std::vector<SaturationPieceQ> read_saturation(const nlohmann::json& pieces, const nlohmann::json& infinity, const std::string& what);

// Decides exactly: pieces contiguous from 0 with only the last unbounded; the first piece
// alpha r (alpha > 0); the last a positive constant; derivatives 0..p equal at every
// breakpoint; 0 < sigma <= sigma_max on every piece in between (Sturm). Oddness and C^p at 0
// follow from alpha r near 0. Throws Mismatch naming what fails.
SaturationTuple decide_membership(const std::vector<SaturationPieceQ>& pieces, int p);

}  // namespace pbound::check
