#pragma once
// The checker's own jets of U^(j) for the nested-saturation chain feedback, from the data of a
// "tight.spec" fact (gains k_i, a_i, the saturations' pieces on r >= 0): nothing of the
// producer's code. Three evaluations:
//   enclose  an enclosure of F_j over a box of saturation arguments w, by the mean-value form
//            F(c) + grad F(box) . (box - c) on dyadic intervals with gradients
//            (check/dyadic_interval.h): at the midpoint over the box, and for each end over
//            the face where F is extreme in the coordinates its own gradient shows monotone,
//            at Baumann's optimal center for that end; intersected with the natural extension;
//   taylor   on a box where every saturation argument stays in one polynomial piece, the
//            range of a second-order Taylor model of F_j (check/dyadic_taylor.h);
//   exact    F_j at a rational point w, and the state x(w), in exact rationals.
// The jets themselves: check/chain_series.h.
// Both run the loop in the coordinates r = K x (r' = K A K^{-1} r + K b u), where the
// saturation arguments are w_i = r_i + a_{i-1} sigma_{i-1}(w_{i-1}).
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "check/dyadic_interval.h"
#include "exact/rational.h"

namespace pbound::check {

struct CheckPiece {
  bool from_inf = false;  // the mirrored last piece starts at -infinity
  Rational from;
  bool to_inf = false;
  Rational to;
  std::vector<Rational> c;  // coefficients, constant first
  // The same as dyadic enclosures (converted once: conversions divide big integers).
  std::vector<DInterval> cd;
  Dyadic from_d, to_d;  // from rounded down, to rounded up
};

struct CheckChain {
  int n = 0, p = 0;
  std::vector<std::vector<Rational>> k, Kinv, Ar;  // K, K^{-1}, K A K^{-1}
  std::vector<Rational> a, br;                     // a_i, K b
  std::vector<DInterval> a_d, br_d;                // their dyadic enclosures
  std::vector<std::vector<DInterval>> Ar_d;
  std::vector<std::vector<CheckPiece>> sigma;      // on the whole line (r < 0 by oddness), ascending
  std::vector<std::vector<CheckPiece>> sigma_pos;  // as given, r >= 0
};

// Parses and validates a tight.spec fact's data. Throws Mismatch on malformed data, a
// singular K, or saturations that are not odd, C^p, contiguous, constant at the end.
CheckChain chain_from_spec(const nlohmann::json& data);

// Contains F_j(w) for every w in [lo, hi] (the mean-value forms). Precondition: lo <= hi, j <= p.
DInterval enclose_chain(const CheckChain& c, int j, const std::vector<Rational>& lo, const std::vector<Rational>& hi);
// Per level, the piece (index into CheckChain::sigma[i]) whose closed domain holds [lo_i, hi_i];
// nullopt when some level's range crosses a breakpoint.
std::optional<std::vector<int>> single_pieces(const CheckChain& c, const std::vector<Rational>& lo, const std::vector<Rational>& hi);
// Contains F_j over [lo, hi] when every level stays in the given piece: the range of a
// second-order Taylor model of F_j over the box (check/dyadic_taylor.h).
DInterval enclose_chain_taylor(const CheckChain& c, int j, const std::vector<Rational>& lo, const std::vector<Rational>& hi,
                               const std::vector<int>& pieces);
// F_j at w exactly; x receives the state x(w).
Rational exact_chain(const CheckChain& c, int j, const std::vector<Rational>& w, std::vector<Rational>& x);

}  // namespace pbound::check
