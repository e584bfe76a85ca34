#pragma once
// Theorem 1 (integrator chains) made exact: the constants of Section 3.1, the bound
// polynomials of Assertion 2 in s = 1/lambda, the smallest certified lambda, and the
// nested-saturation feedback in the original coordinates. Each phase is a pure function
// returning a plain struct; proof/emit/chain_facts.h turns a certificate into a proof log.
#include <optional>
#include <string>
#include <vector>

#include "certify/chain_feedback.h"
#include "certify/saturation.h"
#include "exact/real_roots.h"

namespace pbound {

// A validated integrator-chain problem (built by input/).
struct ChainProblem {
  int n = 0, p = 0;
  std::vector<Rational> R;        // R_0..R_p, all > 0
  std::vector<Saturation> sigma;  // sigma_1..sigma_n, each in S(p)
  std::vector<Rational> mu_max;   // mu_1^max..mu_{n-1}^max
  bool mu_max_defaulted = false;
  std::optional<Rational> lambda;  // given: verdicts at it; absent: smallest lambda
  bool against_min_R = false;      // the paper's variant: every order against min(R_1..R_p)
};

// Default mu^max (documented in README): mu_{n-1}^max = 2/5 (4/5 of its limit 1/2) and
// mu_i^max = (5/12) L_{mu_{i+1}} (5/6 of its limit L_{mu_{i+1}}/2). For the paper's sigma this
// gives the paper's 2/5 and 1/12.
std::vector<Rational> default_mu_max(const std::vector<SaturationParams>& sigma_params);

// Throws InputError("mu_max[k]", ...) unless mu_{n-1}^max < 1/2 and mu_i^max < L_{mu_{i+1}}/2.
void check_mu_constraints(const std::vector<Rational>& mu_max, const std::vector<SaturationParams>& sigma_params);

// A certified constant: `scale` times a certified extremum. `value` is what the recursion
// uses (the extremum's safe-side rational times scale > 0), `enclosure` contains the truth.
struct Constant {
  Rational value;
  QInterval enclosure;
  CertifiedExtremum extremum;
  Rational scale = 1;
};

struct ChainConstants {
  std::vector<SaturationParams> sigma;          // [i-1], i = 1..n
  std::vector<std::vector<Constant>> sigma_bar;  // [i-1][a-1] = max |sigma_i^(a)|
  std::vector<Rational> L_mu, S_mu;             // [i-1], i = 1..n-1
  std::vector<std::vector<Rational>> mu_bar;    // [i-1][a-1] = max |mu_i^(a)|, i = 1..n-1
  std::vector<Constant> b_mu;                   // [i-1], i = 1..n-1
  std::vector<Rational> b_mu_range;             // [i-1]: T, b_mu_i is taken over 0 <= t <= T in sigma_i's scale
  std::optional<Constant> b_under, b_over;      // of sigma_n (n >= 2)
  Rational b_under_range;                       // b_under is the min over 0 < r <= this
  Rational Delta;                               // 0 when n = 1
  Rational alpha_tilde;
  std::vector<Rational> mu_tilde_n;  // [q-1] = R_0 sigma_bar_{n,q} L_n^q / sigma_n^max
};

// Assertion 2 as polynomials in s = 1/lambda: Y[i-1][j-1], Z[i-1][j-1], G[j-1][q-1] and the
// bounds P[j-1] with sup_t |U^(j)(t)| <= P_j(1/lambda).
struct Assertion2 {
  std::vector<std::vector<QPoly>> Y, Z, G;
  std::vector<QPoly> P;
};

// The smallest lambda >= 1 with P_j(1/lambda) <= R_j for all j.
struct LambdaMin {
  bool is_one = false;      // every inequality already holds at lambda = 1
  int binding_order = 0;    // the j whose inequality is tight (0 when is_one)
  RealRoot exact;           // root of lambda^d (P_j(1/lambda) - R_j) in [lo, hi] (when !is_one)
  Rational upper;           // rational >= lambda_min within 1e-14 relative, verified exactly
};

struct OrderVerdict {
  int order;
  Rational R;      // the bound it is compared with
  Rational value;  // P_j(1/lambda), exact
  bool holds;
};

struct ChainCertificate {
  ChainProblem problem;
  std::vector<Membership> membership;  // [i-1]
  ChainConstants constants;
  Assertion2 bounds;
  LambdaMin lambda_min;
  std::vector<OrderVerdict> verdicts;  // at the given lambda (or at lambda_min.upper)
  Rational lambda_used;
  ChainFeedback feedback;              // at lambda_used
};

// The phases, in order. Each throws InputError on parameters that violate the paper's constraints.
std::vector<Membership> chain_memberships(const ChainProblem& problem);  // Definition 2 for every sigma_i, mu constraints
ChainConstants section31_constants(const ChainProblem& problem, const std::vector<Membership>& membership);
Assertion2 expand_assertion2(const ChainProblem& problem, const ChainConstants& constants);
LambdaMin smallest_lambda(const ChainProblem& problem, const std::vector<QPoly>& P);
std::vector<OrderVerdict> chain_verdicts(const ChainProblem& problem, const std::vector<QPoly>& P, const Rational& lambda);

// Runs every phase. Precondition: `problem` passed spec validation (saturations are decided again).
ChainCertificate chain_certificate(const ChainProblem& problem);

// The bound that order j is compared with (R_j, or min R_1..R_p in the paper's variant).
Rational bound_for_order(const ChainProblem& problem, int j);

// The first level k < i whose saturation has the same pieces as sigma_i, or -1 (its results are reused).
int earlier_level_with_same_saturation(const ChainProblem& problem, int i);

}  // namespace pbound
