// Taylor jets of U = nu(x(t)) (model/jets.h): exact rational jets against a direct symbolic
// derivation, double jets against a high-accuracy simulation, interval jets containing the
// exact value, and the rigor of the interval type itself.
#include <gtest/gtest.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <random>

#include "closed_loops_for_tests.h"
#include "numeric/jets.h"
#include "numeric/scalar_traits.h"

using namespace pbound;
using pbound::testing::q;

namespace {
using Vec = std::vector<Rational>;
using Mat = std::vector<Vec>;

// nu, its gradient and its Hessian at one state, exact.
struct SecondOrder {
  Rational v;
  Vec g;
  Mat H;
};

Mat zeros(int n) { return Mat(n, Vec(n, Rational(0))); }

// sigma, sigma', sigma'' at r from sigma's piece for |r| (odd extension: sigma(r) = -P(-r)).
std::array<Rational, 3> sigma012(const Saturation& s, const Rational& r) {
  Rational a = abs_q(r);
  const QPoly& P = s.pieces()[s.piece_index(a)].poly;
  Rational sg = r < 0 ? Rational(-1) : Rational(1);
  return {sg * P(a), P.derivative(1)(a), sg * P.derivative(2)(a)};
}

// The chain law by the chain rule through the nesting, independently of Taylor arithmetic.
SecondOrder nested_direct(const ChainFeedback& f, const Vec& x) {
  int n = f.n;
  SecondOrder in{Rational(0), Vec(n, Rational(0)), zeros(n)};
  for (int i = 0; i < n; ++i) {
    SecondOrder arg = in;
    for (int c = 0; c < n; ++c) {
      arg.v += f.k[i][c] * x[c];
      arg.g[c] += f.k[i][c];
    }
    auto s = sigma012(f.sigma[i], arg.v);
    in.v = f.a[i] * s[0];
    for (int r = 0; r < n; ++r) {
      in.g[r] = f.a[i] * s[1] * arg.g[r];
      for (int c = 0; c < n; ++c) in.H[r][c] = f.a[i] * (s[2] * arg.g[r] * arg.g[c] + s[1] * arg.H[r][c]);
    }
  }
  for (int r = 0; r < n; ++r) {
    in.g[r] = -in.g[r];
    for (int c = 0; c < n; ++c) in.H[r][c] = -in.H[r][c];
  }
  in.v = -in.v;
  return in;
}

// nu = -beta b'x h, h = G^(-alpha), G = 1 + |x|^2; h given exactly by the caller's point.
SecondOrder decay_direct(const SkewProblem& pr, const Rational& beta, const Vec& x) {
  int n = pr.n;
  Rational G(1), s(0);
  for (int i = 0; i < n; ++i) {
    G += x[i] * x[i];
    s += pr.b[i] * x[i];
  }
  Rational h = ScalarTraits<Rational>::pow_neg(G, pr.alpha), al = pr.alpha;
  Vec gh(n);
  Mat Hh = zeros(n);
  for (int i = 0; i < n; ++i) gh[i] = -2 * al * h / G * x[i];
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      Hh[r][c] = (r == c ? Rational(-2 * al * h / G) : Rational(0)) + 4 * al * (al + 1) * h / (G * G) * x[r] * x[c];
  SecondOrder o{-beta * s * h, Vec(n), zeros(n)};
  for (int r = 0; r < n; ++r) {
    o.g[r] = -beta * (h * pr.b[r] + s * gh[r]);
    for (int c = 0; c < n; ++c) o.H[r][c] = -beta * (pr.b[r] * gh[c] + gh[r] * pr.b[c] + s * Hh[r][c]);
  }
  return o;
}

// U, U', U'' along x' = A x + b nu(x): U' = grad(nu).f, U'' = f'H f + grad(nu)'(A + b grad(nu)') f.
std::array<Rational, 3> derivatives_direct(const ClosedLoop& L, const SecondOrder& nu, const Vec& x) {
  int n = L.n;
  Vec f(n);
  for (int i = 0; i < n; ++i) {
    f[i] = L.b[i] * nu.v;
    for (int c = 0; c < n; ++c) f[i] += L.A[i][c] * x[c];
  }
  Rational d1(0), d2(0);
  for (int i = 0; i < n; ++i) d1 += nu.g[i] * f[i];
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) d2 += f[r] * nu.H[r][c] * f[c];
  for (int i = 0; i < n; ++i) {  // (Df f)_i = sum_c (A_ic + b_i g_c) f_c
    Rational dfi(0);
    for (int c = 0; c < n; ++c) dfi += (L.A[i][c] + L.b[i] * nu.g[c]) * f[c];
    d2 += nu.g[i] * dfi;
  }
  return {nu.v, d1, d2};
}

Vec random_state(std::mt19937& rng, int n, long num, long den) {
  Vec x(n);
  for (auto& v : x) v = pbound::testing::random_rational(rng, num, den);
  return x;
}
}  // namespace

TEST(RationalJet, ChainFeedbackEqualsChainRuleDerivationAtRandomRationalStates) {
  ChainFeedback f = pbound::testing::paper_chain_feedback(q(13, 2));
  ClosedLoop L = chain_closed_loop(f, 2);
  JetEvaluator<Rational> jet(L, 2);
  std::mt19937 rng(7);
  int nonlinear_hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Vec x = random_state(rng, 3, trial < 150 ? 40 : 400, 13);
    auto want = derivatives_direct(L, nested_direct(f, x), x);
    Vec got = jet.derivatives(x);
    for (int j = 0; j <= 2; ++j) ASSERT_EQ(got[j], want[j]) << "trial " << trial << " order " << j << " at x = " << pbound::testing::text_of(x);
    if (got[2] != 0) ++nonlinear_hits;
  }
  EXPECT_GT(nonlinear_hits, 30);  // the sample really exercises non-saturated pieces
}

TEST(RationalJet, SkewFeedbackEqualsDirectDerivationWherePowerIsRational) {
  SkewProblem pr = pbound::testing::paper_oscillator_problem();  // alpha = 1/2
  Rational beta = q(7, 20);
  ClosedLoop L = skew_closed_loop(pr, beta);
  JetEvaluator<Rational> jet(L, 2);
  // 1 + |x|^2 is a perfect square at these points (the paper's x0 = (2, -2) among them).
  for (Vec x : {Vec{q(2), q(-2)}, Vec{q(4), q(8)}, Vec{q(0), q(3, 4)}, Vec{q(-8), q(4)}}) {
    auto want = derivatives_direct(L, decay_direct(pr, beta, x), x);
    Vec got = jet.derivatives(x);
    EXPECT_EQ(got[0], want[0]);
    EXPECT_EQ(got[1], want[1]);
    EXPECT_EQ(got[2], want[2]);
  }
}

TEST(RationalJet, SkewFeedbackWithIntegerAlphaAtRandomStates) {
  SkewProblem pr = pbound::testing::paper_oscillator_problem();
  pr.alpha = 1;
  ClosedLoop L = skew_closed_loop(pr, q(1, 3));
  JetEvaluator<Rational> jet(L, 2);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    Vec x = random_state(rng, 2, 30, 7);
    auto want = derivatives_direct(L, decay_direct(pr, q(1, 3), x), x);
    Vec got = jet.derivatives(x);
    for (int j = 1; j <= 2; ++j) ASSERT_EQ(got[j], want[j]) << "trial " << trial << " order " << j << " at x = " << pbound::testing::text_of(x);
  }
}

TEST(RationalJet, IrrationalPowerIsRefusedNotRounded) {
  ClosedLoop L = pbound::testing::paper_oscillator_loop(q(7, 20));
  JetEvaluator<Rational> jet(L, 1);
  EXPECT_THROW(jet.derivatives(Vec{q(1), q(1)}), std::domain_error);  // sqrt(3)
}

TEST(Jet, OrderAboveSaturationSmoothnessIsRefused) {
  EXPECT_THROW(JetEvaluator<double>(pbound::testing::paper_triple_loop(), 3), std::invalid_argument);
}

namespace {
// U(t) at t = offsets along a Fehlberg 7(8) simulation of x' = A x + b nu(x) with nu
// evaluated by the law's own double routine (not by the jet code).
template <class Nu>
std::vector<double> simulate_U(const ClosedLoop& L, Nu nu, std::vector<double> x0, const std::vector<double>& times) {
  namespace ode = boost::numeric::odeint;
  int n = L.n;
  auto rhs = [&](const std::vector<double>& x, std::vector<double>& dx, double) {
    double u = nu(x);
    dx.assign(n, 0.0);
    for (int i = 0; i < n; ++i) {
      dx[i] = L.b[i].get_d() * u;
      for (int c = 0; c < n; ++c) dx[i] += L.A[i][c].get_d() * x[c];
    }
  };
  std::vector<double> out;
  for (double t : times) {
    std::vector<double> x = x0;
    if (t != 0) {
      auto stepper = ode::make_controlled(1e-15, 1e-15, ode::runge_kutta_fehlberg78<std::vector<double>>());
      ode::integrate_adaptive(stepper, rhs, x, 0.0, t, t / 50);
    }
    out.push_back(nu(x));
  }
  return out;
}

template <class Nu>
void expect_jets_match_simulation(const ClosedLoop& L, Nu nu, const std::vector<double>& x0, double tol1, double tol2) {
  const double h = 1e-3;
  auto U = simulate_U(L, nu, x0, {-2 * h, -h, 0, h, 2 * h});
  double d1 = (U[0] - 8 * U[1] + 8 * U[3] - U[4]) / (12 * h);
  double d2 = (-U[0] + 16 * U[1] - 30 * U[2] + 16 * U[3] - U[4]) / (12 * h * h);
  JetEvaluator<double> jet(L, 2);
  auto D = jet.derivatives(x0);
  EXPECT_NEAR(D[0], U[2], 1e-14);
  EXPECT_NEAR(D[1], d1, tol1 * (1 + std::fabs(d1)));
  EXPECT_NEAR(D[2], d2, tol2 * (1 + std::fabs(d2)));
}
}  // namespace

TEST(DoubleJet, ChainJetsMatchFiniteDifferencesOfOdeintSimulation) {
  ChainFeedback f = pbound::testing::paper_chain_feedback(q(13, 2));
  ClosedLoop L = chain_closed_loop(f, 2);
  // The simulated feedback is the exact one at the (exactly converted) double state: a path
  // independent of the jets' floating-point saturations.
  auto nu = [&](const std::vector<double>& x) {
    std::vector<Rational> xq(x.begin(), x.end());
    return f(xq).get_d();
  };
  // In the quartic zones of the levels (checked below to give a nonzero U'') and in the
  // linear zone.
  for (std::vector<double> x0 : {std::vector<double>{3.1, -1.2, 0.4}, {-0.3, 0.25, -0.1}, {20.0, -4.0, 0.5}}) {
    JetEvaluator<double> jet(L, 2);
    ASSERT_NE(jet.derivatives(x0)[2], 0.0);
    expect_jets_match_simulation(L, nu, x0, 1e-7, 1e-4);
  }
}

TEST(DoubleJet, SkewJetsMatchFiniteDifferencesOfOdeintSimulation) {
  ClosedLoop L = pbound::testing::paper_oscillator_loop(q(7, 20));
  auto nu = [](const std::vector<double>& x) { return -0.35 * x[1] / std::sqrt(1 + x[0] * x[0] + x[1] * x[1]); };
  for (std::vector<double> x0 : {std::vector<double>{2.0, -2.0}, {0.3, 0.1}, {-7.0, 1.5}})
    expect_jets_match_simulation(L, nu, x0, 1e-7, 1e-5);
}

TEST(IntervalJet, ContainsExactChainJetIncludingAtBreakpoints) {
  ChainFeedback f = pbound::testing::paper_chain_feedback(q(13, 2));
  ClosedLoop L = chain_closed_loop(f, 2);
  JetEvaluator<Rational> exact(L, 2);
  JetEvaluator<Interval> encl(L, 2);
  std::mt19937 rng(5);
  std::vector<Vec> states;
  for (int t = 0; t < 200; ++t) states.push_back(random_state(rng, 3, 60, 11));
  // k_1'x = 24 x_1 / lambda^2 = 1 (the first breakpoint of sigma_1) and = 3/2, 2.
  Rational lam2 = q(169, 4);
  for (Rational r : {q(1), q(3, 2), q(2)}) states.push_back(Vec{r * lam2 / 24, q(0), q(0)});
  for (const Vec& x : states) {
    std::vector<Interval> xi;
    for (const Rational& v : x) xi.push_back(Interval::enclose(v));
    Vec e = exact.derivatives(x);
    auto I = encl.derivatives(xi);
    for (int j = 0; j <= 2; ++j) ASSERT_TRUE(I[j].contains(e[j])) << "order " << j << ": " << to_string(I[j]);
  }
}

TEST(IntervalJet, ContainsExactSkewJet) {
  SkewProblem pr = pbound::testing::paper_oscillator_problem();
  ClosedLoop L = skew_closed_loop(pr, q(7, 20));
  JetEvaluator<Rational> exact(L, 3);
  JetEvaluator<Interval> encl(L, 3);
  for (Vec x : {Vec{q(2), q(-2)}, Vec{q(4), q(8)}, Vec{q(0), q(3, 4)}}) {
    Vec e = exact.derivatives(x);
    auto I = encl.derivatives(std::vector<Interval>{Interval::enclose(x[0]), Interval::enclose(x[1])});
    for (int j = 0; j <= 3; ++j) EXPECT_TRUE(I[j].contains(e[j])) << j;
  }
}

TEST(Interval, RoundsOutwardOnInexactOperations) {
  Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_TRUE(third.contains(q(1, 3)));
  EXPECT_LT(third.lo(), third.hi());
  Interval s(0.0);
  for (int i = 0; i < 10; ++i) s += Interval::enclose(q(1, 10));
  EXPECT_TRUE(s.contains(q(1)));
  Interval p = Interval::enclose(q(1, 7)) * Interval::enclose(q(7, 1));
  EXPECT_TRUE(p.contains(q(1)));
  Interval r = sqrt(Interval(2.0));
  EXPECT_LE(Rational(r.lo()) * Rational(r.lo()), q(2));
  EXPECT_GE(Rational(r.hi()) * Rational(r.hi()), q(2));
  Interval big = Interval(1e308) + Interval(1e308);
  EXPECT_TRUE(std::isinf(big.hi()));
}

TEST(Interval, RationalPowerEnclosesTheTrueValue) {
  // 2^(-1/2): lo^2 <= 1/2 <= hi^2; 10^(-3/2) = 1/sqrt(1000).
  Interval a = pow_neg_rational(Interval(2.0), q(1, 2));
  EXPECT_LE(Rational(a.lo()) * Rational(a.lo()), q(1, 2));
  EXPECT_GE(Rational(a.hi()) * Rational(a.hi()), q(1, 2));
  Interval b = pow_neg_rational(Interval(10.0), q(3, 2));
  EXPECT_LE(Rational(b.lo()) * Rational(b.lo()), q(1, 1000));
  EXPECT_GE(Rational(b.hi()) * Rational(b.hi()), q(1, 1000));
  Interval c = pow_neg_rational(Interval(9.0), q(1, 2));
  EXPECT_TRUE(c.contains(q(1, 3)));
}
