#pragma once
// Saturation functions of the class S(p) (paper, Section 2.2, Definition 2): odd, C^p,
// r sigma(r) > 0 for r != 0, linear (alpha r) on [0, L], constant (sigma_max) beyond S.
// A Saturation is given on r >= 0 by polynomial pieces; r < 0 follows by oddness.
#include <optional>
#include <string>
#include <vector>

#include "exact/extremum.h"
#include "exact/input_error.h"
#include "exact/poly.h"

namespace pbound {

struct SaturationPiece {
  Rational from;
  std::optional<Rational> to;  // nullopt: +infinity
  QPoly poly;                  // sigma(r) = poly(r) for from <= r <= to
};

class Saturation {
 public:
  Saturation() = default;
  Saturation(std::vector<SaturationPiece> pieces, std::string description);
  const std::vector<SaturationPiece>& pieces() const { return pieces_; }
  const std::string& description() const { return description_; }

  // Index of the piece holding |r| (the left one at a breakpoint).
  std::size_t piece_index(const Rational& abs_r) const;
  Rational operator()(const Rational& r) const;  // exact, odd extension

  // "r if |r| <= 1; sign(r)(-4 + 15|r| - ...) if 1 <= |r| <= 3/2; ...", in variable `var`.
  std::string formula(const std::string& var = "r") const;

 private:
  std::vector<SaturationPiece> pieces_;
  std::string description_;
};

// The 4-tuple (sigma_max, L, S, alpha) of Definition 2.
struct SaturationParams {
  Rational sigma_max, L, S, alpha;
};

// What S(p) membership was decided on (Definition 2), kept for reports and proof logs.
struct BreakpointContact {
  Rational r;                        // a breakpoint between two pieces
  std::vector<Rational> derivatives;  // sigma^(k)(r), k = 0..p, equal from both sides
};

struct Membership {
  SaturationParams params;
  std::size_t linear_end = 0;        // pieces 0..linear_end are alpha r (so L = their end)
  std::size_t saturation_begin = 0;  // pieces saturation_begin.. are sigma_max (so S = its start)
  std::vector<BreakpointContact> breakpoints;
  // The pieces strictly between, on each of which 0 < sigma(r) <= sigma_max was decided exactly.
  std::vector<std::size_t> transition_pieces;
};

// Which requirement of Definition 2 (or |sigma| <= sigma_max) failed, and where.
enum class MembershipCheck { Structure, LinearZone, SaturationZone, Smoothness, Sign, Bound };

struct MembershipFailure : InputError {
  MembershipFailure(const std::string& field, const std::string& problem, MembershipCheck check,
                    std::optional<Rational> at, int derivative_order)
      : InputError(field, problem), check(check), at(std::move(at)), derivative_order(derivative_order) {}
  MembershipCheck check;
  std::optional<Rational> at;  // the breakpoint (Smoothness) or the start of the failing piece
  int derivative_order;        // Smoothness: the first order that differs; -1 otherwise
};

// Decides exactly that sigma is in S(p) and also bounded by sigma_max (which the Assertion-2
// bounds use: |mu_i| <= mu_i^max). Throws MembershipFailure otherwise.
Membership check_membership(const Saturation& sigma, int p, const std::string& field);

// Refuses, before any root isolation, a saturation whose exact decision would exceed the
// isolation budget (exact/isolation_budget.h): every polynomial the membership check and the
// extrema of Lemma 2 isolate for orders up to p (derivatives 0..p+1 of each piece, the gaps to
// sigma_max and to alpha r) is checked. Throws InputError(field, ...) naming the piece.
void check_saturation_cost(const Saturation& sigma, int p, const std::string& field);

// The S(2) function of the paper's Section 4.1, constants (2, 1, 2, 1).
Saturation paper_quartic();

// Lowest-degree polynomial transition on [L, S] joining alpha r to the constant sigma_max
// with all derivatives up to order p continuous (degree <= 2p + 1, exact coefficients).
// Throws InputError(field, ...) for impossible parameters; membership is checked by the caller.
Saturation hermite_saturation(int p, const Rational& sigma_max, const Rational& L, const Rational& S,
                              const Rational& alpha, const std::string& field);

// Certified extrema over r >= 0 of functions built from sigma, piece by piece:
// sup_r |sigma^(a)(r)|  (sigma-bar_a of Lemma 2).
CertifiedExtremum max_abs_derivative(const Saturation& sigma, int a);
// sup_{0 <= r <= T} |alpha r - sigma(r)|  (the b_{mu_i} of Section 3.1, in sigma's scale).
CertifiedExtremum max_abs_linear_gap(const Saturation& sigma, const Rational& alpha, const Rational& T);
// sigma(r)/r: its minimum over (0, T] or its maximum over r > 0 (b-under and b-over).
CertifiedExtremum min_slope(const Saturation& sigma, const Rational& T);
CertifiedExtremum max_slope(const Saturation& sigma);

}  // namespace pbound
