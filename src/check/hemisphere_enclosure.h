#pragma once
// The checker's own enclosures of a polynomial P(w, tau) of the hemisphere field (the exact
// U^(j) at a given beta, check/skew_field.h) over a box of (w, tau), on its outward-rounded
// dyadic intervals (check/dyadic_interval.h): the mean-value form P(c) + grad P(box) . (box - c)
// at the box's midpoint c, intersected with the natural interval extension. Even powers of an
// interval containing 0 start at 0, as in the producer (optimize/tight_skew.h), so that, term by
// term, the checker's enclosure lies inside the producer's double-precision one.
// And the exact narrowing of a box to the hemisphere |w|_D^2 + tau^(2q) = 1.
#include <vector>

#include "check/dyadic_interval.h"
#include "exact/mpoly.h"

namespace pbound::check {

class BoxPolynomial {
 public:
  BoxPolynomial() = default;
  // P with its coefficients evaluated at beta; its partial derivatives in every variable.
  BoxPolynomial(const MPoly& P, const Rational& beta);
  // Contains P(v) for every v in [lo, hi]. Precondition: lo <= hi, one entry per variable.
  DInterval enclose(const std::vector<Rational>& lo, const std::vector<Rational>& hi) const;

 private:
  struct Term {
    DInterval c;
    Exponents e;
  };
  using Terms = std::vector<Term>;
  // sum c v^e, with pw[i][k] an enclosure of v_i^k.
  static DInterval eval(const Terms& P, const std::vector<std::vector<DInterval>>& pw);
  std::vector<std::vector<DInterval>> powers(const std::vector<DInterval>& v) const;
  Terms p_;
  std::vector<Terms> grad_;
  int nv_ = 0, degree_ = 0;
};

// Narrows [lo, hi] (variables w_1..w_n, tau) to a box that still holds every point of it on the
// hemisphere |w|_D^2 + tau^(2q) = 1 (|w|_D^2 = sum D_i w_i^2, the D_i > 0; empty metric: D = I):
// each D_i w_i^2 (and tau^(2q)) lies within 1 minus the exact range of the other terms, so |w_i|
// lies between rational roots rounded outward (2^-64). False when the box is proven to hold no
// such point (then lo, hi are unspecified). Decided in exact rationals.
bool contract_to_hemisphere(std::vector<Rational>& lo, std::vector<Rational>& hi, int q,
                            const std::vector<Rational>& metric = {});
// True when contract_to_hemisphere proves that no point of [lo, hi] is on the hemisphere.
bool misses_hemisphere(std::vector<Rational> lo, std::vector<Rational> hi, int q, const std::vector<Rational>& metric = {});

}  // namespace pbound::check
