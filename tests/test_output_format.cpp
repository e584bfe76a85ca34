// The output naming rule (json/exact_field.h, docs/output-format.md): the exact string is the
// value itself, and the float beside it is on the bound's safe side.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "json/exact_field.h"
#include "test_support.h"
#include "exact/rational_convert.h"

using namespace pbound;
using nlohmann::json;
using pbound::testing::q;

TEST(OutputFormat, ExactStringIsTheValueAndFloatIsOnTheRequestedSide) {
  std::mt19937 rng(7);
  for (int k = 0; k < 2000; ++k) {
    Rational v = pbound::testing::random_rational(rng, 1000000007L, 999999937L);
    json j;
    put_exact(j, "up", v, Rounding::Up);
    put_exact(j, "down", v, Rounding::Down);
    put_exact(j, "near", v);
    ASSERT_EQ(parse_rational(j["up"].get<std::string>()), v);
    const double up = j["up_float"].get<double>(), down = j["down_float"].get<double>(), near = j["near_float"].get<double>();
    EXPECT_GE(Rational(up), v) << exact_string(v);
    EXPECT_LE(Rational(down), v) << exact_string(v);
    // Adjacent doubles around v (equal when v is a double), and the nearest is one of them.
    EXPECT_LE(up, std::nextafter(down, std::numeric_limits<double>::infinity())) << exact_string(v);
    EXPECT_TRUE(near == up || near == down) << exact_string(v);
    EXPECT_LE(abs_q(Rational(near) - v), abs_q(Rational(near == up ? down : up) - v)) << exact_string(v);
  }
}

TEST(OutputFormat, ListsMatricesAndIntervalsFollowTheRuleEntryByEntry) {
  json j;
  put_exact(j, "R", std::vector<Rational>{q(2), q(20), q(1, 3)}, Rounding::Up);
  EXPECT_EQ(j["R"], json({"2", "20", "1/3"}));
  EXPECT_EQ(j["R_float"][0], 2.0);
  EXPECT_GE(Rational(j["R_float"][2].get<double>()), q(1, 3));
  put_exact(j, "M", RationalMatrix{{q(1, 2), q(-3)}, {q(0), q(7, 4)}});
  EXPECT_EQ(j["M"], json::array({json::array({"1/2", "-3"}), json::array({"0", "7/4"})}));
  EXPECT_EQ(j["M_float"], json::array({json::array({0.5, -3.0}), json::array({0.0, 1.75})}));
  put_exact(j, "I", QInterval{q(1, 3), q(2, 3)});
  EXPECT_LE(Rational(j["I_float"][0].get<double>()), q(1, 3));
  EXPECT_GE(Rational(j["I_float"][1].get<double>()), q(2, 3));
  EXPECT_GT(j["I_float"][1].get<double>(), 2.0 / 3);  // the nearest double to 2/3 is below it
}

TEST(OutputFormat, AValueBeyondTheDoublesHasANullFloat) {
  json j;
  put_exact(j, "big", parse_rational("1e400"), Rounding::Up);
  EXPECT_TRUE(j["big_float"].is_null());
  put_exact(j, "big_down", parse_rational("1e400"), Rounding::Down);
  EXPECT_EQ(j["big_down_float"].get<double>(), std::numeric_limits<double>::max());
}
