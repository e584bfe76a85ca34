// Where the sup lives (docs/where-the-sup-lives.md): for the chain feedback, every state has a
// state in the box |w_i| <= S_sigma_i of the saturation arguments with the same U^(j); the
// search domains map into the states they claim.
#include <gtest/gtest.h>

#include <random>

#include "closed_loops_for_tests.h"
#include "numeric/jets.h"
#include "optimize/search_domain.h"

using namespace pbound;
using pbound::testing::q;

namespace {
ChainBox paper_box(const ChainFeedback& f) { return ChainBox(f, {q(2), q(2), q(2)}); }
}  // namespace

TEST(ChainClamp, FarStatesAndTheirClampedImagesHaveEqualDerivativesExactly) {
  ChainFeedback f = pbound::testing::paper_chain_feedback(q(13, 2));
  ClosedLoop L = chain_closed_loop(f, 2);
  ChainBox box = paper_box(f);
  JetEvaluator<Rational> jet(L, 2);
  std::mt19937 rng(3);
  int moved = 0, nonzero = 0;
  for (int t = 0; t < 400; ++t) {
    long scale = t < 200 ? 50 : 100000;  // far states, some with a few levels unsaturated
    std::vector<Rational> x{pbound::testing::random_rational(rng, scale, 7), pbound::testing::random_rational(rng, scale / 10 + 1, 7),
                            pbound::testing::random_rational(rng, scale / 100 + 1, 7)};
    std::vector<Rational> c = box.clamp(x);
    std::vector<Rational> w(3);
    box.arguments(c.data(), w.data());
    for (int i = 0; i < 3; ++i) ASSERT_LE(abs_q(w[i]), q(2));
    if (c != x) ++moved;
    auto a = jet.derivatives(x), b = jet.derivatives(c);
    for (int j = 0; j <= 2; ++j) ASSERT_EQ(a[j], b[j]) << "t = " << t << " order " << j << " at x = " << pbound::testing::text_of(x) << ", clamped " << pbound::testing::text_of(c);
    if (a[1] != 0) ++nonzero;
  }
  EXPECT_GT(moved, 300);   // the states really were outside the box
  EXPECT_GT(nonzero, 20);  // and the property is not only 0 = 0
}

TEST(ChainClamp, ClampingAStateOfTheBoxLeavesItUnchanged) {
  ChainFeedback f = pbound::testing::paper_chain_feedback(q(13, 2));
  ChainBox box = paper_box(f);
  std::vector<Rational> w{q(3, 2), q(-1, 3), q(2)}, x(3);
  box.to_state(w.data(), x.data());
  EXPECT_EQ(box.clamp(x), x);
  std::vector<Rational> back(3);
  box.arguments(x.data(), back.data());
  EXPECT_EQ(back, w);
}

TEST(ChainClamp, MovingASaturatedArgumentKeepsDerivativesMovingAnUnsaturatedOneDoesNot) {
  // The invariance is specific to saturated levels: an unsaturated argument carries U'.
  ChainFeedback f = pbound::testing::paper_chain_feedback(q(13, 2));
  ClosedLoop L = chain_closed_loop(f, 2);
  JetEvaluator<Rational> jet(L, 2);
  ChainBox box = paper_box(f);
  std::vector<Rational> w{q(5), q(1), q(1, 2)}, x(3), wc{q(2), q(1), q(1, 2)}, xc(3);
  // w_1 = 5 lies beyond S = 2; keep w_2, w_3: same U^(j).
  box.to_state(w.data(), x.data());
  box.to_state(wc.data(), xc.data());
  EXPECT_EQ(jet.derivatives(x), jet.derivatives(xc));
  // Moving w_2 (not saturated) changes U'.
  std::vector<Rational> w2{q(2), q(3, 2), q(1, 2)}, x2(3);
  box.to_state(w2.data(), x2.data());
  EXPECT_NE(jet.derivatives(x2)[1], jet.derivatives(xc)[1]);
}

TEST(SearchDomains, BallAndCompactificationStayInTheirRange) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  Ball ball{3, 10.0};
  Compactified comp{3};
  for (int t = 0; t < 1000; ++t) {
    double v[3] = {u(rng), u(rng), u(rng)}, x[3], y[3];
    ball.to_state(v, x);
    EXPECT_LE(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), 10.0 * (1 + 1e-12));
    comp.to_state(v, y);
    EXPECT_LE(std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]), 1e6 * (1 + 1e-9));
  }
  double corner[3] = {1, 1, 1}, x[3];
  ball.to_state(corner, x);  // the cube's corner goes to the sphere
  EXPECT_NEAR(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), 10.0, 1e-12);
}
