// Exact parsing and safe-direction conversions of rationals.
#include <gtest/gtest.h>

#include "test_support.h"
#include "exact/rational_convert.h"

using namespace pbound;
using pbound::testing::q;

TEST(ParseRational, DecimalsFractionsAndExponentsAreExact) {
  EXPECT_EQ(parse_rational("6.5"), q(13, 2));
  EXPECT_EQ(parse_rational("-7/12"), q(-7, 12));
  EXPECT_EQ(parse_rational("2/4"), q(1, 2));
  EXPECT_EQ(parse_rational("0.1"), q(1, 10));
  EXPECT_EQ(parse_rational("1e-3"), q(1, 1000));
  EXPECT_EQ(parse_rational("2.5E2"), q(250));
  EXPECT_EQ(parse_rational(".5"), q(1, 2));
  EXPECT_EQ(parse_rational("+3"), q(3));
  EXPECT_EQ(parse_rational("0478"), q(478));  // decimal, not octal
  EXPECT_EQ(parse_rational("-0.478"), q(-478, 1000));
  EXPECT_EQ(parse_rational("010/08"), q(10, 8));
}

TEST(ParseRational, RejectsWhatIsNotAnExactNumber) {
  for (const char* bad : {"", "abc", "1/0", "1.2.3", "1/2/3", "--1", "1e", "0x10", "inf", "nan", "3 ", "1/-2"})
    EXPECT_THROW(parse_rational(bad), std::invalid_argument) << "'" << bad << "'";
}

TEST(DecimalString, UpNeverBelowAndDownNeverAboveTheValue) {
  std::mt19937 rng(11);
  for (int t = 0; t < 2000; ++t) {
    Rational x = pbound::testing::random_rational(rng, 1000000, 9999);
    if (t % 3 == 0) x *= Rational(Integer("1000000000000"));
    if (t % 5 == 0) x /= Rational(Integer("1000000000000000"));
    for (int digits : {1, 3, 8, 15}) {
      Rational up = parse_rational(decimal_string(x, digits, Rounding::Up));
      Rational down = parse_rational(decimal_string(x, digits, Rounding::Down));
      ASSERT_GE(up, x) << "x=" << x << " digits=" << digits << " up=" << decimal_string(x, digits, Rounding::Up);
      ASSERT_LE(down, x) << "x=" << x << " digits=" << digits;
      if (x != 0) {  // within one unit of the last digit
        ASSERT_LE(abs_q(up - x), abs_q(x) * Rational(Integer(10)) / Rational(Integer("1" + std::string(digits, '0'))))
            << "x=" << x;
      }
    }
  }
}

TEST(DecimalString, PrintsShortNumbersExactly) {
  EXPECT_EQ(decimal_string(q(13, 2)), "6.5");
  EXPECT_EQ(decimal_string(q(-1, 8)), "-0.125");
  EXPECT_EQ(decimal_string(q(2, 3), 5, Rounding::Up), "0.66667");
  EXPECT_EQ(decimal_string(q(2, 3), 5, Rounding::Down), "0.66666");
  EXPECT_EQ(decimal_string(q(-2, 3), 5, Rounding::Up), "-0.66666");
  EXPECT_EQ(decimal_string(q(99999, 1000), 3), "100");
  EXPECT_EQ(decimal_string(q(123456789), 3, Rounding::Up), "124000000");
}

// The readable form denotes exactly the number decimal_string prints, and it is written with
// an exponent exactly when |x| >= 1e15 or |x| < 1e-6 (decided on the exact value printed).
TEST(ReadableDecimal, DenotesTheSameNumberAndUsesAnExponentExactlyOutsideTheFixedRange) {
  std::mt19937 rng(17);
  const Rational low = parse_rational("1e-6"), high = parse_rational("1e15");
  for (int trial = 0; trial < 3000; ++trial) {
    Rational x = pbound::testing::random_rational(rng, 1000000007, 999983);
    const int scale = static_cast<int>(rng() % 61) - 30;
    x *= parse_rational("1e" + std::to_string(scale));
    const int digits = 1 + static_cast<int>(rng() % 16);
    for (Rounding dir : {Rounding::Up, Rounding::Down, Rounding::Nearest}) {
      const std::string fixed = decimal_string(x, digits, dir), readable = readable_decimal(x, digits, dir);
      const Rational value = parse_rational(fixed);
      ASSERT_EQ(parse_rational(readable), value) << "x=" << x << " digits=" << digits << " fixed=" << fixed << " readable=" << readable;
      const bool outside = value != 0 && (abs_q(value) >= high || abs_q(value) < low);
      ASSERT_EQ(readable.find('e') != std::string::npos, outside) << "x=" << x << " digits=" << digits << " readable=" << readable;
      if (!outside) {
        ASSERT_EQ(readable, fixed);
      }
    }
  }
  EXPECT_EQ(readable_decimal(Rational(0)), "0");
  EXPECT_EQ(readable_decimal(parse_rational("30575257818345500000000"), 15), "3.05752578183455e+22");
  EXPECT_EQ(readable_decimal(parse_rational("-1.432842336e-22"), 10), "-1.432842336e-22");
  EXPECT_EQ(readable_decimal(parse_rational("1e15"), 3), "1e+15");
  EXPECT_EQ(readable_decimal(parse_rational("999999999999999"), 15), "999999999999999");
  EXPECT_EQ(readable_decimal(parse_rational("0.000001"), 3), "0.000001");
  EXPECT_EQ(readable_decimal(parse_rational("0.00000099"), 3), "9.9e-7");
}

TEST(RoundDyadic, IsOnTheRequestedSideAndWithinTheRequestedPrecision) {
  std::mt19937 rng(5);
  for (int t = 0; t < 2000; ++t) {
    Rational x = pbound::testing::random_rational(rng, 1000000007, 999983);
    if (x == 0) continue;
    for (int bits : {4, 30, 66}) {
      Rational up = round_dyadic(x, bits, Rounding::Up), down = round_dyadic(x, bits, Rounding::Down);
      Rational tol = abs_q(x);
      mpq_div_2exp(tol.get_mpq_t(), tol.get_mpq_t(), bits);
      ASSERT_GE(up, x) << "x=" << x << " bits=" << bits;
      ASSERT_LE(down, x) << "x=" << x << " bits=" << bits;
      ASSERT_LE(up - x, tol) << "x=" << x << " bits=" << bits;
      ASSERT_LE(x - down, tol) << "x=" << x << " bits=" << bits;
      ASSERT_TRUE(mpz_popcount(up.get_den_mpz_t()) == 1) << "not dyadic: " << up;
    }
  }
}

TEST(FloorLog2, BracketsTheMagnitude) {
  std::mt19937 rng(3);
  for (int t = 0; t < 1000; ++t) {
    Rational x = pbound::testing::random_rational(rng, 1000000000, 1000000);
    if (x == 0) continue;
    long e = floor_log2(x);
    Rational lo(1), hi(1);
    if (e >= 0) mpq_mul_2exp(lo.get_mpq_t(), lo.get_mpq_t(), e);
    else mpq_div_2exp(lo.get_mpq_t(), lo.get_mpq_t(), -e);
    hi = lo * 2;
    ASSERT_LE(lo, abs_q(x)) << x;
    ASSERT_LT(abs_q(x), hi) << x;
  }
}
