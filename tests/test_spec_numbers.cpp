// JSON numbers in specs are read exactly from their decimal text (input/spec_json.h), never
// through a double; integer fields take any literal whose value is an integer.
#include <gtest/gtest.h>

#include "exact/input_error.h"
#include "input/spec.h"
#include "input/spec_json.h"
#include "test_support.h"
#include "exact/rational_convert.h"

using namespace pbound;
using nlohmann::json;
using pbound::testing::q;
using pbound::testing::run_pbound;
using pbound::testing::source_path;
using pbound::testing::write_spec_file;

namespace {
Rational exact_of(const std::string& literal) {
  return parse_exact(parse_spec_json("{\"x\": " + literal + "}", "test")["x"], "x");
}
}  // namespace

TEST(SpecNumbers, ALiteralIsTheRationalItsDecimalTextDenotes) {
  EXPECT_EQ(exact_of("0.1"), q(1, 10));
  EXPECT_EQ(exact_of("1e-3"), q(1, 1000));
  EXPECT_EQ(exact_of("-2.5E2"), q(-250));
  EXPECT_EQ(exact_of("446.7937"), q(4467937, 10000));
  // The same double as 0.1, but not the same number: the text decides.
  EXPECT_EQ(exact_of("0.1000000000000000055511151231257827"), parse_rational("0.1000000000000000055511151231257827"));
  EXPECT_NE(exact_of("0.1000000000000000055511151231257827"), q(1, 10));
  // Integers beyond 64 bits arrive as a float token: still exact.
  EXPECT_EQ(exact_of("123456789012345678901234567890"), parse_rational("123456789012345678901234567890"));
  EXPECT_EQ(exact_of("7"), q(7));
}

TEST(SpecNumbers, IntegerFieldsTakeIntegralLiteralsAndRefuseOthers) {
  json v = parse_spec_json(R"({"a": 2.0, "b": 3e0, "c": 2.5, "d": "2"})", "test");
  EXPECT_EQ(parse_int(v["a"], "a", 0, 10), 2);
  EXPECT_EQ(parse_int(v["b"], "b", 0, 10), 3);
  EXPECT_THROW(parse_int(v["c"], "c", 0, 10), InputError);
  EXPECT_THROW(parse_int(v["d"], "d", 0, 10), InputError);
  EXPECT_THROW(parse_int(v["b"], "b", 0, 2), InputError);
}

TEST(SpecNumbers, TheLimitsHoldForLiteralsAsForStrings) {
  for (const char* big : {"1e400", "1e-400", "1e302"}) {
    try {
      exact_of(big);
      ADD_FAILURE() << big << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("2^1000"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("x: ", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(parse_spec_json(R"({"x": {"y": 1, "y": 2.5}})", "test"), InputError);
}

// A spec as Python's json.dump writes it from numpy data: every number a float literal.
TEST(SpecNumbers, AFloatSpecCertifiesExactlyAsTheStringSpec) {
  std::string floats = write_spec_file("floats", R"({"system": {"type": "integrator_chain", "n": 3.0}, "p": 2,
    "R": [2.0, 20.0, 18.0], "saturation": {"type": "paper_quartic"}, "mu_max": [0.08333333333333333, 0.4],
    "lambda": 6.5, "simulation": {"x0": [[446.7937, -69.875, 11.05]], "t_end": 400.0}})");
  std::string strings = write_spec_file("strings", R"({"system": {"type": "integrator_chain", "n": 3}, "p": 2,
    "R": ["2", "20", "18"], "saturation": {"type": "paper_quartic"}, "mu_max": ["0.08333333333333333", "2/5"],
    "lambda": "13/2", "simulation": {"x0": [["446.7937", "-69.875", "11.05"]], "t_end": "400"}})");
  auto a = run_pbound("certify " + floats + " --json", 60);
  auto b = run_pbound("certify " + strings + " --json", 60);
  ASSERT_EQ(a.exit_code, 0) << a.out.substr(0, 300);
  ASSERT_EQ(b.exit_code, 0) << b.out.substr(0, 300);
  EXPECT_EQ(json::parse(a.out), json::parse(b.out));
  auto sa = run_pbound("simulate " + floats + " --json", 60);
  auto sb = run_pbound("simulate " + strings + " --json", 60);
  ASSERT_EQ(sa.exit_code, 0) << sa.out.substr(0, 300);
  EXPECT_EQ(json::parse(sa.out), json::parse(sb.out));
}

TEST(SpecNumbers, LiteralsBecomeStringsOfTheirTextWhenWrittenBack) {
  json v = parse_spec_json(R"({"R": [2, 0.1, "1/3"], "x": {"y": 1e-3}})", "test");
  json plain = with_literals_as_strings(v);
  EXPECT_EQ(plain, json::parse(R"({"R": [2, "0.1", "1/3"], "x": {"y": "1e-3"}})"));
  EXPECT_EQ(json_text(v["x"]["y"]), "1e-3");
}
