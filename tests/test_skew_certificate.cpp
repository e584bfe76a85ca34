// The skew-symmetric certificate (Theorem 2): exact monomial sups, the bound polynomials
// M_j(beta) against the true |U^(j)| at many states, the paper's oscillator, and the safe
// direction of beta_max.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "certify/hemisphere_bound.h"
#include "certify/hemisphere_field.h"
#include "exact/nth_root.h"
#include "certify/skew_certificate.h"
#include "certify/sphere_sup.h"
#include "skew_series.h"
#include "catalog/examples.h"
#include "proof/emit/skew_facts.h"
#include "test_support.h"

using namespace pbound;
using pbound::testing::q;

namespace {
SkewProblem oscillator() { return paper_harmonic_oscillator(); }
SkewProblem two_frequencies(const Rational& alpha, int p) {
  SkewProblem pr;
  pr.n = 4;
  pr.p = p;
  pr.A = {{q(0), q(1), q(0), q(0)}, {q(-1), q(0), q(0), q(0)}, {q(0), q(0), q(0), q(2)}, {q(0), q(0), q(-2), q(0)}};
  pr.b = {q(0), q(1), q(0), q(1)};
  pr.R.assign(static_cast<std::size_t>(p + 1), q(1));
  pr.alpha = alpha;
  return pr;
}
Rational ipow(const Rational& a, int k) {
  Rational r = 1;
  for (int i = 0; i < k; ++i) r *= a;
  return r;
}

// The largest |U^(j)(x)| / M_j(beta) over sampled states (the bound must keep it <= 1), with the
// state and order that reach it, and the largest top-order ratio.
struct WorstRatio {
  double worst = 0, best_top_order = 0;
  int order = -1;
  std::vector<double> state;
};
std::ostream& operator<<(std::ostream& os, const WorstRatio& w) {
  os << "worst ratio " << w.worst << " at order " << w.order << ", x = (";
  for (std::size_t i = 0; i < w.state.size(); ++i) os << (i ? ", " : "") << w.state[i];
  return os << ")";
}

// Ratios computed with the independent Taylor series in x in long double; states of every size
// up to 1e12.
WorstRatio worst_ratio(const SkewCertificate& c, double beta, int samples, unsigned seed) {
  using LD = long double;
  const auto& pr = c.problem;
  std::vector<std::vector<LD>> A(pr.n, std::vector<LD>(pr.n));
  std::vector<LD> b(pr.n);
  for (int i = 0; i < pr.n; ++i) {
    b[i] = pr.b[i].get_d();
    for (int k = 0; k < pr.n; ++k) A[i][k] = pr.A[i][k].get_d();
  }
  const LD alpha = pr.alpha.get_d();
  std::mt19937 rng(seed);
  std::normal_distribution<double> dir(0, 1);
  std::uniform_real_distribution<double> logr(-3, 12);
  WorstRatio w;
  for (int t = 0; t < samples; ++t) {
    std::vector<LD> x(pr.n);
    LD nrm = 0;
    for (auto& xi : x) {
      xi = dir(rng);
      nrm += xi * xi;
    }
    LD r = std::pow(10.0L, static_cast<LD>(logr(rng))) / std::sqrt(nrm);
    if (t % 7 == 0) r = 0;  // the origin too
    LD G = 1;
    for (auto& xi : x) {
      xi *= r;
      G += xi * xi;
    }
    auto d = pbound::testing::feedback_derivatives<LD>(A, b, alpha, static_cast<LD>(beta), x, std::pow(G, -alpha), pr.p);
    for (int j = 0; j <= pr.p; ++j) {
      double bound = skew_bound(c, j, beta);
      double ratio = static_cast<double>(std::fabs(d[j])) / bound;
      if (ratio > w.worst) {
        w.worst = ratio;
        w.order = j;
        w.state.assign(x.begin(), x.end());
      }
      if (j == pr.p) w.best_top_order = std::max(w.best_top_order, ratio);
    }
  }
  return w;
}
}  // namespace

TEST(SphereSup, MatchesTheWeightedAmGmMaximumExactly) {
  // sup |w1 w2| on w1^2 + w2^2 + s^2 = 1 is 1/2 (rational, exact).
  auto a = hemisphere_monomial_sup({1, 1, 0}, 1);
  EXPECT_TRUE(a.exact);
  EXPECT_EQ(a.upper, q(1, 2));
  // sup |w2^3 s| = (3/4)^(3/2) (1/4)^(1/2) = sqrt(27/256): irrational, rounded up within 2^-64.
  auto b = hemisphere_monomial_sup({0, 3, 1}, 1);
  EXPECT_FALSE(b.exact);
  EXPECT_EQ(b.power, q(27, 256));
  EXPECT_GE(b.upper * b.upper, q(27, 256));
  Rational below = b.upper * (1 - Rational(1, Integer(1) << 60));
  EXPECT_LT(below * below, q(27, 256));
  // The constant monomial.
  EXPECT_EQ(hemisphere_monomial_sup({0, 0, 0}, 2).upper, 1);
}

TEST(SphereSup, NoSampledPointExceedsItAndTheMaximumIsApproached) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0, 1);
  for (int q_ : {1, 2, 3}) {
    for (const Exponents& e : std::vector<Exponents>{{2, 1, 3}, {1, 0, 1}, {0, 4, 2}, {3, 3, 0}}) {
      auto s = hemisphere_monomial_sup(e, q_);
      double up = s.upper.get_d(), best = 0;
      for (int t = 0; t < 200000; ++t) {
        double w1 = g(rng), w2 = g(rng), z = g(rng);  // z^2 = tau^(2q)
        double nr = std::sqrt(w1 * w1 + w2 * w2 + z * z);
        w1 /= nr, w2 /= nr;
        double tau = std::pow(std::fabs(z) / nr, 1.0 / q_);
        double v = std::pow(std::fabs(w1), e[0]) * std::pow(std::fabs(w2), e[1]) * std::pow(tau, e[2]);
        ASSERT_LE(v, up * (1 + 1e-12));
        best = std::max(best, v);
      }
      EXPECT_GT(best, 0.97 * up) << "q = " << q_;
    }
  }
}

TEST(NthRoot, UpperRootIsAboveAndTight) {
  Rational r = root_upper(q(2), 2, 64);
  EXPECT_GE(r * r, 2);
  Rational lo = r - r / (Integer(1) << 63);
  EXPECT_LT(lo * lo, 2);
  EXPECT_EQ(root_upper(q(27, 8), 3), q(3, 2));
  EXPECT_FALSE(exact_root(q(4, 27), 4).has_value());
  Rational c = root_upper(q(4, 27), 4, 64);
  EXPECT_GE(ipow(c, 4), q(4, 27));
}

TEST(SkewAmplitude, EqualsTheExactSupOfTheFeedback) {
  SkewProblem pr = oscillator();
  pr.b = {q(3), q(4)};
  EXPECT_EQ(skew_certificate(pr).amplitude.c0_upper, 5);  // alpha = 1/2: |b|
  pr.alpha = 1;
  EXPECT_EQ(skew_certificate(pr).amplitude.c0_upper, q(5, 2));  // |b| max r/(1+r^2) = |b|/2
  pr.alpha = q(3, 4);
  auto a = skew_certificate(pr).amplitude;  // |b| max r/(1+r^2)^(3/4), at r^2 = 2: c0^4 = 625 * 4/27
  EXPECT_EQ(a.root, 4);
  EXPECT_EQ(a.c0_power, q(2500, 27));
  double attained = 5 * std::sqrt(2.0) / std::pow(3.0, 0.75);
  EXPECT_NEAR(a.c0_upper.get_d(), attained, 1e-12);
  EXPECT_GE(ipow(a.c0_upper, 4), a.c0_power);
}

TEST(SkewCertificate, OscillatorBoundIsNoWorseThanThePapersFiveBetaPlusTwoBetaSquared) {
  SkewCertificate c = skew_certificate(oscillator());
  ASSERT_EQ(c.M.size(), 1u);
  const QPoly& M1 = c.M[0];
  EXPECT_EQ(M1.degree(), 2);
  EXPECT_EQ(M1.coefficient(0), 0);
  EXPECT_EQ(M1.coefficient(1), 5);
  // beta^2 part s w2 (1 - w2^2): its true sup on the circle is sqrt(27)/16 (at w2^2 = 1/4, w1 = 0), so no
  // sound bound is below it; the lift s w2 w1^2 + s^3 w2 gives 1/8 + sqrt(27)/16, the paper has 2.
  Rational c2 = M1.coefficient(2);
  EXPECT_GE(c2 * c2, q(27, 256));
  Rational lifted = c2 - q(1, 8);
  EXPECT_GE(lifted * lifted, q(27, 256));
  EXPECT_LE(lifted * lifted, q(27, 256) * (1 + Rational(1, Integer(1) << 50)));
  EXPECT_LE(M1.coefficient(2), 2);
}

TEST(SkewCertificate, CertifiesThePapersBetaForTheOscillator) {
  SkewCertificate c = skew_certificate(oscillator());
  // beta >= (-5 + sqrt 41)/4  iff  (4 beta + 5)^2 >= 41 (4 beta + 5 > 0).
  Rational t = 4 * c.beta_max.lower + 5;
  EXPECT_GE(t * t, 41);
  EXPECT_EQ(c.beta_max.binding_order, 1);
}

TEST(SkewCertificate, BetaMaxLowerApproximationIsOnTheSafeSide) {
  for (const SkewProblem& pr : {oscillator(), two_frequencies(q(1, 2), 2), two_frequencies(q(3, 4), 3)}) {
    SkewCertificate c = skew_certificate(pr);
    const auto& bm = c.beta_max;
    for (int j = 0; j <= pr.p; ++j) EXPECT_TRUE(skew_bound_holds(c, j, bm.lower)) << "order " << j;
    // The true beta_max is in [exact.lo, exact.hi]; the lower approximation is below it, within 1e-12.
    EXPECT_LE(bm.lower, bm.exact.hi);
    EXPECT_LE((bm.exact.hi - bm.lower) / bm.lower, Rational(1, Integer("1000000000000")));
    Rational above = bm.lower * (1 + Rational(1, Integer("100000000000")));
    EXPECT_FALSE(skew_bound_holds(c, bm.binding_order, above));
    // The exact root really is a sign change of the binding inequality.
    EXPECT_LE(bm.exact.poly(bm.exact.lo) * bm.exact.poly(bm.exact.hi), 0);
  }
}

TEST(SkewCertificate, BoundsHoldAtRandomStatesIncludingHugeOnes) {
  struct Case {
    SkewProblem pr;
    std::vector<double> betas;
  };
  std::vector<Case> cases = {{oscillator(), {0.35, 3.0, 0.01}},
                             {two_frequencies(q(1, 2), 3), {0.39, 2.0}},
                             {two_frequencies(q(3, 4), 3), {0.46, 1.5}},
                             {two_frequencies(q(1), 2), {0.5, 4.0}}};
  cases[0].pr.p = 3;
  cases[0].pr.R = {q(2), q(2), q(2), q(2)};
  unsigned seed = 1;
  for (const auto& cs : cases) {
    SkewCertificate c = skew_certificate(cs.pr);
    for (double beta : cs.betas) {
      WorstRatio w = worst_ratio(c, beta, 4000, seed++);
      EXPECT_LE(w.worst, 1 + 1e-9) << "n = " << cs.pr.n << ", alpha = " << cs.pr.alpha << ", beta = " << beta
                                   << ": " << w;
      // Not vacuous: random states reach a fair fraction of the top-order bound (measured:
      // 0.04 .. 0.99 of it; the worst state of a 4-d system is hard to hit by sampling).
      EXPECT_GT(w.best_top_order, 0.02) << "n = " << cs.pr.n << ", beta = " << beta;
    }
  }
}

TEST(SkewCertificate, VerdictsAtAGivenBetaAreExact) {
  SkewProblem pr = oscillator();
  pr.beta = q(7, 20);
  SkewCertificate c = skew_certificate(pr);
  ASSERT_EQ(c.verdicts.size(), 2u);
  EXPECT_TRUE(c.verdicts[0].holds);
  EXPECT_TRUE(c.verdicts[1].holds);
  EXPECT_EQ(c.verdicts[1].value, c.M[0](q(7, 20)));
  pr.beta = q(2, 5);  // 5 (2/5) = 2 already: order 1 fails
  SkewCertificate d = skew_certificate(pr);
  EXPECT_FALSE(d.verdicts[1].holds);
  EXPECT_GT(d.verdicts[1].value, 2);
}

TEST(SkewCertificate, ProofLogCitesOnlyEarlierFacts) {
  SkewCertificate c = skew_certificate(two_frequencies(q(1, 2), 2));
  ProofLog log = skew_proof_log(c);
  std::set<std::string> seen;
  for (const auto& f : log.facts()) {
    for (const auto& ci : f.cites) EXPECT_TRUE(seen.count(ci)) << f.id << " cites " << ci;
    seen.insert(f.id);
  }
  for (const char* id : {"skew_symmetry", "controllability", "hemisphere_field", "U[2]", "M[2]", "amplitude", "beta_max"})
    EXPECT_TRUE(seen.count(id)) << id;
}

TEST(HemisphereBound, LiftedPolynomialEqualsTheOriginalOnTheHemisphere) {
  // Every beta-coefficient of U'' of the two-frequency system with alpha = 3/4 (tau = s^(1/2)),
  // lifted, agrees exactly with the original at exact hemisphere points.
  SkewCertificate c = skew_certificate(two_frequencies(q(3, 4), 2));
  std::vector<std::vector<Rational>> pts = {{q(3), q(2), q(1), q(1)}, {q(-1), q(3), q(-2), q(1)}, {q(8), q(4), q(0), q(0)}};
  for (int k = 0; k <= c.U[2].beta_degree(); ++k) {
    RationalTerms P = beta_coefficient(c.U[2], k);
    RationalTerms H = homogenize_on_hemisphere(P, c.field.q);
    MPoly mp(5), mh(5);
    for (const auto& [e, co] : P) mp += MPoly::term(5, e, QPoly::constant(co));
    for (const auto& [e, co] : H) mh += MPoly::term(5, e, QPoly::constant(co));
    for (const auto& x : pts) {
      auto v = hemisphere_point(c.field, x);
      ASSERT_TRUE(v.has_value());
      EXPECT_EQ(mp(*v, 0), mh(*v, 0)) << "beta^" << k;
    }
    EXPECT_LE(hemisphere_sup_bound(P, c.field.q).upper, monomial_bound(P, c.field.q));
  }
}

TEST(HemisphereBound, NoSampledPointExceedsTheBound) {
  SkewCertificate c = skew_certificate(two_frequencies(q(1, 2), 3));
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 1);
  for (int j = 1; j <= 3; ++j)
    for (int k = 0; k <= c.U[j].beta_degree(); ++k) {
      RationalTerms P = beta_coefficient(c.U[j], k);
      if (P.empty()) continue;
      double up = hemisphere_sup_bound(P, 1).upper.get_d();
      MPoly mp(5);
      for (const auto& [e, co] : P) mp += MPoly::term(5, e, QPoly::constant(co));
      for (int t = 0; t < 3000; ++t) {
        std::vector<double> v(5);
        double nr = 0;
        for (auto& z : v) {
          z = g(rng);
          nr += z * z;
        }
        for (auto& z : v) z /= std::sqrt(nr);
        v[4] = std::fabs(v[4]);
        ASSERT_LE(std::fabs(mp.evaluate(v, 0)), up * (1 + 1e-12));
      }
    }
}
