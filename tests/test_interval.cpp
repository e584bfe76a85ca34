// Contract of interval/interval.h: every operation's result contains the exact result for every
// choice of reals in the operands. Checked against exact rationals on random operands drawn
// across magnitudes (including subnormals, zeros, huge values and infinite ends), at the ends
// of the operand intervals, where the extremes of + - * / are attained.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "interval/interval.h"

using namespace pbound;

namespace {
double random_double(std::mt19937_64& g) {
  std::uniform_int_distribution<int> kind(0, 9), ex(-1074, 1023);
  std::uniform_real_distribution<double> m(0.5, 1.0);
  double sign = (g() & 1) ? -1.0 : 1.0;
  switch (kind(g)) {
    case 0: return 0.0;
    case 1: return sign * std::numeric_limits<double>::denorm_min() * static_cast<double>(1 + g() % 1000);
    case 2: return sign * std::ldexp(m(g), ex(g));
    case 3: return sign * std::numeric_limits<double>::max() * m(g);
    default: return sign * std::ldexp(m(g), static_cast<int>(g() % 80) - 40);
  }
}
Interval random_interval(std::mt19937_64& g) {
  double a = random_double(g), b = random_double(g);
  return Interval(std::min(a, b), std::max(a, b));
}
// The interval contains the exact value q (q finite).
bool holds(const Interval& r, const Rational& q) { return r.contains(q); }
}  // namespace

TEST(IntervalContract, EveryOperationContainsTheExactResultAtTheOperandsEnds) {
  std::mt19937_64 g(20261213);
  for (int trial = 0; trial < 20000; ++trial) {
    Interval a = random_interval(g), b = random_interval(g);
    Interval sum = a + b, diff = a - b, prod = a * b, quot = a / b;
    for (double x : {a.lo(), a.hi()})
      for (double y : {b.lo(), b.hi()}) {
        Rational X(x), Y(y);
        EXPECT_TRUE(holds(sum, X + Y)) << x << " + " << y << " in " << to_string(sum);
        EXPECT_TRUE(holds(diff, X - Y)) << x << " - " << y << " in " << to_string(diff);
        EXPECT_TRUE(holds(prod, X * Y)) << x << " * " << y << " in " << to_string(prod);
        if (y != 0) {
          EXPECT_TRUE(holds(quot, X / Y)) << x << " / " << y << " in " << to_string(quot);
        }
      }
    if (a.lo() >= 0) {
      Interval r = sqrt(a);
      for (double x : {a.lo(), a.hi()}) {
        Rational lo(r.lo()), hi(r.hi());
        EXPECT_LE(lo * lo, Rational(x)) << "sqrt " << x;
        if (!std::isinf(r.hi())) {
          EXPECT_GE(hi * hi, Rational(x)) << "sqrt " << x;
        }
      }
    }
  }
}

TEST(IntervalContract, InfiniteEndsStayOrderedAndContainTheFiniteProducts) {
  const double inf = std::numeric_limits<double>::infinity();
  Interval half_line(0.0, inf), unit(-1.0, 1.0), zero(0.0);
  Interval p = unit * half_line;
  EXPECT_EQ(p.lo(), -inf);
  EXPECT_EQ(p.hi(), inf);
  Interval z = zero * half_line;  // 0 times any finite point of [0, inf) is 0
  EXPECT_TRUE(z.contains(Rational(0)));
  Interval s = Interval(std::numeric_limits<double>::max()) + Interval(std::numeric_limits<double>::max());
  EXPECT_EQ(s.hi(), inf);
  EXPECT_TRUE(std::isfinite(s.lo()));
}

TEST(IntervalContract, OneUlpOutwardAtMostPerOperation) {
  // The widening is one ulp per end: 1/3 is enclosed by an interval at most 3 ulps wide.
  Interval t = Interval(1.0) / Interval(3.0);
  EXPECT_TRUE(t.contains(Rational(1, 3)));
  EXPECT_LE(t.hi() - t.lo(), 3 * std::ldexp(1.0, -54));
}
