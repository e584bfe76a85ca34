// Strict specs and options: duplicate keys, control characters and huge values in
// echoed input, empty option values, out-of-range seeds and oversized files are each refused
// with exit code 2 and exactly one line.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "exact/input_error.h"
#include "input/spec.h"
#include "test_support.h"

using namespace pbound;
using pbound::testing::line_count;
using pbound::testing::RunResult;
using pbound::testing::run_pbound;
using pbound::testing::source_path;
using pbound::testing::write_spec_file;

namespace {
void expect_one_line_refusal(const RunResult& r, const std::string& what, const std::string& must_contain) {
  EXPECT_EQ(r.exit_code, 2) << what << ": " << r.out.substr(0, 300);
  EXPECT_EQ(line_count(r.out), 1) << what << ": " << r.out.substr(0, 300);
  EXPECT_NE(r.out.find(must_contain), std::string::npos) << what << ": " << r.out.substr(0, 300);
  EXPECT_LT(r.out.size(), 1500u) << what;
}
const std::string kChain = R"({"system": {"type": "integrator_chain", "n": 3}, "p": 2, "R": ["2", "20", "18"],
  "saturation": {"type": "paper_quartic"}})";
}  // namespace

// A second "system" used to turn a chain spec into a skew spec (the last one won).
TEST(StrictSpecs, ADuplicateKeyIsAnErrorNamingTheKey) {
  std::string top = write_spec_file("dup_top", R"({"system": {"type": "integrator_chain", "n": 3},
    "system": {"type": "skew_symmetric", "A": [["0","1"],["-1","0"]], "b": ["0","1"]}, "p": 1, "R": ["1","1"], "alpha": "1/2"})");
  expect_one_line_refusal(run_pbound("certify " + top, 30), "top level", "duplicate key \"system\"");
  std::string nested = write_spec_file("dup_nested", R"({"system": {"type": "integrator_chain", "n": 3, "n": 4}, "p": 2,
    "R": ["2", "20", "18"], "saturation": {"type": "paper_quartic"}})");
  expect_one_line_refusal(run_pbound("certify " + nested, 30), "nested", "system: duplicate key \"n\"");
  std::string in_list = write_spec_file("dup_list", R"({"system": {"type": "integrator_chain", "n": 2}, "p": 1, "R": ["1","1"],
    "saturation": [{"type": "paper_quartic"}, {"type": "paper_quartic", "type": "hermite"}]})");
  expect_one_line_refusal(run_pbound("certify " + in_list, 30), "in a list", "duplicate key \"type\"");
}

TEST(StrictSpecs, EchoedInputWithNewlinesOrGreatLengthStaysOnOneShortLine) {
  std::string long_type(100000, 'x');
  for (const std::string& type : {std::string("a\\nb"), std::string("tab\\there"), long_type}) {
    std::string spec = write_spec_file("echo", R"({"system": {"type": ")" + type + R"("}})");
    expect_one_line_refusal(run_pbound("certify " + spec, 30), type.substr(0, 20), "system.type");
  }
  std::string key = write_spec_file("echo_key", R"({"system": {"type": "integrator_chain", "n": 3}, "p": 2, "R": ["2", "20", "18"],
    "saturation": {"type": "paper_quartic"}, "bad\nkey": 1})");
  expect_one_line_refusal(run_pbound("certify " + key, 30), "key with a newline", "unknown field");
  expect_one_line_refusal(run_pbound("certify \"$(printf 'no\\nsuch.json')\"", 30), "path with a newline", "cannot read");
  expect_one_line_refusal(run_pbound("certify " + source_path("examples/triple_integrator.json") + " --lambda \"$(printf '1\\n2')\"", 30),
                          "option value with a newline", "--lambda");
  // The same guarantee in process, for any InputError.
  InputError e("field\nname", std::string(5000, 'y') + "\n\x01");
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  EXPECT_LT(std::string(e.what()).size(), 1300u);
}

TEST(StrictSpecs, EmptyOptionValuesAndNegativeSeedsAreErrors) {
  const std::string chain = source_path("examples/triple_integrator.json");
  const std::string skew = source_path("examples/harmonic_oscillator.json");
  expect_one_line_refusal(run_pbound("certify " + chain + " --lambda ''", 30), "--lambda ''", "--lambda");
  expect_one_line_refusal(run_pbound("certify " + skew + " --beta ''", 30), "--beta ''", "--beta");
  expect_one_line_refusal(run_pbound("certify " + chain + " --proof-log ''", 30), "--proof-log ''", "--proof-log");
  expect_one_line_refusal(run_pbound("measure " + chain + " --lambda ''", 30), "measure --lambda ''", "--lambda");
  for (const char* seed : {"-1", "1.5", "''", "99999999999999999999"})
    expect_one_line_refusal(run_pbound("measure " + chain + " --seed " + seed, 30), std::string("--seed ") + seed, "--seed");
  expect_one_line_refusal(run_pbound("certify " + chain + " --max-seconds ''", 30), "--max-seconds ''", "--max-seconds");
  expect_one_line_refusal(run_pbound("certify " + chain + " --max-memory 0", 30), "--max-memory 0", "--max-memory");
}

// A 45 MB spec took 654 MB to parse before its size was looked at: the size is checked first.
TEST(StrictSpecs, AnOversizedSpecFileIsRefusedBeforeParsing) {
  std::string big = kChain.substr(0, kChain.size() - 1) + R"(, "comment": ")" + std::string(kMaxSpecBytes, 'c') + "\"}";
  std::string spec = write_spec_file("oversized", big);
  RunResult r = run_pbound("certify " + spec, 30, 200000);  // 200 MB would not hold the parsed text twice
  expect_one_line_refusal(r, "5 MB spec", "larger than");
  EXPECT_THROW(load_spec_file(spec), InputError);
  expect_one_line_refusal(run_pbound("certify /dev/zero", 30, 200000), "/dev/zero", "larger than");
}

// The message for a nonzero diagonal used to read "A[0][0] = 1 but A[0][0] = 1".
TEST(StrictSpecs, ANonzeroDiagonalEntryIsNamedOnce) {
  std::string spec = write_spec_file("diag", R"({"system": {"type": "skew_symmetric", "A": [["1","0"],["0","0"]],
    "b": ["0","1"]}, "p": 1, "R": ["1","1"], "alpha": "1/2"})");
  RunResult r = run_pbound("certify " + spec, 30);
  expect_one_line_refusal(r, "diagonal", "diagonal entry A[0][0] = 1 must be 0");
  EXPECT_EQ(r.out.find("but"), std::string::npos) << r.out;
}

// Nesting 40 000 arrays deep (80 KB) once cost 2.3 GiB before its refusal: each open level held
// its path. Refused at once, at the top level or inside a field; a plain deep-enough spec passes.
TEST(StrictSpecs, NestingBeyondTheDepthLimitIsRefusedInOneLineWithoutGrowingMemory) {
  const std::string deep(40000, '[');
  expect_one_line_refusal(run_pbound("certify " + write_spec_file("deep_top", deep + std::string(40000, ']')), 30, 1L << 20),
                          "top level", "nested more than 64");
  const std::string in_field = R"({"system": {"type": "integrator_chain", "n": 3}, "p": 2, "R": ["2", "20", "18"],
    "saturation": {"type": "paper_quartic"}, "units": )" + deep + std::string(40000, ']') + "}";
  expect_one_line_refusal(run_pbound("certify " + write_spec_file("deep_field", in_field), 30, 1L << 20), "in a field", "nested more than 64");
  const RunResult ok = run_pbound("certify " + write_spec_file("shallow", kChain), 30);
  EXPECT_EQ(ok.exit_code, 0) << ok.out.substr(0, 300);
}

// Tight bounds of chains stop at 8 integrators (the interval gradients' size): a longer chain
// asked for them is bad input, named, not an internal error.
TEST(StrictSpecs, ATightChainLongerThanEightIsRefusedInOneLineNamingN) {
  const std::string nine = write_spec_file("chain9", R"({"system": {"type": "integrator_chain", "n": 9}, "p": 1, "R": ["1", "1"],
    "saturation": {"type": "hermite", "p": 2, "sigma_max": "2", "L": "1", "S": "2", "alpha": "1"}})");
  expect_one_line_refusal(run_pbound("certify " + nine + " --tight", 60), "n = 9 --tight", "n: is 9: tight bounds");
  const RunResult recursion = run_pbound("certify " + nine, 60);
  EXPECT_EQ(recursion.exit_code, 0) << recursion.out.substr(0, 300);
}

// A range check lets NaN through (every comparison with it is false): --max-seconds nan is refused.
TEST(StrictSpecs, ANaNTimeLimitIsRefusedInOneLine) {
  for (const char* v : {"nan", "NaN", "-nan"})
    expect_one_line_refusal(run_pbound("certify " + write_spec_file("nan_budget", kChain) + " --max-seconds " + v, 30),
                            std::string("--max-seconds ") + v, "--max-seconds");
}
