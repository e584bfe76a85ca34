// Proof logs of `certify LTI_SPEC --tight` (proof/emit/lti_facts.h, lti_tight_proof_log): the
// LTI prefix (lti.spec, lti.reduction) then the reduced system's tight facts, linked by lti.link.
// An honest log passes `pbound check` with claims reduced_from lti; a changed transform, or a
// tight spec that is not the reduction's system, fails at the fact that carries it; what the
// tight facts of an lti spec cannot state (q > 1, an algebraic witness) is refused with exit 2.
// Logs in a metric D != I: tests/test_tight_skew_metric_log.cpp.
#include <gtest/gtest.h>

#include <fstream>

#include "check/checker.h"
#include "exact/rational.h"
#include "forge.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;
using nlohmann::json;

std::vector<Fact> read_log(const std::string& path) { return read_log_file(path); }

std::string log_path(const std::string& name) {
  return ::testing::TempDir() + "/pbound_lti_tight_" + std::to_string(::getpid()) + "_" + name + ".jsonl";
}

// Case 1: the rotated double integrator (r = n = 2, M != I).
const std::string& chain_log_path() {
  static const std::string path =
      shared_proof_log("lti_tight_chain", source_path("examples/lti_double_integrator_rotated.json") + " --tight --gap 0.2");
  return path;
}

// Case 2 with D = I: the harmonic oscillator stated as an lti system (alpha = 1/2, q = 1).
const std::string& skew_log_path() {
  static const std::string path = [] {
    std::ifstream in(source_path("examples/harmonic_oscillator.json"));
    json spec = json::parse(in);
    spec["system"]["type"] = "lti";
    spec.erase("simulation");
    return shared_proof_log("lti_tight_skew", write_spec_file("lti_tight_log_skew", spec.dump()) + " --tight --gap 0.2");
  }();
  return path;
}

// `pbound check` on a (tampered) log written back as JSON lines.
RunResult check_written(const std::vector<Fact>& log, const std::string& name) {
  std::string p = log_path(name);
  std::ofstream out(p);
  write_proof_log(out, log);
  out.close();
  return run_pbound("check " + p, 120);
}

std::size_t index_of(const std::vector<Fact>& log, const std::string& id) {
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i].id == id) return i;
  return log.size();
}

TEST(LtiTightLog, HonestLogsPassPbondCheckAndClaimTheReduction) {
  for (const std::string& p : {chain_log_path(), skew_log_path()}) {
    std::vector<Fact> log = read_log(p);
    ASSERT_GT(log.size(), 5u) << p;
    EXPECT_EQ(log[0].rule, "lti.spec");
    EXPECT_EQ(log[1].rule, "lti.reduction");
    EXPECT_LT(index_of(log, "lti_link"), log.size());
    check::CheckResult c = check::check_log(log);
    ASSERT_TRUE(c.ok) << p << ": " << (c.failure ? c.failure->id + ": " + c.failure->what : "");
    EXPECT_EQ(c.claims["reduced_from"], "lti");
    EXPECT_TRUE(c.claims.contains("orders"));
    RunResult r = run_pbound("check --json " + p, 120);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    EXPECT_EQ(json::parse(r.out)["claims"]["reduced_from"], "lti") << r.out;
  }
}

TEST(LtiTightLog, AChangedTransformEntryFailsAtTheReduction) {
  std::vector<Fact> log = read_log(chain_log_path());
  Fact& red = log[index_of(log, "lti_reduction")];
  Rational m = parse_rational(red.data["M"][0][0]);
  red.data["M"][0][0] = exact_string(Rational(m + 1));
  check::CheckResult c = check::check_log(log);
  ASSERT_FALSE(c.ok);
  EXPECT_EQ(c.failure->id, "lti_reduction") << c.failure->what;
  RunResult r = check_written(log, "changed_M");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("lti_reduction"), std::string::npos) << r.out;
  std::vector<Fact> log2 = read_log(chain_log_path());
  Fact& red2 = log2[index_of(log2, "lti_reduction")];
  red2.data["T"][1][0] = exact_string(Rational(parse_rational(red2.data["T"][1][0]) + Rational(1, 3)));
  check::CheckResult c2 = check::check_log(log2);
  ASSERT_FALSE(c2.ok);
  EXPECT_EQ(c2.failure->id, "lti_reduction") << c2.failure->what;
}

// A tight skew spec that is still skew-symmetric (its own rule passes) but not the reduction's F.
TEST(LtiTightLog, ATightSpecThatIsNotTheReducedSystemFailsAtTheLink) {
  std::vector<Fact> log = read_log(skew_log_path());
  Fact& spec = log[index_of(log, "tight.skew.spec")];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) spec.data["A"][i][j] = exact_string(Rational(parse_rational(spec.data["A"][i][j]) * 2));
  check::CheckResult c = check::check_log(log);
  ASSERT_FALSE(c.ok);
  EXPECT_EQ(c.failure->id, "lti_link") << c.failure->what;
  EXPECT_NE(c.failure->what.find("not the reduction's F"), std::string::npos) << c.failure->what;
  EXPECT_EQ(check_written(log, "changed_A").exit_code, 1);
  // Case 1's gains are Theorem 1's at the spec's lambda (the reduction fixes only J_r, e_r): a
  // changed gain is not the checker's derivation.
  std::vector<Fact> log3 = read_log(chain_log_path());
  Fact& chain = log3[index_of(log3, "tight.spec")];
  chain.data["k"][0][0] = exact_string(Rational(parse_rational(chain.data["k"][0][0]) * 2));
  check::CheckResult c3 = check::check_log(log3);
  ASSERT_FALSE(c3.ok);
  EXPECT_EQ(c3.failure->id, "tight.spec") << c3.failure->what;
  EXPECT_NE(c3.failure->what.find("not Theorem 1's gain"), std::string::npos) << c3.failure->what;
  // A chain log whose link cites no problem statement links nothing.
  std::vector<Fact> log2 = read_log(chain_log_path());
  log2[index_of(log2, "lti_link")].cites = {"lti_reduction"};
  check::CheckResult c2 = check::check_log(log2);
  ASSERT_FALSE(c2.ok);
  EXPECT_EQ(c2.failure->id, "lti_link") << c2.failure->what;
}

// q > 1 is refused, in the Euclidean norm and in a metric D != I alike.
TEST(LtiTightLog, NonIntegerTwoAlphaMinusOneIsRefusedWithOneLine) {
  json metric = json::parse(std::ifstream(source_path("examples/lti_oscillator_rotated.json")));  // D != I
  json quarter = json::parse(std::ifstream(source_path("examples/harmonic_oscillator.json")));
  quarter["system"]["type"] = "lti";
  quarter.erase("simulation");
  for (json spec : {metric, quarter}) {
    spec["alpha"] = "3/4";  // 2 alpha - 1 = 1/2: q = 2
    RunResult r = run_pbound("certify " + write_spec_file("lti_tight_log_refused", spec.dump()) + " --tight --gap 0.3 --proof-log " +
                                 log_path("refused"),
                             60);
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_EQ(line_count(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("--proof-log"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("q = 2"), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace pbound
