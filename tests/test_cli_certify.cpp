// The `pbound certify` command on chains: JSON output, proof log files, and every kind of bad
// input (exit code 2 and exactly one line naming the field).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "proof/emit/proof_log_writer.h"
#include "exact/rational.h"
#include "test_support.h"
#include "exact/rational_convert.h"

using pbound::testing::run_pbound;
using pbound::testing::write_spec_file;
using pbound::testing::line_count;
using pbound::testing::source_path;
namespace fs = std::filesystem;

namespace {


const std::string kGood =
    R"({"system": {"type": "integrator_chain", "n": 3}, "p": 2, "R": ["2", "20", "18"],
        "saturation": {"type": "paper_quartic"}, "mu_max": ["1/12", "2/5"]})";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  auto pos = s.find(from);
  if (pos == std::string::npos) throw std::logic_error("test spec edit not found: " + from);
  return s.replace(pos, from.size(), to);
}

void expect_bad_input(const std::string& name, const std::string& spec_text, const std::string& must_mention,
                      const std::string& extra_args = "") {
  auto r = run_pbound("certify " + write_spec_file(name, spec_text) + " " + extra_args);
  EXPECT_EQ(r.exit_code, 2) << name << ": " << r.out;
  EXPECT_EQ(line_count(r.out), 1) << name << ": expected one line, got\n" << r.out;
  EXPECT_NE(r.out.find(must_mention), std::string::npos) << name << ": '" << must_mention << "' not in: " << r.out;
}
}  // namespace

TEST(CertifyCli, JsonHasBoundsLambdaMinAndFeedback) {
  auto r = run_pbound("certify " + source_path("examples/triple_integrator.json") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["bounds"].size(), 2u);
  for (const auto& b : j["bounds"]) {
    EXPECT_TRUE(b.contains("order") && b.contains("R") && b.contains("coefficients") && b.contains("value") &&
                b.contains("holds"));
    EXPECT_EQ(b["coefficients"][0], "0");
  }
  EXPECT_EQ(j["bounds"][0]["holds"], true);
  EXPECT_EQ(j["bounds"][1]["holds"], false);
  EXPECT_EQ(j["status"], "NOT_CERTIFIED");
  EXPECT_TRUE(j.contains("lambda_min") && j.contains("lambda_min_root") && j.contains("feedback") && j.contains("constants"));
  // lambda_min (the certified rational) is above the exact root (at or above its isolating
  // interval's upper end) and close to it; its float is above it too.
  pbound::Rational up = pbound::parse_rational(j["lambda_min"].get<std::string>());
  pbound::Rational hi = pbound::parse_rational(j["lambda_min_root"]["isolating_interval"][1].get<std::string>());
  EXPECT_GE(up, hi);
  EXPECT_LT(pbound::Rational(up - hi) / hi, pbound::Rational(1, pbound::Integer("1000000000000")));
  EXPECT_GE(pbound::Rational(j["lambda_min_float"].get<double>()), up);
  EXPECT_EQ(j["constants"]["Delta"]["value"], "25/63");
}

TEST(CertifyCli, LambdaOptionOverridesTheSpecAndCertifiesWhenLargeEnough) {
  auto r = run_pbound("certify " + source_path("examples/triple_integrator.json") + " --lambda 18 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "CERTIFIED");
  EXPECT_EQ(j["lambda"], "18");
  EXPECT_EQ(j["feedback"]["lambda"], "18");
}

TEST(CertifyCli, ProofLogIsJsonLinesWithEarlierCitationsAndAMarkdownTwin) {
  fs::path log = fs::path(::testing::TempDir()) / ("pbound_" + std::to_string(::getpid()) + "_proof.jsonl");
  auto r = run_pbound("certify " + source_path("examples/triple_integrator.json") + " --proof-log " + log.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(log);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  auto header = nlohmann::json::parse(line);  // the format's header comes first
  EXPECT_EQ(header["format"], "pbound-proof-log") << line;
  EXPECT_EQ(header["version"], pbound::kProofLogVersion) << line;
  std::set<std::string> ids;
  int n = 0;
  while (std::getline(in, line)) {
    auto f = nlohmann::json::parse(line);
    for (const auto& c : f["cites"]) EXPECT_TRUE(ids.count(c.get<std::string>())) << line;
    EXPECT_FALSE(f["rule"].get<std::string>().empty());
    ids.insert(f["id"].get<std::string>());
    ++n;
  }
  EXPECT_GT(n, 40);
  EXPECT_TRUE(ids.count("lambda_min"));
  std::ifstream md(pbound::markdown_path_for(log.string()));
  std::string all((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("Assertion 2"), std::string::npos);
}

TEST(CertifyCli, WithoutLambdaItReportsTheSmallestLambda) {
  auto r = run_pbound("certify " + write_spec_file("nolambda", kGood) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "CERTIFIED");
  EXPECT_FALSE(j["bounds"][0].contains("holds"));
  EXPECT_NEAR(j["lambda_min_float"].get<double>(), 17.8294522095, 1e-9);
}

TEST(CertifyCli, HermiteAndPiecewiseSaturationsAreAccepted) {
  std::string hermite = with(R"({"type": "paper_quartic"})",
                             R"({"type":"hermite","p":3,"sigma_max":"3/2","L":"1","S":"2","alpha":"1"})");
  // The hermite parameters are the ones used (its 4-tuple is read back), and the checker, which
  // re-derives the 4-tuple from the pieces exactly, accepts the log.
  const std::string hermite_log = ::testing::TempDir() + "/pbound_cli_hermite_" + std::to_string(::getpid()) + ".jsonl";
  auto h = run_pbound("certify " + write_spec_file("hermite", hermite) + " --json --proof-log " + hermite_log);
  ASSERT_EQ(h.exit_code, 0) << h.out;
  const auto hj = nlohmann::json::parse(h.out);
  ASSERT_FALSE(hj["saturations"].empty());
  for (const auto& sat : hj["saturations"]) {
    EXPECT_EQ(sat["sigma_max"], "3/2") << sat.dump();
    EXPECT_EQ(sat["L"], "1") << sat.dump();
    EXPECT_EQ(sat["S"], "2") << sat.dump();
    EXPECT_EQ(sat["alpha"], "1") << sat.dump();
  }
  auto hk = run_pbound("check " + hermite_log);
  EXPECT_EQ(hk.exit_code, 0) << hk.out;
  std::string pw = with(R"({"type": "paper_quartic"})",
                        R"({"type":"piecewise","pieces":[{"from":"0","to":"1","coefficients":["0","1"]},
                            {"from":"1","to":"3/2","coefficients":["-4","15","-18","10","-2"]},
                            {"from":"3/2","to":"2","coefficients":["50","-120","108","-42","6"]},
                            {"from":"2","to":"inf","coefficients":["2"]}]})");
  auto a = run_pbound("certify " + write_spec_file("pw", pw) + " --json");
  auto b = run_pbound("certify " + write_spec_file("quartic", kGood) + " --json");
  ASSERT_EQ(a.exit_code, 0) << a.out;
  EXPECT_EQ(nlohmann::json::parse(a.out)["bounds"], nlohmann::json::parse(b.out)["bounds"]);
}

TEST(CertifyCli, BadInputGetsExitCodeTwoAndOneLineNamingTheField) {
  expect_bad_input("malformed", "{\"system\": ", "malformed JSON");
  expect_bad_input("notobject", "[1, 2]", "JSON object");
  expect_bad_input("missing_p", with(R"("p": 2,)", ""), "p: is missing");
  expect_bad_input("p_string", with(R"("p": 2)", R"("p": "two")"), "p: must be an integer");
  expect_bad_input("p_negative", with(R"("p": 2)", R"("p": -1)"), "p: must be in");
  expect_bad_input("n_zero", with(R"("n": 3)", R"("n": 0)"), "system.n");
  expect_bad_input("R_count", with(R"(["2", "20", "18"])", R"(["2", "20"])"), "R: needs p + 1 = 3");
  expect_bad_input("R_zero", with(R"("20")", R"("0")"), "R[1]: must be positive");
  expect_bad_input("R_text", with(R"("20")", R"("twenty")"), "R[1]");
  expect_bad_input("R_negative_number", with(R"("20")", "-20.5"), "R[1]: must be positive");
  expect_bad_input("mu_big", with(R"("2/5")", R"("1/2")"), "mu_max[1]");
  expect_bad_input("mu_chain", with(R"("1/12")", R"("1/10")"), "mu_max[0]");
  expect_bad_input("mu_count", with(R"(["1/12", "2/5"])", R"(["2/5"])"), "mu_max");
  expect_bad_input("lambda_small", with(R"("mu_max")", R"("lambda": "1/2", "mu_max")"), "lambda: must be >= 1");
  expect_bad_input("unknown_key", with(R"("p": 2,)", R"("p": 2, "lamda": "3",)"), "lamda: unknown field");
  expect_bad_input("sat_type", with("paper_quartic", "cubic"), "unknown saturation type");
  expect_bad_input("sat_not_Cp", with(R"({"type": "paper_quartic"})",
                                      R"({"type":"hermite","p":1,"sigma_max":"3/2","L":"1","S":"2","alpha":"1"})"),
                   "not in S(2): C^2 fails at the breakpoint r = 1");
  std::string sign_change = with(R"({"type": "paper_quartic"})",
                                 R"({"type":"piecewise","pieces":[{"from":"0","to":"1","coefficients":["0","1"]},
                                     {"from":"1","to":"2","coefficients":["17","-24","8"]},
                                     {"from":"2","to":"inf","coefficients":["1"]}]})");
  sign_change = sign_change.replace(sign_change.find(R"("p": 2)"), 6, R"("p": 0)");
  sign_change = sign_change.replace(sign_change.find(R"(["2", "20", "18"])"), 17, R"(["2"])");
  expect_bad_input("sat_sign", sign_change, "r sigma(r) > 0 fails on the piece [1, 2]");
  expect_bad_input("sat_count", with(R"({"type": "paper_quartic"})", R"([{"type": "paper_quartic"}])"),
                   "saturation: a list needs n = 3");
  expect_bad_input("system_type", with("integrator_chain", "spaceship"), "unknown system type");
  expect_bad_input("lambda_cli", kGood, "--lambda", "--lambda 0.5");
  expect_bad_input("lambda_cli_text", kGood, "--lambda", "--lambda abc");
  expect_bad_input("beta_on_chain", kGood, "--beta: applies to skew_symmetric", "--beta 1/3");
  auto failing = run_pbound("certify " + source_path("examples/ssy_double_integrator.json"));
  EXPECT_EQ(failing.exit_code, 2) << failing.out;
  EXPECT_NE(failing.out.find("not p-bounded"), std::string::npos) << failing.out;
  auto missing = run_pbound("certify /nonexistent/spec.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.out.find("cannot read"), std::string::npos);
  auto no_args = run_pbound("certify");
  EXPECT_EQ(no_args.exit_code, 2);
  auto unknown = run_pbound("certfy examples/triple_integrator.json");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(line_count(unknown.out), 1) << unknown.out;
  EXPECT_NE(unknown.out.find("unknown command 'certfy'"), std::string::npos) << unknown.out;
}

// A problem whose exact expansion would run for minutes is refused (exit 2), not left to hang.
TEST(CertifyCli, ExpansionBeyondItsBudgetIsRefusedWithExitCodeTwo) {
  std::string R = "[";
  for (int j = 0; j <= 16; ++j) R += std::string(j ? ", " : "") + "\"1\"";
  R += "]";
  expect_bad_input("too_big",
                   R"({"system": {"type": "integrator_chain", "n": 64}, "p": 16, "R": )" + R +
                       R"(, "saturation": {"type": "hermite", "p": 16, "sigma_max": "2", "L": "1", "S": "2", "alpha": "1"}})",
                   "outgrew its budget");
}

// Every spec shipped in examples/ is accepted: certified (chains, skew systems), or measured
// (the failing feedbacks, which have no certificate).
TEST(Examples, EveryShippedSpecIsAccepted) {
  int seen = 0;
  for (const auto& entry : fs::directory_iterator(source_path("examples"))) {
    if (entry.path().extension() != ".json") continue;
    ++seen;
    std::string text;
    {
      std::ifstream in(entry.path());
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    bool failing = text.find("ssy_double_integrator") != std::string::npos ||
                   text.find("oscillator_saturated") != std::string::npos;
    auto r = run_pbound((failing ? "measure --max-evals 2000 --radius 10 " : "certify ") + entry.path().string() + " --json");
    ASSERT_EQ(r.exit_code, 0) << entry.path() << ": " << r.out.substr(0, 400);
    auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(failing ? j.contains("derivatives") : j.contains("bounds")) << entry.path();
  }
  EXPECT_GE(seen, 7);
}
