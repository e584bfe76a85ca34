// `pbound certify` on skew-symmetric specs, through the binary: bad input is exit code 2 with
// one line naming the field; --json and --proof-log carry the certificate.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "proof/format/proof_log.h"
#include "test_support.h"

using pbound::testing::line_count;
using pbound::testing::run_pbound;
using pbound::testing::write_spec_file;
using pbound::testing::source_path;

namespace {
const char* kTwoFreqA = R"([["0","1","0","0"],["-1","0","0","0"],["0","0","0","2"],["0","0","-2","0"]])";

void expect_rejected(const std::string& name, const std::string& spec, const std::string& field, const std::string& extra = "") {
  auto r = run_pbound("certify " + write_spec_file(name, spec) + " " + extra);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(line_count(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(field), std::string::npos) << r.out;
}
}  // namespace

TEST(SkewCli, RejectsAMatrixThatIsNotSkewSymmetric) {
  expect_rejected("notskew", R"({"system":{"type":"skew_symmetric","A":[["0","5"],["5","0"]],"b":["0","1"]},"p":1,"R":["2","2"],"alpha":"1/2"})",
                  "system.A");
  expect_rejected("diag", R"({"system":{"type":"skew_symmetric","A":[["1","0"],["0","0"]],"b":["0","1"]},"p":1,"R":["2","2"],"alpha":"1/2"})",
                  "skew-symmetric");
}

TEST(SkewCli, RejectsAnUncontrollablePair) {
  // b excites only the frequency-1 block.
  expect_rejected("uncontrollable",
                  std::string(R"({"system":{"type":"skew_symmetric","A":)") + kTwoFreqA +
                      R"(,"b":["0","1","0","0"]},"p":2,"R":["1","2","4"],"alpha":"1/2"})",
                  "not controllable");
  // Two equal frequencies cannot be controlled by one input, whatever b is.
  expect_rejected("equal_frequencies",
                  R"({"system":{"type":"skew_symmetric","A":[["0","1","0","0"],["-1","0","0","0"],["0","0","0","1"],["0","0","-1","0"]],"b":["0","1","0","1"]},"p":1,"R":["1","1"],"alpha":"1/2"})",
                  "not controllable");
}

TEST(SkewCli, RejectsBadGainsAndExponents) {
  const std::string ok = R"({"system":{"type":"skew_symmetric","A":[["0","5"],["-5","0"]],"b":["0","1"]},"p":1,"R":["2","2"],"alpha":"ALPHA"})";
  auto with_alpha = [&](const std::string& a) { return ok.substr(0, ok.find("ALPHA")) + a + ok.substr(ok.find("ALPHA") + 5); };
  expect_rejected("alpha_small", with_alpha("1/4"), "alpha");
  expect_rejected("alpha_text", with_alpha("half"), "alpha");
  expect_rejected("beta_neg", with_alpha("1/2"), "--beta", "--beta -1/3");
  expect_rejected("beta_text", with_alpha("1/2"), "--beta", "--beta abc");
  expect_rejected("lambda", with_alpha("1/2"), "--lambda", "--lambda 2");
  expect_rejected("R_count", R"({"system":{"type":"skew_symmetric","A":[["0","5"],["-5","0"]],"b":["0","1"]},"p":2,"R":["2","2"],"alpha":"1/2"})", "R");
}

TEST(SkewCli, JsonCarriesBoundsBetaMaxAndFeedback) {
  auto r = run_pbound("certify " + source_path("examples/harmonic_oscillator.json") + " --json --beta 7/20");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["bounds"].size(), 1u);
  EXPECT_EQ(j["bounds"][0]["order"], 1);
  EXPECT_EQ(j["bounds"][0]["coefficients"][1], "5");
  EXPECT_TRUE(j["bounds"][0]["holds"].get<bool>());
  EXPECT_TRUE(j["bounds"][0].contains("value"));
  EXPECT_EQ(j["status"], "CERTIFIED");
  EXPECT_TRUE(j.contains("beta_max"));
  EXPECT_EQ(j["beta_max_root"]["binding_order"], 1);
  EXPECT_NE(j["feedback"]["formula"].get<std::string>().find("7/20"), std::string::npos);
  auto r2 = run_pbound("certify " + source_path("examples/harmonic_oscillator.json") + " --json --beta 2/5");
  ASSERT_EQ(r2.exit_code, 0) << r2.out;
  EXPECT_EQ(nlohmann::json::parse(r2.out)["status"], "NOT_CERTIFIED");
}

TEST(SkewCli, ProofLogHasEveryFactOfTheTwoFrequencyExample) {
  std::string log = ::testing::TempDir() + "/pbound_skew_log.jsonl";
  auto r = run_pbound("certify " + source_path("examples/skew_two_frequencies.json") + " --proof-log " + log);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(log);
  std::set<std::string> ids;
  for (const pbound::Fact& f : pbound::read_proof_log(in)) ids.insert(f.id);
  for (const char* id : {"spec", "controllability", "hemisphere_field", "U[2]", "M[1]", "M[2]", "amplitude", "beta_max", "verdict[2]"})
    EXPECT_TRUE(ids.count(id)) << id;
  std::ifstream md(::testing::TempDir() + "/pbound_skew_log.md");
  EXPECT_TRUE(md.good());
}
