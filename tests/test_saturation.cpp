// S(p) membership (Definition 2), the paper's saturation constants, the hermite generator,
// and safe-direction rounding of irrational extrema.
#include <gtest/gtest.h>

#include <optional>

#include "certify/saturation.h"
#include "exact/sign_conditions.h"
#include "exact/input_error.h"
#include "test_support.h"

using namespace pbound;
using pbound::testing::q;

namespace {
QPoly poly(std::vector<Rational> c) { return QPoly(std::move(c)); }

// sigma(r) = r on [0,1], a given transition on [1,2], c beyond 2.
Saturation three_pieces(const QPoly& transition, const Rational& c) {
  return Saturation({{q(0), q(1), poly({q(0), q(1)})}, {q(1), q(2), transition}, {q(2), std::nullopt, QPoly::constant(c)}},
                    "test");
}

// The failure of check_membership, or nullopt when sigma is in S(p).
std::optional<MembershipFailure> membership_failure(const Saturation& s, int p) {
  try {
    check_membership(s, p, "saturation");
  } catch (const MembershipFailure& e) {
    return e;
  }
  return std::nullopt;
}

::testing::AssertionResult fails_with(const Saturation& s, int p, MembershipCheck check, std::optional<Rational> at = std::nullopt,
                                      int order = -1) {
  auto f = membership_failure(s, p);
  if (!f) return ::testing::AssertionFailure() << "accepted in S(" << p << ")";
  if (f->check != check) return ::testing::AssertionFailure() << "failed another check: " << f->what();
  if (at && f->at != at) return ::testing::AssertionFailure() << "failed elsewhere: " << f->what();
  if (order >= 0 && f->derivative_order != order) return ::testing::AssertionFailure() << "failed at another order: " << f->what();
  return ::testing::AssertionSuccess();
}
}  // namespace

TEST(PaperQuartic, IsInS2WithConstants_2_1_2_1) {
  Membership m = check_membership(paper_quartic(), 2, "saturation");
  EXPECT_EQ(m.params.sigma_max, q(2));
  EXPECT_EQ(m.params.L, q(1));
  EXPECT_EQ(m.params.S, q(2));
  EXPECT_EQ(m.params.alpha, q(1));
}

TEST(PaperQuartic, IsNotC3) {
  EXPECT_TRUE(fails_with(paper_quartic(), 3, MembershipCheck::Smoothness, q(1), 3));  // the third derivative jumps at r = 1
}

TEST(PaperQuartic, DerivativeBoundsAreThreeHalvesAndNineHalves) {
  auto d1 = max_abs_derivative(paper_quartic(), 1);
  auto d2 = max_abs_derivative(paper_quartic(), 2);
  EXPECT_TRUE(d1.exact());
  EXPECT_TRUE(d2.exact());
  EXPECT_EQ(d1.bound, q(3, 2));
  EXPECT_EQ(d2.bound, q(9, 2));
}

TEST(PaperQuartic, SlopeExtremaAreTenNinthsAndFiveSevenths) {
  EXPECT_EQ(max_slope(paper_quartic()).bound, q(10, 9));                 // at r = 5/3
  EXPECT_EQ(min_slope(paper_quartic(), q(14, 5)).bound, q(5, 7));        // 2 / (14/5)
  EXPECT_EQ(min_slope(paper_quartic(), q(1, 2)).bound, q(1));            // linear zone only
}

TEST(PaperQuartic, OddExtensionEvaluatesExactly) {
  Saturation s = paper_quartic();
  for (Rational r : {q(0), q(1, 3), q(5, 4), q(7, 4), q(3), q(100)}) {
    EXPECT_EQ(s(Rational(-r)), Rational(-s(r)));
  }
  EXPECT_EQ(s(q(3, 2)), q(13, 8));
}

TEST(Membership, RejectsADerivativeJumpAndNamesTheBreakpoint) {
  // r -> 2 - 1/r on [1, 2] is C^0 at 1 but its slope there is 1 and its curvature -2: not C^2.
  // Use an explicit polynomial: 1 + (r-1) - (r-1)^2 has slope 1 at r = 1 but second derivative -2.
  QPoly t = poly({q(-1), q(3), q(-1)});  // -1 + 3r - r^2: value 1, slope 1, curvature -2 at r = 1
  EXPECT_TRUE(fails_with(three_pieces(t, t(q(2))), 2, MembershipCheck::Smoothness, q(1), 2));
}

TEST(Membership, RejectsASignChange) {
  // A C^0 transition from 1 at r = 1 down through 0 to -1/2 at r = 2, then constant -1/2: the
  // tail is not positive.
  QPoly t = poly({q(5, 2), q(-3, 2)});
  EXPECT_TRUE(fails_with(three_pieces(t, q(-1, 2)), 0, MembershipCheck::SaturationZone));
  // A transition that dips below zero inside but ends positive: 1 at 1, -1 at 3/2, 1 at 2.
  QPoly dip = poly({q(17), q(-24), q(8)});  // 8r^2 - 24r + 17: 1 at r = 1 and r = 2, -1 at r = 3/2
  Saturation s({{q(0), q(1), poly({q(0), q(1)})}, {q(1), q(2), dip}, {q(2), std::nullopt, QPoly::constant(q(1))}}, "dip");
  EXPECT_TRUE(fails_with(s, 0, MembershipCheck::Sign, q(1)));
}

TEST(Membership, RejectsAnOvershootAboveSigmaMax) {
  // Rises from 1 at r = 1 to 5/4 and comes back to 1 at r = 2: |sigma| exceeds sigma_max = 1.
  QPoly bump = poly({q(-1), q(3), q(-1)});  // 1 at 1, 5/4 at 3/2, 1 at 2
  EXPECT_TRUE(fails_with(three_pieces(bump, q(1)), 0, MembershipCheck::Bound, q(1)));
}

TEST(Membership, RejectsStructuralProblems) {
  EXPECT_TRUE(fails_with(Saturation({{q(0), q(1), poly({q(1), q(1)})}, {q(1), std::nullopt, QPoly::constant(q(2))}}, "x"), 0,
                         MembershipCheck::LinearZone));
  // Pieces on [0, 1] and from 2 on: not contiguous at r = 1.
  EXPECT_TRUE(fails_with(Saturation({{q(0), q(1), poly({q(0), q(1)})}, {q(2), std::nullopt, QPoly::constant(q(1))}}, "x"), 0,
                         MembershipCheck::Structure, q(1)));
  // The last piece ends at 3 instead of reaching infinity.
  EXPECT_TRUE(fails_with(Saturation({{q(0), q(1), poly({q(0), q(1)})}, {q(1), q(3), QPoly::constant(q(1))}}, "x"), 0,
                         MembershipCheck::Structure, q(1)));
  // The first piece starts at 1 instead of 0.
  EXPECT_TRUE(fails_with(Saturation({{q(1), std::nullopt, QPoly::constant(q(1))}}, "x"), 0, MembershipCheck::Structure, q(0)));
}

TEST(Hermite, GeneratesAnSpFunctionOfDegreeAtMost2pPlus1ForP1To6) {
  for (int p = 1; p <= 6; ++p) {
    Saturation s = hermite_saturation(p, q(3, 2), q(1), q(2), q(1), "saturation");
    Membership m = check_membership(s, p, "saturation");  // throws if not in S(p)
    EXPECT_EQ(m.params.sigma_max, q(3, 2));
    EXPECT_EQ(m.params.L, q(1));
    EXPECT_EQ(m.params.S, q(2));
    EXPECT_EQ(m.params.alpha, q(1));
    const QPoly& t = s.pieces()[1].poly;
    EXPECT_LE(t.degree(), 2 * p + 1) << "p=" << p;
    // Contact conditions, exactly: derivatives 0..p match alpha r at L and the constant at S.
    for (int k = 0; k <= p; ++k) {
      EXPECT_EQ(t.derivative(k)(q(1)), k == 0 ? q(1) : (k == 1 ? q(1) : q(0))) << "p=" << p << " k=" << k;
      EXPECT_EQ(t.derivative(k)(q(2)), k == 0 ? q(3, 2) : q(0)) << "p=" << p << " k=" << k;
    }
    // Lowest degree: it is not C^(p+1) (else a lower-degree solution would exist for p+1 conditions).
    EXPECT_TRUE(fails_with(s, p + 1, MembershipCheck::Smoothness)) << "p=" << p;
  }
}

TEST(Hermite, RejectsParametersWhoseTransitionLeavesSp) {
  // sigma_max below alpha L: the transition must come down, and |sigma| exceeds sigma_max on [0, L].
  Saturation s = hermite_saturation(2, q(1, 2), q(1), q(2), q(1), "saturation");
  EXPECT_TRUE(membership_failure(s, 2).has_value());
  // A very short transition with a large rise overshoots or is fine; one far too steep must still
  // be decided exactly (no crash): sigma_max = 100 over [1, 1.01].
  Saturation steep = hermite_saturation(3, q(100), q(1), q(101, 100), q(1), "saturation");
  EXPECT_NO_THROW(check_membership(steep, 3, "saturation"));
  EXPECT_THROW(hermite_saturation(2, q(1), q(2), q(1), q(1), "saturation"), InputError);  // S < L
  EXPECT_THROW(hermite_saturation(2, q(-1), q(1), q(2), q(1), "saturation"), InputError);
}

// Safe-direction rounding: b_mu_1 of the paper's example is the maximum of |t - sigma(t)| over
// [0, 2], attained at an irrational root of a cubic. The certified bound must be >= the function
// everywhere (decided exactly: bound - |f| has no sign change), and a bound rounded the wrong way
// by 2^-60 relative must be caught by the same exact check.
TEST(SafeRounding, IrrationalMaximumIsRoundedUpAndTheCheckCatchesTheWrongDirection) {
  Saturation s = paper_quartic();
  auto e = max_abs_linear_gap(s, q(1), q(2));
  ASSERT_FALSE(e.exact());
  ASSERT_EQ(e.where.kind, ExtremumWitness::Kind::Algebraic);
  auto holds_everywhere = [&](const Rational& B) {
    for (const auto& pc : s.pieces()) {
      if (pc.from >= 2) break;
      QPoly gap = QPoly({q(0), q(1)}) - pc.poly;  // t - sigma(t), >= 0 or <= 0 on the piece
      Rational to = std::min(*pc.to, q(2));
      if (!nonnegative_on(QPoly::constant(B) - gap, pc.from, to)) return false;
      if (!nonnegative_on(QPoly::constant(B) + gap, pc.from, to)) return false;
    }
    return true;
  };
  EXPECT_TRUE(holds_everywhere(e.bound));
  Rational wrong = e.enclosure.lo;
  Rational eps = wrong;
  mpq_div_2exp(eps.get_mpq_t(), eps.get_mpq_t(), 60);
  EXPECT_FALSE(holds_everywhere(Rational(wrong - eps))) << "a bound below the true maximum must fail";
  // Within 2^-64 relative of the true value.
  Rational tol = e.enclosure.lo;
  mpq_div_2exp(tol.get_mpq_t(), tol.get_mpq_t(), 64);
  EXPECT_LE(e.bound - e.enclosure.lo, tol);
  EXPECT_GE(e.bound, e.enclosure.hi);
}

TEST(SafeRounding, MinimaAreRoundedDown) {
  // min of P(r)/r for P = 2 + (r-3/2)^2 ... on [1, 2]: attained at an irrational point.
  QPoly P = QPoly({q(17, 4), q(-3), q(1)});  // r^2 - 3r + 17/4
  auto e = piece_extremum(P, 1, q(1), q(3), ExtremumKind::Min);  // (r^2 - 3r + 17/4)/r, min at sqrt(17)/2
  ASSERT_FALSE(e.exact());
  EXPECT_LE(e.bound, e.enclosure.lo);
  // P(r) - bound * r >= 0 on [1, 2] exactly (bound is a true lower bound of P(r)/r there).
  EXPECT_TRUE(nonnegative_on(P - QPoly({q(0), e.bound}), q(1), q(3)));
  Rational eps = e.enclosure.hi;
  mpq_div_2exp(eps.get_mpq_t(), eps.get_mpq_t(), 60);
  EXPECT_FALSE(nonnegative_on(P - QPoly({q(0), Rational(e.enclosure.hi + eps)}), q(1), q(3)));
}

TEST(PieceExtremum, MaxAbsBoundsDenseSamplesOfRandomPolynomials) {
  std::mt19937 rng(29);
  for (int t = 0; t < 60; ++t) {
    std::vector<Rational> c;
    for (int k = 0; k < 5; ++k) c.push_back(pbound::testing::random_rational(rng, 9, 4));
    QPoly P(c);
    Rational a = pbound::testing::random_rational(rng, 5, 3), b = a + abs_q(pbound::testing::random_rational(rng, 4, 3)) + q(1, 10);
    auto e = piece_extremum(P, 0, a, b, ExtremumKind::MaxAbs);
    Rational best(0);
    for (int k = 0; k <= 400; ++k) {
      Rational x = a + (b - a) * q(k, 400);
      Rational v = abs_q(P(x));
      ASSERT_LE(v, e.bound) << "P=" << P.to_string() << " x=" << x;
      best = std::max(best, v);
    }
    // The sampled maximum is close to the certified one (the grid is fine, P is smooth).
    Rational slack = (e.bound - best) / (e.bound + 1);
    EXPECT_LT(slack.get_d(), 0.05) << "P=" << P.to_string();
  }
}
