#pragma once
// Theorem 2 (skew-symmetric systems, Section 3.2) made constructive and exact.
// For the feedback nu(x) = -beta b'x / (1 + |x|^2)^alpha the certificate gives, for every
// order j = 1..p, a polynomial M_j(beta) with nonnegative exact rational coefficients such that
// sup_t |U^(j)(t)| <= M_j(beta) along every trajectory, for every beta > 0; and the amplitude
// bound sup |U| = c_0 beta with c_0 an exact algebraic number (c_0^(2q) rational). From these:
// the largest certified beta (exact root, rational lower approximation) or verdicts at a beta.
// The method (hemisphere coordinates, Lie derivatives, monomial sups) is in
// docs/skew-certificate.md and in skew_certificate.cpp.
#include <optional>
#include <string>
#include <vector>

#include "certify/hemisphere_bound.h"
#include "certify/hemisphere_field.h"
#include "exact/mpoly.h"
#include "exact/real_roots.h"
#include "certify/skew_problem.h"

namespace pbound {

// sup_x |nu(x)| = c0 beta, where c0 = |b| gamma^(gamma/2) / (1 + gamma)^((1 + gamma)/2),
// gamma = 2 alpha - 1 = m/q; c0^(2q) = c0_power exactly, c0_upper >= c0 (exact when rational).
struct AmplitudeBound {
  Rational c0_power;
  int root = 2;  // 2q
  Rational c0_upper;
  bool c0_exact = false;
};

// The largest beta with M_j(beta) <= R_j for j = 1..p and c0 beta <= R_0.
struct BetaMax {
  int binding_order = 0;  // 0: the amplitude binds; j >= 1: order j binds
  RealRoot exact;         // beta_max is the unique root of exact.poly in [exact.lo, exact.hi]
  Rational lower;         // rational <= beta_max within 1e-12 relative; every inequality verified at it
};

struct SkewVerdict {
  int order;       // 0 = amplitude
  Rational R;      // R_order
  Rational value;  // M_j(beta) exactly (j >= 1); c0_upper beta for the amplitude (an upper bound)
  bool holds;      // decided exactly (for j = 0: (c0 beta)^(2q) <= R_0^(2q))
};

// The bound of one power of beta in U^(j): sup_H |P_{j,k}| <= bound.upper.
struct BetaPowerBound {
  int beta_power;
  HemisphereBound bound;
};

struct SkewCertificate {
  SkewProblem problem;
  HemisphereField field;
  std::vector<MPoly> U;  // U[j] = U^(j) as a polynomial on the hemisphere, j = 0..p
  std::vector<QPoly> M;  // M[j-1] = M_j(beta), j = 1..p
  std::vector<std::vector<BetaPowerBound>> M_parts;  // [j-1]: the powers of beta present in U^(j)
  AmplitudeBound amplitude;
  BetaMax beta_max;
  std::vector<std::optional<RealRoot>> order_roots;  // [j]: beta_j (nullopt: order j never binds)
  Rational beta_used;                // the given beta, or beta_max.lower
  std::vector<SkewVerdict> verdicts;  // orders 0..p at beta_used
};

// The phases, in order (skew_certificate runs them all).
// The hypotheses of Theorem 2, decided exactly: std::logic_error unless A' = -A and (A, b) is controllable.
void check_skew_hypotheses(const SkewProblem& problem);
// U^(0..p) as Lie derivatives along the hemisphere field; InputError("p") beyond the term budget.
std::vector<MPoly> skew_derivatives(const SkewProblem& problem, const HemisphereField& field);
// M_j(beta) from U^(j), per power of beta.
std::vector<BetaPowerBound> order_bound(const MPoly& Uj, int q, const std::vector<Rational>& metric = {});
AmplitudeBound skew_amplitude(const SkewProblem& problem, const HemisphereField& field);

// Runs the whole certificate. Precondition: `problem` passed parse_skew_problem.
SkewCertificate skew_certificate(const SkewProblem& problem);

// A certified upper bound on sup_t |U^(j)(t)| at the gain beta > 0: M_j(beta) for j >= 1,
// c0_upper beta for j = 0. For comparison with measured sups.
Rational skew_bound(const SkewCertificate& cert, int j, const Rational& beta);
double skew_bound(const SkewCertificate& cert, int j, double beta);

// Exact test of one inequality at beta > 0: M_j(beta) <= R_j, or (c0 beta)^(2q) <= R_0^(2q) for j = 0.
bool skew_bound_holds(const SkewCertificate& cert, int j, const Rational& beta);

}  // namespace pbound
