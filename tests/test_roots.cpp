// Exact root isolation and sign conditions against polynomials with known roots.
#include <gtest/gtest.h>

#include "exact/enclosure.h"
#include "exact/real_roots.h"
#include "exact/sign_conditions.h"
#include "test_support.h"

using namespace pbound;
using pbound::testing::q;

namespace {
QPoly linear(const Rational& root) { return QPoly({Rational(-root), Rational(1)}); }
QPoly x2_minus(const Rational& c) { return QPoly({Rational(-c), Rational(0), Rational(1)}); }
}  // namespace

TEST(IsolateRoots, EveryIntervalHoldsOneKnownRootAndIsRelativelyNarrow) {
  std::mt19937 rng(17);
  for (int t = 0; t < 40; ++t) {
    // Product of (x - r_i) for distinct random rationals and (x^2 - c) for a non-square c.
    std::vector<Rational> roots;
    QPoly p = QPoly::constant(Rational(1));
    while (roots.size() < 3) {
      Rational r = pbound::testing::random_rational(rng, 50, 7);
      if (std::find(roots.begin(), roots.end(), r) != roots.end()) continue;
      roots.push_back(r);
      p *= linear(r);
    }
    Rational c = q(2 + t, 1);
    Integer sq;
    if (mpz_perfect_square_p(c.get_num_mpz_t())) c += 1;
    p *= x2_minus(c);
    auto found = isolate_all_roots(p, 64);
    ASSERT_EQ(found.size(), 5u) << p.to_string();
    int exact = 0;
    for (const auto& r : found) {
      ASSERT_LE(r.lo, r.hi);
      Rational w = r.hi - r.lo;
      Rational tol = std::max(abs_q(r.lo), abs_q(r.hi));
      mpq_div_2exp(tol.get_mpq_t(), tol.get_mpq_t(), 64);
      ASSERT_LE(w, tol) << "interval too wide for " << p.to_string();
      if (r.lo == r.hi) {
        ++exact;
        EXPECT_EQ(p(r.lo), 0);
      } else {
        // An irrational root +-sqrt(c): the sign of x^2 - c changes across the interval.
        EXPECT_LT(x2_minus(c)(r.lo) * x2_minus(c)(r.hi), 0) << "[" << r.lo << ", " << r.hi << "]";
      }
    }
    EXPECT_EQ(exact, 3) << "rational roots should be found exactly in " << p.to_string();
  }
}

TEST(IsolateRoots, FindsTinyRootsToRelativePrecision) {
  Rational tiny(1);
  mpq_div_2exp(tiny.get_mpq_t(), tiny.get_mpq_t(), 200);
  QPoly p = QPoly({Rational(-3 * tiny), Rational(1), Rational(5)});  // 5x^2 + x - 3*2^-200
  auto r = isolate_roots(p, Rational(0), Rational(1), 60);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_GT(r[0].lo, 0);
  EXPECT_LE(p(r[0].lo), 0);
  EXPECT_GE(p(r[0].hi), 0);
  Rational tol = r[0].lo;
  mpq_div_2exp(tol.get_mpq_t(), tol.get_mpq_t(), 59);
  EXPECT_LE(r[0].hi - r[0].lo, tol);
}

TEST(IsolateRoots, RespectsTheClosedInterval) {
  QPoly p = linear(q(1)) * linear(q(2)) * linear(q(3));
  EXPECT_EQ(count_roots(p, q(1), q(3)), 3);
  EXPECT_EQ(count_roots(p, q(3, 2), q(5, 2)), 1);
  EXPECT_EQ(count_roots(p, q(4), q(9)), 0);
}

TEST(SignConditions, NonnegativeOnDecidesTouchingAndCrossing) {
  QPoly touch = linear(q(1)) * linear(q(1));  // (x-1)^2 >= 0
  EXPECT_TRUE(nonnegative_on(touch, q(0), q(2)));
  QPoly cross = linear(q(1));
  EXPECT_FALSE(nonnegative_on(cross, q(0), q(2)));
  EXPECT_TRUE(nonnegative_on(cross, q(1), q(2)));        // zero at the left end only
  EXPECT_TRUE(nonnegative_on(QPoly({q(1), q(-1)}), q(0), q(1)));  // 1 - x, zero at the right end
  EXPECT_FALSE(nonnegative_on(x2_minus(q(2)), q(0), q(2)));  // negative on [0, sqrt 2)
  EXPECT_TRUE(nonnegative_on(x2_minus(q(2)), q(3, 2), q(2)));
}

TEST(SignConditions, PositiveOnHalfOpenAllowsARootAtTheLeftEndOnly) {
  QPoly x = QPoly({q(0), q(1)});
  EXPECT_TRUE(positive_on_half_open(x, q(0), q(1)));
  EXPECT_FALSE(positive_on_half_open(QPoly({q(-1, 2), q(1)}), q(0), q(1)));
  EXPECT_FALSE(positive_on_half_open(QPoly({q(1), q(-1)}), q(0), q(1)));  // zero at the right end
}

TEST(RangeEnclosure, ContainsEveryValueOnTheInterval) {
  std::mt19937 rng(23);
  for (int t = 0; t < 200; ++t) {
    std::vector<Rational> c;
    for (int k = 0; k < 6; ++k) c.push_back(pbound::testing::random_rational(rng, 20, 6));
    QPoly p(c);
    Rational a = pbound::testing::random_rational(rng, 30, 10), w = abs_q(pbound::testing::random_rational(rng, 10, 50));
    Rational b = a + w;
    QInterval e = range_enclosure(p, a, b);
    for (int k = 0; k <= 20; ++k) {
      Rational x = a + w * q(k, 20);
      ASSERT_TRUE(e.contains(p(x))) << "p=" << p.to_string() << " x=" << x << " enclosure [" << e.lo << ", " << e.hi << "]";
    }
  }
}

TEST(PolyGcd, IsTheMonicCommonFactor) {
  QPoly common = linear(q(2)) * x2_minus(q(2));
  QPoly a = linear(q(1)) * common * q(3);
  QPoly b = common * linear(q(-5)) * q(-7, 2);
  EXPECT_EQ(gcd(a, b), common);
  EXPECT_EQ(gcd(a, linear(q(9))), QPoly::constant(q(1)));
  EXPECT_EQ(gcd(QPoly(), b), b * Rational(1 / b.coefficients().back()));
}

TEST(PolyRemainder, PositiveRemainderIsAPositivePrimitiveIntegerMultipleOfTheRemainder) {
  std::mt19937 rng(29);
  auto random_poly = [&](int degree) {
    std::vector<Rational> c(static_cast<std::size_t>(degree) + 1);
    for (auto& x : c) x = pbound::testing::random_rational(rng, 40, 9);
    if (c.back() == 0) c.back() = q(-3, 7);
    return QPoly(c);
  };
  for (int t = 0; t < 300; ++t) {
    const QPoly a = random_poly(static_cast<int>(rng() % 9)), b = random_poly(static_cast<int>(rng() % 6));
    // Exact multiples of b too (remainder zero), and a of lower degree than b (remainder a).
    const QPoly dividend = t % 5 == 0 ? a * b : a;
    const QPoly want = divide(dividend, b).remainder, got = positive_remainder(dividend, b);
    ASSERT_EQ(got.is_zero(), want.is_zero()) << "a=" << dividend.to_string() << " b=" << b.to_string();
    if (want.is_zero()) continue;
    const Rational ratio = got.coefficients().back() / want.coefficients().back();
    EXPECT_GT(ratio, 0) << "a=" << dividend.to_string() << " b=" << b.to_string();
    EXPECT_EQ(got, want * ratio) << "a=" << dividend.to_string() << " b=" << b.to_string();
    Integer content(0);
    for (const auto& c : got.coefficients()) {
      ASSERT_EQ(c.get_den(), 1) << got.to_string();
      mpz_gcd(content.get_mpz_t(), content.get_mpz_t(), c.get_num_mpz_t());
    }
    EXPECT_EQ(content, 1) << got.to_string();
  }
}
