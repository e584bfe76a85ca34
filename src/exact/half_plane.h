#pragma once
// Where the roots of a rational polynomial lie relative to the imaginary axis, decided exactly.
//
// For chi with chi(0)... any degree >= 1: h = gcd(chi(s), chi(-s)) collects every root z whose
// mirror -z is also a root (with the smaller multiplicity); an imaginary root is its own mirror's
// conjugate, so h holds every imaginary root with its full multiplicity and g = chi / h has none.
// Then chi has no root with Re > 0 exactly when
//   * g is Hurwitz (Routh: every entry of the first column positive; g has no imaginary root,
//     so "not Hurwitz" means a root with Re > 0), and
//   * every root of h is imaginary: h(s) = s^e k(s^2), and the roots of h are imaginary iff
//     every root of k is real and <= 0 (counted on the square-free part of k, exact isolation).
// A root of h off the axis comes with its mirror, one of which has Re > 0.
#include "exact/poly.h"

namespace pbound {

// True when every root of p has Re < 0 (Routh-Hurwitz array, exact). Constants count as Hurwitz.
// Precondition: p != 0.
bool is_hurwitz(const QPoly& p);

// p(-s).
QPoly mirrored(const QPoly& p);

// True when every root of p (a polynomial with p(-s) = +-p(s)) lies on the imaginary axis.
bool all_roots_imaginary(const QPoly& p);

struct ImaginaryAxisSplit {
  bool right_half_plane_root = false;  // chi has a root with Re > 0
  QPoly critical;                      // monic; when no such root: the roots of chi with Re = 0
  QPoly stable;                        // chi / critical; when no such root: the roots with Re < 0
};

// Precondition: chi != 0.
ImaginaryAxisSplit split_imaginary_axis(const QPoly& chi);

// The monic square-free part p / gcd(p, p') (same distinct roots, each simple).
QPoly square_free_part(const QPoly& p);

}  // namespace pbound
