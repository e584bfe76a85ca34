// The hemisphere vector field and its Lie derivatives (certify/hemisphere_field.h) against
// direct differentiation of U(t) = nu(x(t)) in x, exactly, at rational states where
// (1 + |x|^2)^(1/(2q)) is rational.
#include <gtest/gtest.h>

#include <random>

#include "certify/hemisphere_field.h"
#include "exact/nth_root.h"
#include "skew_series.h"
#include "test_support.h"
#include "exact/poly_producer.h"

using namespace pbound;
using pbound::testing::q;

namespace {
RationalMatrix oscillator_A() { return {{q(0), q(5)}, {q(-5), q(0)}}; }
RationalMatrix two_frequency_A() {
  return {{q(0), q(1), q(0), q(0)}, {q(-1), q(0), q(0), q(0)}, {q(0), q(0), q(0), q(2)}, {q(0), q(0), q(-2), q(0)}};
}
// A skew-symmetric matrix with no block structure (rational entries), with a generic b.
RationalMatrix dense_A() {
  return {{q(0), q(3, 2), q(-1), q(2)}, {q(-3, 2), q(0), q(1, 3), q(0)}, {q(1), q(-1, 3), q(0), q(5, 4)}, {q(-2), q(0), q(-5, 4), q(0)}};
}

// Rational states x (entries v_i / d) with (1 + |x|^2)^(alpha) and (1 + |x|^2)^(1/(2q)) rational.
std::vector<std::vector<Rational>> exact_states(int n, int q_, const Rational& alpha, int wanted, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> v(-9, 9), den(1, 8);
  std::vector<std::vector<Rational>> out;
  for (int tries = 0; tries < 400000 && static_cast<int>(out.size()) < wanted; ++tries) {
    int d = den(rng);
    std::vector<Rational> x;
    Rational G = 1;
    for (int i = 0; i < n; ++i) {
      x.push_back(q(v(rng), d));
      G += x.back() * x.back();
    }
    if (!exact_root(G, 2 * q_)) continue;
    // G^alpha rational too (alpha = k / (2q') with q' | q holds for every alpha used below).
    Rational a2 = alpha * 2 * q_;
    if (a2.get_den() != 1) continue;
    out.push_back(x);
  }
  return out;
}

Rational pow_q(const Rational& a, long k) {
  Rational r = 1;
  for (long i = 0; i < (k < 0 ? -k : k); ++i) r *= a;
  return k < 0 ? Rational(1 / r) : r;
}

// G^(-alpha) exactly, with G^(1/(2q)) rational and 2 q alpha an integer.
Rational G_minus_alpha(const std::vector<Rational>& x, int q_, const Rational& alpha) {
  Rational G = 1;
  for (const auto& xi : x) G += xi * xi;
  Rational r = *exact_root(G, 2 * q_);
  Rational k = alpha * 2 * q_;
  return pow_q(r, -k.get_num().get_si());
}

void expect_lie_derivatives_match(const RationalMatrix& A, const std::vector<Rational>& b, const Rational& alpha,
                                  const std::vector<std::vector<Rational>>& states, int p) {
  HemisphereField f = hemisphere_field(A, b, alpha);
  std::vector<MPoly> U{f.u};
  for (int j = 1; j <= p; ++j) U.push_back(lie_derivative(U.back(), f.field));
  ASSERT_FALSE(states.empty());
  for (const Rational& beta : {q(7, 20), q(3), q(1, 1000)}) {
    for (const auto& x : states) {
      auto v = hemisphere_point(f, x);
      ASSERT_TRUE(v.has_value());
      auto ref = pbound::testing::feedback_derivatives<Rational>(A, b, alpha, beta, x, G_minus_alpha(x, f.q, alpha), p);
      for (int j = 0; j <= p; ++j)
        EXPECT_EQ(U[j](*v, beta), ref[j]) << "order " << j << " at beta " << beta << ", x = " << pbound::testing::text_of(x);
    }
  }
}
}  // namespace

TEST(HemisphereField, PointsLieOnTheHemisphere) {
  HemisphereField f = hemisphere_field(two_frequency_A(), {q(0), q(1), q(0), q(1)}, q(3, 4));
  EXPECT_EQ(f.q, 2);
  EXPECT_EQ(f.m, 1);
  for (const auto& x : exact_states(4, 2, q(3, 4), 10, 1)) {
    auto v = *hemisphere_point(f, x);
    Rational t2q = v[4] * v[4] * v[4] * v[4], sum = t2q;
    for (int i = 0; i < 4; ++i) sum += v[i] * v[i];
    EXPECT_EQ(sum, 1);
    EXPECT_GT(v[4], 0);
  }
}

TEST(HemisphereField, OscillatorDerivativesMatchDirectDifferentiationInX) {
  // 1 + |x|^2 a perfect square: (1/3, 1/2) -> 49/36, (1/4, 2) -> 81/16, (2, -2) -> 9, (4/3, 0) -> 25/9.
  std::vector<std::vector<Rational>> states = {{q(1, 3), q(1, 2)}, {q(1, 4), q(2)}, {q(2), q(-2)}, {q(4, 3), q(0)}, {q(0), q(0)}};
  expect_lie_derivatives_match(oscillator_A(), {q(0), q(1)}, q(1, 2), states, 4);
}

TEST(HemisphereField, TwoFrequencyDerivativesMatchDirectDifferentiationInX) {
  expect_lie_derivatives_match(two_frequency_A(), {q(0), q(1), q(0), q(1)}, q(1, 2), exact_states(4, 1, q(1, 2), 8, 2), 3);
}

TEST(HemisphereField, IntegerExponentsMatchDirectDifferentiation) {
  // 2 alpha - 1 = 1 and 2: u = -beta (b'w) s and -beta (b'w) s^2.
  expect_lie_derivatives_match(dense_A(), {q(1), q(-1, 2), q(0), q(2)}, q(1), exact_states(4, 1, q(1), 6, 3), 3);
  expect_lie_derivatives_match(oscillator_A(), {q(1), q(1)}, q(3, 2), exact_states(2, 1, q(3, 2), 6, 4), 3);
}

TEST(HemisphereField, FractionalExponentsUseTauAndMatchDirectDifferentiation) {
  // alpha = 3/4: 2 alpha - 1 = 1/2, tau = s^(1/2); alpha = 5/6: 2 alpha - 1 = 2/3, tau = s^(1/3).
  expect_lie_derivatives_match(dense_A(), {q(1), q(-1, 2), q(0), q(2)}, q(3, 4), exact_states(4, 2, q(3, 4), 6, 5), 3);
  std::vector<std::vector<Rational>> osc = {{q(8), q(4)}, {q(-4), q(8)}};  // 1 + |x|^2 = 81 = 3^4
  expect_lie_derivatives_match(oscillator_A(), {q(0), q(1)}, q(3, 4), osc, 3);
  expect_lie_derivatives_match(two_frequency_A(), {q(0), q(1), q(0), q(1)}, q(5, 6), exact_states(4, 3, q(5, 6), 4, 6), 2);
}
