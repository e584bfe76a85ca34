// The integrator-chain certificate (Theorem 1, Assertion 2): exact constants of the paper's
// example, the bound polynomials against an independent derivation, soundness against exact
// derivatives of U along the closed loop, the smallest lambda, and the feedback formula.
#include <gtest/gtest.h>

#include "certify/chain_certificate.h"

#include <cmath>

#include "numeric/jets.h"
#include "catalog/examples.h"
#include "check/checker.h"
#include "proof/emit/chain_facts.h"
#include "input/spec.h"
#include "test_support.h"

using namespace pbound;
using pbound::testing::q;

namespace {

// sigma^(k)(w) for the odd extension, exactly.
Rational sigma_derivative(const Saturation& s, int k, const Rational& w) {
  Rational a = abs_q(w);
  Rational v = s.pieces()[s.piece_index(a)].poly.derivative(k)(a);
  // sigma(-r) = -sigma(r): the k-th derivative has parity (-1)^(k+1).
  if (w < 0 && k % 2 == 0) v = -v;
  return v;
}

// U, U', U'' at state x along x' = J x + e_n nu(x), by the chain rule on the nested form of
// nu in original coordinates (independent of Assertion 2).
std::array<Rational, 3> exact_derivatives(const ChainFeedback& f, const std::vector<Rational>& x) {
  const int n = f.n;
  auto flow = [&](const std::vector<Rational>& v, const Rational& u) {
    std::vector<Rational> d(n);
    for (int i = 0; i + 1 < n; ++i) d[i] = v[i + 1];
    d[n - 1] = u;
    return d;
  };
  auto dot = [&](const std::vector<Rational>& k, const std::vector<Rational>& v) {
    Rational s = 0;
    for (int i = 0; i < n; ++i) s += k[i] * v[i];
    return s;
  };
  Rational u = f(x);
  std::vector<Rational> xd = flow(x, u);
  std::vector<Rational> w(n), w1(n), v1(n);
  Rational vprev = 0, vprev1 = 0;
  for (int i = 0; i < n; ++i) {
    w[i] = dot(f.k[i], x) + vprev;
    w1[i] = dot(f.k[i], xd) + vprev1;
    Rational vi = f.a[i] * f.sigma[i](w[i]);
    v1[i] = f.a[i] * sigma_derivative(f.sigma[i], 1, w[i]) * w1[i];
    vprev = vi;
    vprev1 = v1[i];
  }
  Rational u1 = -v1[n - 1];
  std::vector<Rational> xdd = flow(xd, u1);
  Rational vprev2 = 0;
  for (int i = 0; i < n; ++i) {
    Rational w2 = dot(f.k[i], xdd) + vprev2;
    vprev2 = f.a[i] * (sigma_derivative(f.sigma[i], 2, w[i]) * w1[i] * w1[i] + sigma_derivative(f.sigma[i], 1, w[i]) * w2);
  }
  return {u, u1, Rational(-vprev2)};
}

// Upsilon(y) = -mu_n(y_n + mu_{n-1}(y_{n-1} + ... + mu_1(y_1))) of eq. (fe:prop:S_1).
Rational upsilon(const ChainCertificate& c, const std::vector<Rational>& y) {
  const auto& K = c.constants;
  const auto& pr = c.problem;
  Rational inner = 0;
  for (int i = 0; i < pr.n; ++i) {
    const auto& sp = K.sigma[i];
    if (i + 1 < pr.n)
      inner = pr.mu_max[i] * pr.sigma[i]((y[i] + inner) * sp.L / K.L_mu[i]) / sp.sigma_max;
    else
      inner = pr.R[0] * pr.sigma[i]((y[i] + inner) * sp.L / c.lambda_used) / sp.sigma_max;
  }
  return -inner;
}

std::vector<Rational> random_state(std::mt19937& rng, int n, int scale_kind) {
  std::vector<Rational> x;
  for (int i = 0; i < n; ++i) {
    Rational r = pbound::testing::random_rational(rng, 1000, 97);
    if (scale_kind == 1) r *= 100;
    if (scale_kind == 2) r *= Rational(Integer("1000000000"));
    if (scale_kind == 3) r /= 1000;
    x.push_back(r);
  }
  return x;
}
}  // namespace

TEST(ChainCertificate, PaperExampleConstantsAreExact) {
  ChainCertificate c = chain_certificate(paper_triple_integrator());
  const auto& K = c.constants;
  EXPECT_EQ(K.L_mu[0], q(1, 24));
  EXPECT_EQ(K.L_mu[1], q(1, 5));
  EXPECT_EQ(K.S_mu[0], q(1, 12));
  EXPECT_EQ(K.S_mu[1], q(2, 5));
  EXPECT_EQ(K.mu_bar[0][0], q(3, 2));
  EXPECT_EQ(K.mu_bar[0][1], q(108));
  EXPECT_EQ(K.mu_bar[1][0], q(3, 2));
  EXPECT_EQ(K.mu_bar[1][1], q(45, 2));
  EXPECT_EQ(K.b_mu[1].value, q(1, 6));
  EXPECT_EQ(K.b_under->value, q(5, 7));
  EXPECT_EQ(K.b_over->value, q(10, 9));
  EXPECT_EQ(K.Delta, q(25, 63));
  EXPECT_EQ(K.alpha_tilde, q(1));
  EXPECT_EQ(K.mu_tilde_n[0], q(3, 2));
  EXPECT_EQ(K.mu_tilde_n[1], q(9, 2));
}

// Closed forms derived by hand (and with sympy, docs/paper-comparison-fit.py) for n = 3:
// P_1 = (3 + 45/4 D) s + (9/2 D + 27/8 b + 189/160) s^2 and the s-coefficient of P_2 is 7263/4 D^2,
// with D = Delta and b = b_mu_2.
TEST(ChainCertificate, PaperExampleBoundPolynomialsMatchTheClosedForm) {
  ChainCertificate c = chain_certificate(paper_triple_integrator());
  Rational D = c.constants.Delta, b = c.constants.b_mu[1].value;
  EXPECT_EQ(c.bounds.P[0].coefficient(0), 0);
  EXPECT_EQ(c.bounds.P[0].coefficient(1), 3 + q(45, 4) * D);
  EXPECT_EQ(c.bounds.P[0].coefficient(2), q(9, 2) * D + q(27, 8) * b + q(189, 160));
  EXPECT_EQ(c.bounds.P[0].degree(), 2);
  EXPECT_EQ(c.bounds.P[1].coefficient(1), q(7263, 4) * D * D);
  EXPECT_EQ(c.bounds.P[1].degree(), 4);
  EXPECT_TRUE(c.bounds.P[0].all_coefficients_nonnegative());
  EXPECT_TRUE(c.bounds.P[1].all_coefficients_nonnegative());
}

TEST(ChainCertificate, PaperLambdaIsNotCertifiedButLambdaMinIs) {
  ChainCertificate c = chain_certificate(paper_triple_integrator());
  ASSERT_EQ(c.verdicts.size(), 2u);
  EXPECT_TRUE(c.verdicts[0].holds);
  EXPECT_FALSE(c.verdicts[1].holds);  // P_2(2/13) ~ 59.45 > 18
  EXPECT_EQ(c.verdicts[1].value, c.bounds.P[1](q(2, 13)));
  const LambdaMin& lm = c.lambda_min;
  ASSERT_FALSE(lm.is_one);
  EXPECT_EQ(lm.binding_order, 2);
  // The rational upper approximation satisfies every inequality exactly...
  for (int j = 1; j <= 2; ++j) EXPECT_LE(c.bounds.P[j - 1](1 / lm.upper), c.problem.R[j]);
  // ...and is within 1e-12 relative of the true lambda_min: a lambda 1e-12 below it fails.
  Rational below = lm.upper * (1 - q(1, 1000000000000L));
  EXPECT_GT(c.bounds.P[1](1 / below), c.problem.R[2]);
  // The exact representation isolates the root: a sign change of the polynomial in lambda.
  EXPECT_LE(lm.exact.lo, lm.upper);
  EXPECT_LT(lm.exact.poly(lm.exact.lo) * lm.exact.poly(lm.exact.hi), 0);
  EXPECT_GT(lm.upper, q(17));
  EXPECT_LT(lm.upper, q(18));
}

TEST(ChainCertificate, BoundsHoldAtExactDerivativesOfRandomStatesIncludingHugeOnes) {
  for (int variant = 0; variant < 3; ++variant) {
    ChainProblem pr = paper_triple_integrator();
    if (variant == 1) {  // a 4-chain with hermite saturations of class C^3, p = 2
      pr.n = 4;
      pr.sigma.assign(4, hermite_saturation(3, q(3, 2), q(1), q(2), q(1), "s"));
      std::vector<SaturationParams> sp(4, check_membership(pr.sigma[0], 2, "s").params);
      pr.mu_max = default_mu_max(sp);
    }
    if (variant == 2) pr.lambda = std::nullopt;  // at the certified lambda_min
    ChainCertificate c = chain_certificate(pr);
    if (variant != 2) {
      // Use the certified lambda so that the bounds are the certified ones.
      pr.lambda = c.lambda_min.upper;
      c = chain_certificate(pr);
    }
    std::mt19937 rng(41 + variant);
    for (int t = 0; t < 400; ++t) {
      auto x = random_state(rng, pr.n, t % 4);
      auto d = exact_derivatives(c.feedback, x);
      ASSERT_LE(abs_q(d[0]), pr.R[0]) << "variant " << variant << " t=" << t << " state " << pbound::testing::text_of(x);
      for (int j = 1; j <= 2; ++j) {
        Rational bound = c.bounds.P[j - 1](1 / c.lambda_used);
        ASSERT_LE(abs_q(d[j]), bound) << "variant " << variant << " order " << j << " state " << pbound::testing::text_of(x) << " value " << d[j].get_d() << " bound " << bound.get_d();
      }
    }
  }
}

TEST(ChainFeedback, OriginalCoordinatesFormulaEqualsUpsilonOfHx) {
  ChainCertificate c = chain_certificate(paper_triple_integrator());
  JetEvaluator<double> jets(chain_closed_loop(c.feedback, 2), 0);  // the floating-point path of measure
  std::mt19937 rng(3);
  for (int t = 0; t < 300; ++t) {
    auto x = random_state(rng, 3, t % 4);
    std::vector<Rational> y(3);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) y[i] += c.feedback.H[i][k] * x[k];
    ASSERT_EQ(c.feedback(x), upsilon(c, y)) << "x = " << x[0] << ", " << x[1] << ", " << x[2];
    std::vector<double> xd{x[0].get_d(), x[1].get_d(), x[2].get_d()};
    ASSERT_NEAR(jets.feedback(xd.data()), c.feedback(x).get_d(), 1e-9 * (1 + std::fabs(c.feedback(x).get_d())));
  }
}

TEST(ChainFeedback, HPutsTheChainInTheFormOfEquationS1) {
  // y' = H (J x + e_n u) must equal (alpha_tilde/lambda) sum_{l > i} y_l + u for every x, u.
  ChainProblem pr = paper_triple_integrator();
  pr.n = 5;
  pr.sigma.assign(5, paper_quartic());
  pr.mu_max = default_mu_max(std::vector<SaturationParams>(5, check_membership(paper_quartic(), 2, "s").params));
  ChainCertificate c = chain_certificate(pr);
  const auto& H = c.feedback.H;
  Rational coef = c.constants.alpha_tilde / c.lambda_used;
  std::mt19937 rng(9);
  for (int t = 0; t < 50; ++t) {
    auto x = random_state(rng, 5, 0);
    Rational u = pbound::testing::random_rational(rng, 100, 7);
    std::vector<Rational> xd(5), y(5), yd(5);
    for (int i = 0; i < 4; ++i) xd[i] = x[i + 1];
    xd[4] = u;
    for (int i = 0; i < 5; ++i)
      for (int k = 0; k < 5; ++k) {
        y[i] += H[i][k] * x[k];
        yd[i] += H[i][k] * xd[k];
      }
    for (int i = 0; i < 5; ++i) {
      Rational rhs = u;
      for (int l = i + 1; l < 5; ++l) rhs += coef * y[l];
      ASSERT_EQ(yd[i], rhs) << "row " << i;
    }
  }
}

TEST(ChainCertificate, SingleIntegratorBoundIsR0SquaredTimesSigmaBarOverLambda) {
  ChainProblem pr;
  pr.n = 1;
  pr.p = 1;
  pr.R = {q(3), q(1, 2)};
  pr.sigma = {paper_quartic()};
  ChainCertificate c = chain_certificate(pr);
  // U' = -(R_0/sigma_max) sigma'(L x/lambda) (L/lambda) U, so |U'| <= R_0^2 sigma-bar_1 L / (sigma_max lambda).
  EXPECT_EQ(c.bounds.P[0], QPoly({q(0), q(3) * q(3) * q(3, 2) / 2}));
  EXPECT_EQ(c.lambda_min.upper, q(27, 2));  // 27/4 s <= 1/2 at s = 2/27: rational, exact
}

// The variant compares every order j >= 1 with min(R_1..R_p), never with R_0 (here the
// smallest): R = (1/2, 5, 18) puts both orders against 5, so order 2 binds sooner than against
// 18 and lambda_min grows; the certified lambda meets both constraints exactly.
TEST(ChainCertificate, PaperVariantComparesEveryOrderWithMinROfTheDerivatives) {
  ChainProblem pr = paper_triple_integrator();
  pr.R = {q(1, 2), q(5), q(18)};
  ChainCertificate own = chain_certificate(pr);
  pr.against_min_R = true;
  ChainCertificate variant = chain_certificate(pr);
  ASSERT_EQ(variant.verdicts.size(), 2u);
  EXPECT_EQ(variant.verdicts[0].R, q(5));
  EXPECT_EQ(variant.verdicts[1].R, q(5));
  EXPECT_EQ(own.verdicts[1].R, q(18));
  const Rational lambda = variant.lambda_min.upper;
  EXPECT_GT(lambda, own.lambda_min.upper);
  for (int j = 1; j <= 2; ++j) EXPECT_LE(variant.bounds.P[j - 1](1 / lambda), q(5)) << "order " << j << " at lambda = " << lambda;
  // Just below it some order exceeds 5: lambda is the smallest to 15 digits.
  const Rational below = lambda * (1 - Rational(1, Integer("1000000000000")));
  bool exceeded = false;
  for (int j = 1; j <= 2; ++j) exceeded = exceeded || variant.bounds.P[j - 1](1 / below) > q(5);
  EXPECT_TRUE(exceeded) << "lambda = " << lambda;
  // The checker re-derives the variant's bound (5, not R_0 = 1/2) and accepts the log.
  const check::CheckResult r = check::check_log(chain_proof_log(variant).facts());
  EXPECT_TRUE(r.ok) << (r.ok ? "" : r.failure->id + ": " + r.failure->what);
  EXPECT_TRUE(r.claims.value("against_min_R", false));
}

TEST(ChainCertificate, ProofLogCitesOnlyEarlierFactsAndCoversEveryPolynomial) {
  ChainCertificate c = chain_certificate(paper_triple_integrator());
  ProofLog log = chain_proof_log(c);
  std::set<std::string> seen;
  for (const auto& f : log.facts()) {
    for (const auto& cite : f.cites) EXPECT_TRUE(seen.count(cite)) << f.id << " cites " << cite << " before it exists";
    seen.insert(f.id);
  }
  for (const char* id : {"spec", "Delta", "b_over", "b_under", "Y[1,1]", "Z[3,2]", "G[2,2]", "P[1]", "P[2]", "lambda_min",
                         "verdict[2]", "sigma1.bar2"})
    EXPECT_TRUE(seen.count(id)) << id;
  // The logged P_2 coefficients are the certificate's.
  for (const auto& f : log.facts()) {
    if (f.id == "P[2]") {
      EXPECT_EQ(f.data["s_coefficients"].get<std::vector<std::string>>(), c.bounds.P[1].exact_coefficients());
    }
  }
}

TEST(ChainCertificate, DefaultMuMaxMeetsThePaperConstraintsAndMatchesItsChoice) {
  auto sp = check_membership(paper_quartic(), 2, "s").params;
  auto mu = default_mu_max(std::vector<SaturationParams>(3, sp));
  EXPECT_EQ(mu, (std::vector<Rational>{q(1, 12), q(2, 5)}));
  // n = 6: each mu_i^max = (5/12) L_{mu_{i+1}} = (5/12) mu_{i+1}^max L alpha / sigma_max, and
  // L alpha / sigma_max = 1/2 for the paper's sigma, so each is 5/24 of the next.
  auto mu6 = default_mu_max(std::vector<SaturationParams>(6, sp));
  EXPECT_EQ(sp.L * sp.alpha / sp.sigma_max, q(1, 2));
  EXPECT_EQ(mu6, (std::vector<Rational>{q(125, 165888), q(25, 6912), q(5, 288), q(1, 12), q(2, 5)}));
  EXPECT_NO_THROW(check_mu_constraints(mu6, std::vector<SaturationParams>(6, sp)));
}
