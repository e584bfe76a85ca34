#pragma once
// General single-input LTI systems x' = A x + b u reduced, exactly over Q, to the two classes
// the paper certifies (Section 2.1, then Case 1 / Case 2). docs/lti.md has the argument.
//
//  1. chi_A splits into critical(s) (roots with Re = 0) and stable(s) (Re < 0) without
//     factoring (exact/half_plane.h); a root with Re > 0 is rejected.
//  2. x2 = Pi x, the rows of Pi a rational basis of ker critical(A'): Pi annihilates the stable
//     invariant subspace ker stable(A), and Pi A = A2 Pi, so x2' = A2 x2 + B2 u (B2 = Pi b)
//     does not involve the rest of the state. (A, b) is stabilizable iff (A2, B2) is controllable.
//  3. Case 1 (critical = s^r): z = T x2 with T A2 = J_r T, T B2 = e_r (integrator chain).
//     Case 2 (critical square-free, at most a simple zero): a rational Q > 0 with
//     A2'Q + Q A2 = 0, Q = L D L' (L unit lower triangular, D > 0 diagonal), y = L' x2:
//     F = L' A2 L'^-1 is skew-symmetric in the metric D (F'D + DF = 0), g = L' B2.
// Every identity is checked exactly here; a failure is a logic_error (a bug), a system the
// paper does not cover is an InputError("system", reason).
#include <string>
#include <vector>

#include "exact/linear_algebra.h"
#include "exact/poly.h"

namespace pbound {

enum class LtiCase { IntegratorChain, SkewSymmetric };

struct LtiReduction {
  int n = 0, r = 0;  // state dimension, critical dimension
  RationalMatrix A;
  std::vector<Rational> b;
  QPoly chi, critical, stable;  // chi = critical * stable
  RationalMatrix Pi;            // r x n: x2 = Pi x
  RationalMatrix A2;            // r x r: Pi A = A2 Pi
  std::vector<Rational> B2;     // Pi b
  LtiCase kind = LtiCase::IntegratorChain;
  RationalMatrix T;             // r x r: critical coordinates -> certified coordinates
  RationalMatrix M;             // r x n: M = T Pi, the certified coordinates of a state x
  RationalMatrix F;             // T A2 T^-1: J_r (Case 1) or D-skew (Case 2)
  std::vector<Rational> g;      // T B2: e_r (Case 1)
  RationalMatrix Q;             // Case 2: Q > 0 with A2'Q + Q A2 = 0 (x2'Q x2 = |T x2|_D^2)
  std::vector<Rational> D;      // Case 2: the diagonal metric of the certified coordinates
  RationalMatrix E;             // n x r right inverse of M (M E = I): a state with given coordinates
  int frequencies = 0;          // Case 2: the distinct |omega| of the critical eigenvalues (0 included)
};

// Throws InputError("system", ...) for systems outside the paper: an eigenvalue with Re > 0,
// A Hurwitz (nothing to stabilize), an uncontrollable critical part, a repeated imaginary
// pair, a zero eigenvalue of multiplicity >= 2 together with nonzero imaginary ones.
// Preconditions: A is n x n, n >= 1, b has n entries.
LtiReduction lti_reduce(const RationalMatrix& A, const std::vector<Rational>& b);

// Q > 0 with A'Q + Q A = 0 for A with simple eigenvalues on the imaginary axis: the projection
// of I onto ker(Q -> A'Q + QA) along its range (docs/lti.md: the time average of e^{A't}e^{At}).
RationalMatrix invariant_quadratic_form(const RationalMatrix& A);

// Case 2: the whole family of invariant forms, in coordinates that do not depend on how the
// plant was written. In the Krylov coordinates w (x2 = K w, K = [B2, A2 B2, ..., A2^(r-1) B2]),
// A_w = K^-1 A2 K is the companion matrix of critical(s), and the invariant forms of A_w are
//   Q_w(theta) = Q0_w (theta_0 I + theta_1 A_w^2 + ... + theta_{m-1} A_w^(2(m-1))),
// Q0_w = invariant_quadratic_form(A_w), m = frequencies (docs/lti.md: a positive scale per
// frequency; Q_w(theta) > 0 iff theta_0 - theta_1 w^2 + theta_2 w^4 ... > 0 at every frequency w).
// Same critical(s), same theta: the same certified system (F, g, D), whatever the coordinates.
int invariant_form_dimension(const LtiReduction& R);  // m (0 in Case 1)
// Q_w(theta). Throws InputError("invariant_form", ...) unless theta has m entries.
RationalMatrix krylov_invariant_form(const LtiReduction& R, const std::vector<Rational>& theta);
// Re-frames a Case 2 reduction on Q_w(theta): y = L' w with Q_w = L D L', so T = L' K^-1,
// Q = K^-T Q_w K^-1, and F, g, M, E follow (every identity checked exactly). Throws
// InputError("invariant_form", ...) in Case 1 or when Q_w(theta) is not positive definite.
void use_invariant_form(LtiReduction& R, const std::vector<Rational>& theta);

// Q = L D L' with L unit lower triangular; empty D when Q is not positive definite.
struct LdlFactor {
  RationalMatrix L;
  std::vector<Rational> D;
};
LdlFactor ldl_factor(const RationalMatrix& Q);

}  // namespace pbound
