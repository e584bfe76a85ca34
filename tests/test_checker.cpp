// The independent checker (src/check/): every shipped example's proof log is accepted, and each
// kind of tampering is rejected at the fact that carries it (or at the end, for a missing claim).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <functional>
#include <random>
#include <set>
#include <sstream>

#include "certify/chain_certificate.h"
#include "certify/lti_certificate.h"
#include "certify/saturation.h"
#include "certify/skew_certificate.h"
#include "check/chain_gains.h"
#include "check/checker.h"
#include "check/saturation_membership.h"
#include "check/sturm.h"
#include "exact/real_roots.h"
#include "proof/emit/chain_facts.h"
#include "proof/emit/lti_facts.h"
#include "proof/emit/skew_facts.h"
#include "catalog/examples.h"
#include "input/spec.h"
#include "forge.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace {
using namespace pbound;
using nlohmann::json;

std::vector<Fact> chain_log(const ChainProblem& pr) { return chain_proof_log(chain_certificate(pr)).facts(); }
std::vector<Fact> skew_log(const SkewProblem& pr) { return skew_proof_log(skew_certificate(pr)).facts(); }

Fact& fact(std::vector<Fact>& facts, const std::string& id) {
  for (auto& f : facts)
    if (f.id == id) return f;
  throw std::runtime_error("no fact " + id);
}

std::string describe(const check::CheckResult& r) {
  if (r.ok) return "OK (" + std::to_string(r.facts) + " facts)";
  return "FAILED at " + std::to_string(r.failure->index) + " (" + r.failure->id + "): " + r.failure->what;
}

// Applies `tamper` to a copy of the log and expects the checker to reject it at fact `at`.
// The tampered log, restated, fails at fact `at` (and, when `why` is given, for a reason whose
// message holds it); `what` names the tampering.
void expect_rejected_at(std::vector<Fact> facts, const std::function<void(std::vector<Fact>&)>& tamper, const std::string& at,
                        const std::string& what, const std::string& why = "") {
  tamper(facts);
  pbound::testing::restate(facts);
  check::CheckResult r = check::check_log(facts);
  ASSERT_FALSE(r.ok) << what << ": the tampered log was accepted";
  EXPECT_EQ(r.failure->id, at) << what << ": " << describe(r);
  EXPECT_NE(r.failure->what.find(why), std::string::npos) << what << ": " << describe(r);
}

std::string plus_one(const std::string& q) { return exact_string(parse_rational(q) + 1); }

// The log of a shipped skew example at its largest certified beta, which the checker accepts.
std::vector<Fact> honest_skew_log(const std::string& example) {
  SkewProblem pr = parse_skew_problem(load_example(example));
  pr.beta.reset();
  std::vector<Fact> log = skew_log(pr);
  EXPECT_TRUE(check::check_log(log).ok) << example << ": " << describe(check::check_log(log));
  return log;
}

// Every shipped spec but the paper's two failing feedbacks (which have no certificate) has a
// chain, skew or lti certificate whose log the checker accepts whole.
TEST(Checker, AcceptsTheLogOfEveryShippedExampleWithACertificate) {
  const std::set<std::string> failing = {"ssy_double_integrator", "oscillator_saturated"};
  int specs = 0, checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(examples_dir())) {
    if (e.path().extension() != ".json") continue;  // the specs (examples/python/ holds scripts)
    ++specs;
    json spec = load_spec_file(e.path().string());
    std::string type = system_type(spec);
    std::vector<Fact> facts;
    if (type == "integrator_chain") facts = chain_log(parse_chain_problem(spec));
    else if (type == "skew_symmetric") facts = skew_log(parse_skew_problem(spec));
    else if (type == "lti") facts = lti_proof_log(lti_certificate(parse_lti_problem(spec))).facts();
    else {
      EXPECT_TRUE(failing.count(type)) << e.path() << ": system type " << type << " has no branch here";
      continue;
    }
    check::CheckResult r = check::check_log(facts);
    EXPECT_TRUE(r.ok) << e.path() << ": " << describe(r);
    EXPECT_EQ(r.facts, facts.size());
    ++checked;
  }
  EXPECT_EQ(checked, specs - 2);
  EXPECT_GE(checked, 11);
}

TEST(Checker, ConfirmsTheChainClaimsExactly) {
  ChainCertificate c = chain_certificate(paper_triple_integrator());
  check::CheckResult r = check::check_log(chain_proof_log(c).facts());
  ASSERT_TRUE(r.ok) << describe(r);
  EXPECT_EQ(r.claims["lambda_min_upper"], exact_string(c.lambda_min.upper));
  EXPECT_EQ(r.claims["binding_order"], c.lambda_min.binding_order);
  ASSERT_EQ(r.claims["verdicts"].size(), 2u);
  EXPECT_FALSE(r.claims["verdicts"][1]["holds"].get<bool>());  // the paper's lambda = 6.5 fails order 2
}

TEST(Checker, RejectsATamperedChainLogAtTheTamperedFact) {
  const std::vector<Fact> good = chain_log(paper_triple_integrator());
  ASSERT_TRUE(check::check_log(good).ok);
  expect_rejected_at(good, [](auto& f) {
    auto& c = fact(f, "P[2]").data["s_coefficients"];
    c[1] = plus_one(c[1]);
  }, "P[2]", "a changed coefficient of a bound polynomial");
  expect_rejected_at(good, [](auto& f) {
    auto& c = fact(f, "Z[3,2]").data["s_coefficients"];
    c[c.size() - 1] = plus_one(c[c.size() - 1]);
  }, "Z[3,2]", "a changed coefficient of Z");
  expect_rejected_at(good, [](auto& f) { fact(f, "Delta").data["value"] = "3/25"; }, "Delta", "the paper's Delta instead of the definition's");
  expect_rejected_at(good, [](auto& f) {
    auto& d = fact(f, "sigma1.bar1").data;
    d["value"] = "1";
    d["extremum"] = "1";
    d["enclosure"] = json::array({"1", "1"});
    d["extremum_enclosure"] = json::array({"1", "1"});
  }, "sigma1.bar1", "a sigma-bar below the true max |sigma'| = 3/2");
  expect_rejected_at(good, [](auto& f) {
    auto& d = fact(f, "b_under").data;
    d["value"] = "1";
    d["extremum"] = "1";
    d["enclosure"] = json::array({"1", "1"});
    d["extremum_enclosure"] = json::array({"1", "1"});
  }, "b_under", "a b-under above the true minimum");
  // An enclosure of the extremum that is true (it holds 5/7, and 10/9), with a value on its
  // wrong side: a false "min >= 1" and a false "max <= 1".
  expect_rejected_at(good, [](auto& f) {
    auto& d = fact(f, "b_under").data;
    d["value"] = d["extremum"] = "1";
    d["enclosure"] = d["extremum_enclosure"] = json::array({"1/2", "1"});
  }, "b_under", "a b-under inside a true enclosure of the minimum, above its lower end");
  expect_rejected_at(good, [](auto& f) {
    auto& d = fact(f, "b_over").data;
    d["value"] = d["extremum"] = "1";
    d["enclosure"] = d["extremum_enclosure"] = json::array({"1", "2"});
  }, "b_over", "a b-over inside a true enclosure of the maximum, below its upper end");
  for (std::size_t dropped : {std::size_t(3), std::size_t(12), std::size_t(20), std::size_t(30)}) {
    std::string first_citer;
    for (std::size_t k = dropped + 1; k < good.size() && first_citer.empty(); ++k)
      if (std::count(good[k].cites.begin(), good[k].cites.end(), good[dropped].id)) first_citer = good[k].id;
    ASSERT_FALSE(first_citer.empty()) << good[dropped].id;
    expect_rejected_at(good, [&](auto& f) { f.erase(f.begin() + static_cast<long>(dropped)); }, first_citer,
                       "dropped " + good[dropped].id + ": its first citer fails");
  }
  expect_rejected_at(good, [](auto& f) { f.erase(std::find_if(f.begin(), f.end(), [](const Fact& x) { return x.id == "verdict[2]"; })); },
                     "(end of log)", "a dropped verdict");
  expect_rejected_at(good, [](auto& f) { fact(f, "Y[1,1]").cites.push_back("P[2]"); }, "Y[1,1]", "a citation to a later fact");
  expect_rejected_at(good, [](auto& f) { fact(f, "Y[1,1]").cites.push_back("nowhere"); }, "Y[1,1]", "a citation to a missing fact");
  expect_rejected_at(good, [](auto& f) { f[0].data["R"][2] = "19"; }, "lambda_min", "a changed R_2");
  expect_rejected_at(good, [](auto& f) { f[0].data["mu_max"][0] = "1/13"; }, "mu1", "a changed mu_1^max");
  expect_rejected_at(good, [](auto& f) { f[0].data["saturations"][1][1]["coefficients"][0] = "-5"; }, "sigma2",
                     "a changed saturation coefficient");
  expect_rejected_at(good, [](auto& f) {
    auto& iv = fact(f, "lambda_min").data["isolating_interval"];
    iv[0] = plus_one(iv[0]);
    iv[1] = plus_one(iv[1]);
  }, "lambda_min", "lambda_min moved outside its root");
  expect_rejected_at(good, [](auto& f) { fact(f, "lambda_min").data["binding_order"] = 1; }, "lambda_min", "a wrong binding order");
  expect_rejected_at(good, [](auto& f) { fact(f, "lambda_min").data["upper"] = "17"; }, "lambda_min", "an upper lambda below lambda_min");
  expect_rejected_at(good, [](auto& f) { fact(f, "verdict[2]").data["holds"] = true; }, "verdict[2]", "a flipped verdict");
  expect_rejected_at(good, [](auto& f) { f.push_back(f[5]); }, good[5].id, "a duplicated id");
  expect_rejected_at(good, [](auto& f) { fact(f, "Delta").rule = "chain.guess"; }, "Delta", "an unknown rule");
}

// Theorem 2's hypothesis (A, b) controllable, decided at full rank n exactly: the oscillator's
// log with A = 0 (skew-symmetric, Kalman rank 1 = n - 1) is refused at its controllability fact.
TEST(Checker, AKalmanRankOfNMinusOneIsRefusedAtTheControllabilityFact) {
  expect_rejected_at(honest_skew_log("harmonic_oscillator"), [](auto& f) {
    f[0].data["A"] = json::array({json::array({"0", "0"}), json::array({"0", "0"})});
    fact(f, "controllability").data["rank"] = 1;  // the true rank: only rank < n is wrong
  }, "controllability", "A = 0 with b = e_2", "rank 1 < n");
}

// An LTI reduction's critical factor must have every root on the imaginary axis: the stable
// mode s + 2 moved from the stable factor into it (chi still their product, the stable factor
// the constant 1, Hurwitz) is refused at the reduction, for that reason.
TEST(Checker, ACriticalFactorWithARootOffTheImaginaryAxisIsRefusedAtTheReduction) {
  const std::vector<Fact> good = lti_proof_log(lti_certificate(parse_lti_problem(load_example("lti_oscillator_stable_mode")))).facts();
  ASSERT_TRUE(check::check_log(good).ok) << describe(check::check_log(good));
  std::vector<Fact> probe = good;
  ASSERT_EQ(fact(probe, "lti_reduction").data["critical"], json::array({"9", "0", "1"}));
  ASSERT_EQ(fact(probe, "lti_reduction").data["stable"], json::array({"2", "1"}));
  expect_rejected_at(good, [](auto& f) {
    json& d = fact(f, "lti_reduction").data;
    d["critical"] = json::array({"18", "9", "2", "1"});  // (s^2 + 9) (s + 2)
    d["stable"] = json::array({"1"});
  }, "lti_reduction", "the stable mode moved into the critical factor", "off the imaginary axis");
}

// Two skew orders with one threshold: R_1 = M_1(t), R_2 = M_2(t) and a large R_0 put orders 1
// and 2's thresholds both at beta = t; beta_max names the first, and the second claimed is
// rejected.
TEST(Checker, SkewOrdersWithEqualThresholdsBindAtTheFirstAndTheSecondIsRejected) {
  SkewProblem pr = parse_skew_problem(load_example("skew_two_frequencies"));
  pr.beta.reset();
  ASSERT_EQ(pr.p, 2);
  const Rational t(1, 4);
  const SkewCertificate c = skew_certificate(pr);
  pr.R = {Rational(1000), c.M[0](t), c.M[1](t)};
  const std::vector<Fact> honest = skew_log(pr);
  ASSERT_TRUE(check::check_log(honest).ok) << describe(check::check_log(honest));
  std::vector<Fact> probe = honest;
  const json& bm = fact(probe, "beta_max").data;
  ASSERT_EQ(bm["binding_order"], 1);
  ASSERT_LE(parse_rational(bm["lower"]), t);
  expect_rejected_at(honest, [](auto& f) {
    json& d = fact(f, "beta_max").data;
    const json& second = fact(f, "beta_root[2]").data;
    d["binding_order"] = 2;
    d["polynomial"] = second["polynomial"];
    d["isolating_interval"] = second["isolating_interval"];
  }, "beta_max", "the second of two tied orders claimed to bind");
}

// A verdict at a beta where M_1(beta) = R_1 exactly holds (the bound is <= R_1): the log says
// so and passes, and the flipped verdict is rejected at its fact.
TEST(Checker, ASkewVerdictWithTheBoundExactlyAtRHoldsAndItsFlipIsRejected) {
  SkewProblem pr = parse_skew_problem(load_example("harmonic_oscillator"));
  pr.beta = Rational(2, 5);
  const SkewCertificate c = skew_certificate(pr);
  pr.R[1] = c.M[0](*pr.beta);
  const std::vector<Fact> honest = skew_log(pr);
  ASSERT_TRUE(check::check_log(honest).ok) << describe(check::check_log(honest));
  std::vector<Fact> probe = honest;
  ASSERT_EQ(parse_rational(fact(probe, "verdict[1]").data["value"]), pr.R[1]);
  ASSERT_TRUE(fact(probe, "verdict[1]").data["holds"].get<bool>());
  expect_rejected_at(honest, [](auto& f) { fact(f, "verdict[1]").data["holds"] = false; }, "verdict[1]", "a tie called a failure");
}

TEST(Checker, RejectsATamperedSkewLogAtTheTamperedFact) {
  const std::vector<Fact> good = honest_skew_log("skew_two_frequencies");
  expect_rejected_at(good, [](auto& f) {
    auto& c = fact(f, "M[2]").data["beta_coefficients"];
    c[1] = exact_string(parse_rational(c[1]) / 2);
  }, "M[2]", "a halved coefficient of M_2");
  expect_rejected_at(good, [](auto& f) {
    auto& t = fact(f, "M[1]").data["per_beta_power"][0]["terms"][0];
    t["sup_upper"] = exact_string(parse_rational(t["sup_upper"]) / 2);
  }, "M[1]", "a monomial sup below the truth");
  expect_rejected_at(good, [](auto& f) {
    auto& terms = fact(f, "U[1]").data["terms"];
    terms[0]["beta_coefficients"][1] = plus_one(terms[0]["beta_coefficients"][1]);
  }, "U[1]", "a changed term of U'");
  expect_rejected_at(good, [](auto& f) { fact(f, "hemisphere_field").data["q"] = 2; }, "hemisphere_field", "a wrong q");
  expect_rejected_at(good, [](auto& f) { f[0].data["A"][0][1] = "3"; }, "skew_symmetry", "A no longer skew-symmetric");
  expect_rejected_at(good, [](auto& f) {
    int b = fact(f, "beta_max").data["binding_order"];
    fact(f, "beta_max").data["binding_order"] = b == 0 ? 1 : 0;
  }, "beta_max", "a wrong binding order");
  expect_rejected_at(good, [](auto& f) { fact(f, "beta_max").data["lower"] = "1"; }, "beta_max", "a beta above beta_max");
  expect_rejected_at(good, [](auto& f) { fact(f, "amplitude").data["c0_upper"] = "1/1000"; }, "amplitude", "c0 rounded down");
  expect_rejected_at(good, [](auto& f) { fact(f, "verdict[1]").data["holds"] = false; }, "verdict[1]", "a flipped verdict");
}

TEST(Checker, SkewBindingOrderIsDecidedExactlyWhenTheAmplitudeRootIsAHairBelowOrderOne) {
  // R_0 chosen so that the amplitude's root c0 beta = R_0 sits just above order 1's root
  // (0.3865587001031003...): comparing rounded roots picked the wrong order.
  SkewProblem pr = paper_harmonic_oscillator();
  pr.R[0] = parse_rational("0.386558700103100390");
  SkewCertificate c = skew_certificate(pr);
  ASSERT_TRUE(c.order_roots[1].has_value());
  const RealRoot& r1 = *c.order_roots[1];
  // Order 1 binds, and the exact beta_max interval is order 1's.
  EXPECT_EQ(c.beta_max.binding_order, 1);
  EXPECT_EQ(c.beta_max.exact.lo, r1.lo);
  EXPECT_LE(c.beta_max.lower, r1.lo);
  EXPECT_LE(c.M[0](c.beta_max.lower), pr.R[1]);
  check::CheckResult r = check::check_log(skew_proof_log(c).facts());
  EXPECT_TRUE(r.ok) << describe(r);
}

// What the text output says is one line per log, whatever the logs' names: a name holding a
// newline and a fake verdict is printed escaped, on its log's line. And exit 1 means a fact
// fails: an output that cannot be written is exit 2, for both programs.
TEST(CheckCommand, AFileNameCannotAddAVerdictLineAndAnUnwritableOutputIsNotAFailedFact) {
  using pbound::testing::run_command;
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / ("pbound_names_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string golden = pbound::testing::source_path("tests/data/golden/accepted/skew_oscillator.jsonl");
  const fs::path odd = dir / "a.jsonl\nb.jsonl: OK: 1 facts re-derived, verdicts confirmed (fake)";
  fs::copy_file(golden, odd, fs::copy_options::overwrite_existing);
  for (const std::string& program : {std::string(PBOUND_CHECK_BINARY), std::string(PBOUND_BINARY) + " check"}) {
    const auto r = run_command("cd '" + dir.string() + "' && " + program + " --threads 1 a.jsonl*");
    EXPECT_EQ(r.exit_code, 0) << program << ": " << r.out;
    EXPECT_EQ(pbound::testing::line_count(r.out), 1) << program << ": " << r.out;
    EXPECT_NE(r.out.find("a.jsonl\\nb.jsonl"), std::string::npos) << program << ": " << r.out;
    const auto full = run_command(program + " --threads 1 " + golden + " > /dev/full 2>&1");
    EXPECT_EQ(full.exit_code, 2) << program << " > /dev/full";
  }
  fs::remove_all(dir);
}

TEST(CheckCommand, ExitCodesSayOkFailedOrUnreadable) {
  using pbound::testing::run_pbound;
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/pbound_check_good.jsonl", bad = dir + "/pbound_check_bad.jsonl";
  auto c = run_pbound("certify " + pbound::testing::source_path("examples/triple_integrator.json") + " --proof-log " + good, 60);
  ASSERT_EQ(c.exit_code, 0) << c.out;
  auto ok = run_pbound("check " + good, 60);
  EXPECT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_NE(ok.out.find("OK"), std::string::npos) << ok.out;
  // Flip the order-2 verdict in the file.
  std::ifstream in(good);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  auto pos = s.find("\"holds\":false");
  ASSERT_NE(pos, std::string::npos);
  s.replace(pos, 13, "\"holds\":true ");
  std::ofstream(bad) << s;
  auto failed = run_pbound("check " + bad + " --json", 60);
  EXPECT_EQ(failed.exit_code, 1) << failed.out;
  json j = json::parse(failed.out);
  EXPECT_EQ(j["status"], "FAILED");
  EXPECT_EQ(j["failure"]["id"], "verdict[2]");
  std::ofstream(bad) << "{not json\n";
  auto unreadable = run_pbound("check " + bad, 60);
  EXPECT_EQ(unreadable.exit_code, 2) << unreadable.out;
  EXPECT_EQ(pbound::testing::line_count(unreadable.out), 1) << unreadable.out;
}

}  // namespace

namespace {
// For a chain and for an LTI plant (whose logs start with its reduction): two shards combine;
// a shard given twice, a shard without its other half, or a shard beside a recursion log does
// not (exit 1).
// The summary line names the gain its verdicts are at: exactly (= the --json value), or marked
// approximate with "~" (a rounded gain could be one where an order fails).
TEST(CheckCommand, TheSummaryGivesTheGainOfItsVerdictsExactlyOrMarkedApproximate) {
  using pbound::testing::run_pbound;
  std::vector<std::string> logs;
  for (const std::string example : {"triple_integrator", "lti_oscillator_stable_mode", "skew_two_frequencies", "hermite_chain"}) {
    logs.push_back(::testing::TempDir() + "/pbound_summary_" + example + "_" + std::to_string(::getpid()) + ".jsonl");
    ASSERT_EQ(run_pbound("certify " + pbound::testing::source_path("examples/" + example + ".json") + " --proof-log " + logs.back(), 120).exit_code, 0);
  }
  // Tight logs too: their bounds hold at the spec's lambda or beta, which the summary names.
  logs.push_back(pbound::testing::shared_proof_log(
      "tight_triple_integrator_coarse", pbound::testing::source_path("examples/triple_integrator.json") + " --tight --gap 0.5 --max-boxes 600"));
  logs.push_back(::testing::TempDir() + "/pbound_summary_tight_oscillator_" + std::to_string(::getpid()) + ".jsonl");
  ASSERT_EQ(run_pbound("certify " + pbound::testing::source_path("examples/harmonic_oscillator.json") + " --tight --gap 0.3 --proof-log " + logs.back(), 120)
                .exit_code, 0);
  for (const std::string& log : logs) {
    const auto text = run_pbound("check " + log, 60), js = run_pbound("check " + log + " --json", 60);
    ASSERT_EQ(text.exit_code, 0) << text.out;
    const json claims = json::parse(js.out)["claims"];
    const std::string name = claims.contains("lambda") ? "lambda" : "beta";
    ASSERT_TRUE(claims.contains(name)) << js.out;
    const std::size_t at = text.out.find("at " + name + " ");
    ASSERT_NE(at, std::string::npos) << text.out;
    const std::string rest = text.out.substr(at + name.size() + 4);
    const std::string shown = rest.substr(2, rest.find_first_of(";):") - 2);
    // Exact ("=") when the claimed gain's text is short (at most 24 characters), else "~" and
    // its 15 significant digits, nearest.
    const std::string claimed = claims[name].get<std::string>();
    const Rational gain = parse_rational(claimed);
    EXPECT_EQ(rest[0], claimed.size() <= 24 ? '=' : '~') << claimed << ": " << text.out;
    if (rest[0] == '=') EXPECT_EQ(parse_rational(shown), gain) << text.out;
    else EXPECT_LE(abs_q(Rational(parse_rational(shown) - gain)), abs_q(gain) * Rational(1, Integer("100000000000000"))) << claimed << ": " << text.out;
    if (claims.contains("orders")) {  // a tight log: the gain is its spec's
      for (const auto& f : pbound::testing::read_log_file(log)) {
        if (f.rule == "tight.spec" || f.rule == "tight.skew.spec") {
          EXPECT_EQ(claims[name], f.data.at(name)) << log;
        }
      }
    }
  }
}

// Whole-domain tight logs are certificates on their own: given together, even of different
// problems, each is checked and none is combined with another.
TEST(CheckCommand, WholeDomainTightLogsOfDifferentProblemsAreCheckedOneByOne) {
  using pbound::testing::run_pbound;
  const std::string chain = pbound::testing::shared_proof_log(
      "tight_triple_integrator_coarse", pbound::testing::source_path("examples/triple_integrator.json") + " --tight --gap 0.5 --max-boxes 600");
  const std::string skew = ::testing::TempDir() + "/pbound_whole_skew_" + std::to_string(::getpid()) + ".jsonl";
  ASSERT_EQ(run_pbound("certify " + pbound::testing::source_path("examples/harmonic_oscillator.json") + " --tight --gap 0.3 --proof-log " + skew, 120)
                .exit_code, 0);
  auto both = run_pbound("check " + chain + " " + skew + " --json", 120);
  ASSERT_EQ(both.exit_code, 0) << both.out;
  json j = json::parse(both.out);
  EXPECT_FALSE(j.contains("combined")) << both.out;
}

TEST(CheckCommand, TightShardsThatTileTheDomainCombineAndARepeatedMissingOrForeignShardIsRefused) {
  using pbound::testing::run_pbound;
  const std::string dir = ::testing::TempDir();
  for (const std::string example : {"triple_integrator", "lti_cart_motor"}) {
    SCOPED_TRACE(example);
    const std::string spec = pbound::testing::source_path("examples/" + example + ".json") + (example == "triple_integrator" ? " --lambda 3" : "");
    std::string parts[2];
    for (int k = 1; k <= 2; ++k) {
      parts[k - 1] = dir + "/pbound_shard_" + example + std::to_string(k) + ".jsonl";
      auto c = run_pbound("certify " + spec + " --tight --gap 0.05 --shard " + std::to_string(k) + "/2 --proof-log " + parts[k - 1], 120);
      ASSERT_EQ(c.exit_code, 0) << c.out;
    }
    const std::string recursion = dir + "/pbound_recursion_" + example + ".jsonl";
    ASSERT_EQ(run_pbound("certify " + spec + " --proof-log " + recursion, 120).exit_code, 0);
    auto both = run_pbound("check " + parts[0] + " " + parts[1] + " --json", 120);
    ASSERT_EQ(both.exit_code, 0) << both.out;
    json j = json::parse(both.out);
    ASSERT_EQ(j["combined"].size(), 2u) << both.out;
    for (const auto& b : j["combined"]) {
      EXPECT_EQ(b["status"], "CERTIFIED") << both.out;
      EXPECT_LE(parse_rational(b["lower"]), parse_rational(b["upper"]));
    }
    for (const std::string& refused : {parts[0] + " " + parts[0], parts[1] + " " + recursion})
      pbound::testing::expect_each_log_ok_and_no_combination(refused);
  }
}
}  // namespace

namespace {
TEST(CheckerSturm, DistinctRootCountsSquareFreePartsAndSignsAgreeWithKnownFactorizations) {
  using pbound::testing::q;
  const QPoly x = QPoly::monomial(q(1), 1);
  auto lin = [&](Rational r) { return x - QPoly::constant(r); };
  // (x - 1)^2 (x + 2)^3 (x - 3): distinct roots 1, -2, 3; its square-free part has them once.
  QPoly p = lin(q(1)) * lin(q(1)) * lin(q(-2)) * lin(q(-2)) * lin(q(-2)) * lin(q(3));
  EXPECT_EQ(check::roots_in_open(p, std::nullopt, std::nullopt), 3);
  EXPECT_EQ(check::roots_in_open(p, q(0), q(2)), 1);
  EXPECT_EQ(check::square_free_part(p), lin(q(1)) * lin(q(-2)) * lin(q(3)));
  // (x - 1)^2 touches 0 without crossing; (x - 1)^3 crosses.
  QPoly touch = lin(q(1)) * lin(q(1)), cross = touch * lin(q(1));
  EXPECT_TRUE(check::nonnegative_on(touch, q(0), q(2)));
  EXPECT_FALSE(check::nonnegative_on(cross, q(0), q(2)));
  EXPECT_TRUE(check::nonnegative_on(cross, q(1), std::nullopt));
  EXPECT_FALSE(check::positive_on_half_open(touch, q(0), q(2)));
}

// The checker's sign decisions against an exact ground truth: random products of linear factors
// with rational roots (multiplicities 1 to 3), a sign, and sometimes x^2 + 1, on random intervals
// whose ends often sit on roots. On [a, b] the sign of Q is constant between consecutive roots,
// so Q's values at a, b, the roots inside and the midpoints between them decide both questions.
TEST(CheckerSturm, SignDecisionsAgreeWithTheSignsAtRootsEndsAndMidpointsOfKnownFactorizations) {
  using pbound::testing::q;
  const QPoly x = QPoly::monomial(q(1), 1);
  std::mt19937 rng(23);
  auto grid = [&] { return q(static_cast<long>(rng() % 13) - 6, 2); };  // -3, -5/2, ..., 3
  int crossing = 0, decided_false = 0, isolating = 0, several = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    QPoly Q = QPoly::constant(rng() % 2 ? q(1) : q(-3, 2));
    std::vector<Rational> roots;
    std::string text = exact_string(Q(q(0)));
    for (int k = static_cast<int>(rng() % 4); k > 0; --k) {
      const Rational r = grid();
      const int mult = 1 + static_cast<int>(rng() % 3);
      for (int m = 0; m < mult; ++m) Q = Q * (x - QPoly::constant(r));
      roots.push_back(r);
      crossing += mult % 2;
      text += " (x - " + exact_string(r) + ")^" + std::to_string(mult);
    }
    if (rng() % 4 == 0) {
      Q = Q * (x * x + QPoly::constant(q(1)));
      text += " (x^2 + 1)";
    }
    Rational a = grid(), b = grid();
    if (b < a) std::swap(a, b);
    if (a == b) b = a + q(1, 3);
    // The points that decide: a, b, the roots strictly inside, and the midpoints between them.
    std::vector<Rational> pts = {a, b};
    for (const Rational& r : roots)
      if (a < r && r < b) pts.push_back(r);
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    const std::size_t ends = pts.size();
    for (std::size_t i = 0; i + 1 < ends; ++i) pts.push_back((pts[i] + pts[i + 1]) / 2);
    bool nonnegative = true, positive = Q(b) > 0;
    for (const Rational& t : pts) {
      nonnegative = nonnegative && Q(t) >= 0;
      if (t > a) positive = positive && Q(t) > 0;
    }
    const std::string what = "Q = " + text + " on [" + exact_string(a) + ", " + exact_string(b) + "]";
    std::vector<Rational> distinct = roots;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    int in_open = 0, in_closed = 0;
    for (const Rational& r : distinct) {
      in_open += a < r && r < b;
      in_closed += a <= r && r <= b;
    }
    if (Q.degree() > 0) EXPECT_EQ(check::roots_in_open(Q, a, b), in_open) << what;
    EXPECT_EQ(check::isolates_one_root(check::Algebraic{Q, a, b}), in_closed == 1) << what;
    isolating += in_closed == 1;
    several += in_closed >= 2;
    EXPECT_EQ(check::nonnegative_on(Q, a, b), nonnegative) << what;
    EXPECT_EQ(check::positive_on_half_open(Q, a, b), positive) << what << " (half open at a)";
    decided_false += !nonnegative + !positive;
  }
  EXPECT_GT(crossing, 1000);
  EXPECT_GT(decided_false, 1000);
  EXPECT_GT(isolating, 300);
  EXPECT_GT(several, 100);
}

// The range bound of a polynomial on [a, b], 0 <= a <= b: it holds Q at a, b and random
// rationals between (exact evaluation), is exact (the values at the ends) when every
// coefficient has one sign, and is the point Q(a) when a = b.
TEST(CheckerSturm, TheRangeOnANonnegativeIntervalHoldsQEverywhereAndIsExactForOneSignedCoefficients) {
  using pbound::testing::q;
  std::mt19937 rng(29);
  auto small = [&] { return q(static_cast<long>(rng() % 41) - 20, 1 + static_cast<long>(rng() % 7)); };
  int one_signed = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int kind = static_cast<int>(rng() % 3);  // mixed signs, all >= 0, all <= 0
    std::vector<Rational> c(1 + rng() % 7);
    for (auto& ck : c) {
      ck = small();
      if (kind == 1) ck = abs_q(ck);
      if (kind == 2) ck = -abs_q(ck);
    }
    const QPoly Q(c);
    Rational a = abs_q(small()) / 4, b = abs_q(small()) / 4;
    if (b < a) std::swap(a, b);
    if (trial % 10 == 0) b = a;
    const auto [lo, hi] = check::range_on_nonnegative(Q, a, b);
    std::string what = "Q(t) =";
    for (std::size_t k = 0; k < c.size(); ++k) what += " + (" + exact_string(c[k]) + ") t^" + std::to_string(k);
    what += " on [" + exact_string(a) + ", " + exact_string(b) + "]: [" + exact_string(lo) + ", " + exact_string(hi) + "]";
    std::vector<Rational> pts = {a, b};
    for (int k = 0; k < 8; ++k) pts.push_back(a + (b - a) * q(static_cast<long>(rng() % 1001), 1000));
    for (const Rational& t : pts) {
      EXPECT_LE(lo, Q(t)) << what << ", t = " << t;
      EXPECT_GE(hi, Q(t)) << what << ", t = " << t;
    }
    if (a == b) {
      EXPECT_EQ(lo, Q(a)) << what;
      EXPECT_EQ(hi, Q(a)) << what;
    }
    if (kind != 0) {
      ++one_signed;
      EXPECT_EQ(lo, kind == 1 ? Q(a) : Q(b)) << what;
      EXPECT_EQ(hi, kind == 1 ? Q(b) : Q(a)) << what;
    }
  }
  EXPECT_GT(one_signed, 1500);
}

// Theorem 1's hypotheses, each at its boundary: the value itself is refused for a strict
// inequality (accepted for lambda >= 1) and the rational just inside is accepted, with the
// other parameters valid. Tuples (sigma_max, L, S, alpha) = (1, 1, 2, 1): L_{mu_i} = mu_i^max.
// The recursion's own check of mu_1^max < L_{mu_2}/2 (chain.mu_params), at the boundary: the
// spec and the mu1 fact restated with mu_1^max = L_{mu_2}/2 (L_mu1 and S_mu1 rescaled with it)
// are refused at mu1 for that reason; just inside, mu1 passes and the log fails further on.
TEST(Checker, TheRecursionRefusesMuOneAtHalfOfLMuTwoAndPassesItJustInside) {
  const std::vector<Fact> good = chain_log(paper_triple_integrator());
  std::vector<Fact> probe = good;
  const Rational L2 = parse_rational(fact(probe, "mu2").data["L"].get<std::string>());
  const json& m1 = fact(probe, "mu1").data;
  const Rational mu = parse_rational(m1["mu_max"].get<std::string>()), L = parse_rational(m1["L"].get<std::string>()),
                 S = parse_rational(m1["S"].get<std::string>());
  ASSERT_LT(mu, L2 / 2);
  auto with_mu1 = [&](const Rational& m) {
    return [=](std::vector<Fact>& f) {
      f[0].data["mu_max"][0] = exact_string(m);
      json& d = fact(f, "mu1").data;
      d["mu_max"] = exact_string(m);
      d["L"] = exact_string(Rational(L * m / mu));
      d["S"] = exact_string(Rational(S * m / mu));
    };
  };
  expect_rejected_at(good, with_mu1(L2 / 2), "mu1", "mu_1^max = L_mu2 / 2", "mu_i^max must be < L_{mu_{i+1}}/2");
  std::vector<Fact> inside = good;
  with_mu1(L2 / 2 - Rational(1, Integer("1000000000000")))(inside);
  pbound::testing::restate(inside);
  const check::CheckResult r = check::check_log(inside);
  ASSERT_FALSE(r.ok);  // the facts built on the old mu_1 no longer hold
  EXPECT_NE(r.failure->id, "mu1") << describe(r);
  EXPECT_GT(r.failure->index, 1 + static_cast<std::size_t>(std::find_if(inside.begin(), inside.end(), [](const Fact& x) { return x.id == "mu1"; }) - inside.begin()))
      << describe(r);
}

TEST(CheckerGains, EachHypothesisOfTheoremOneHoldsExactlyUpToItsBoundary) {
  using pbound::testing::q;
  check::SaturationTuple t;
  t.sigma_max = q(1), t.L = q(1), t.S = q(2), t.alpha = q(1);
  const std::vector<check::SaturationTuple> sigma(3, t);
  const Rational eps = Rational(1, Integer("1000000000000"));
  auto refusal = [&](std::vector<Rational> mu, Rational R0, Rational lambda) -> std::string {
    try {
      check::theorem1_gains(sigma, mu, R0, lambda);
      return "";
    } catch (const check::Mismatch& e) {
      return e.what();
    }
  };
  // mu_2^max < 1/2; mu_1^max < L_{mu_2} / 2 = mu_2^max / 2; lambda >= 1; R_0 > 0; mu > 0.
  const Rational mu2 = q(2, 5);
  EXPECT_EQ(refusal({mu2 / 2 - eps, mu2}, q(1), q(1)), "");
  EXPECT_EQ(refusal({q(1, 10), q(1, 2) - eps}, q(1), q(7, 2)), "");
  EXPECT_NE(refusal({q(1, 10), q(1, 2)}, q(1), q(7, 2)).find("mu_{n-1}^max must be < 1/2"), std::string::npos);
  EXPECT_NE(refusal({mu2 / 2, mu2}, q(1), q(7, 2)).find("mu_i^max must be < L_{mu_{i+1}}/2"), std::string::npos);
  EXPECT_NE(refusal({q(0), mu2}, q(1), q(7, 2)).find("mu_max must be positive"), std::string::npos);
  EXPECT_NE(refusal({q(1, 10), mu2}, q(1), q(1) - eps).find("lambda must be >= 1"), std::string::npos);
  EXPECT_NE(refusal({q(1, 10), mu2}, q(0), q(7, 2)).find("R_0 must be positive"), std::string::npos);
}

// decide_membership rejects each defect alone: a hermite transition of order p - 1 is C^(p-1)
// but not C^p at its ends, and adding c ((r - L)(r - S))^k (k >= p + 1, even) to a C^p
// transition keeps every derivative 0..p at both breakpoints while it lifts the middle above
// sigma_max (c > 0) or pushes it below 0 (c < 0).
TEST(CheckerSaturation, MembershipFailsForEachDefectAloneAndHoldsWithoutIt) {
  using pbound::testing::q;
  auto pieces_of = [](const Saturation& sat) {
    std::vector<check::SaturationPieceQ> out;
    for (const auto& pc : sat.pieces()) out.push_back({pc.from, pc.to ? check::Bound(*pc.to) : check::Bound(), pc.poly});
    return out;
  };
  auto failure = [](const std::vector<check::SaturationPieceQ>& P, int p) -> std::string {
    try {
      check::decide_membership(P, p);
      return "";
    } catch (const check::Mismatch& e) {
      return e.what();
    }
  };
  const QPoly x = QPoly::monomial(q(1), 1);
  for (int p = 1; p <= 4; ++p) {
    const Rational sigma_max = q(3, 2), L = q(1), S = q(2);
    const auto good = pieces_of(hermite_saturation(p, sigma_max, L, S, q(1), "s"));
    EXPECT_EQ(failure(good, p), "") << "p = " << p;
    const auto rough = pieces_of(hermite_saturation(p - 1, sigma_max, L, S, q(1), "s"));
    EXPECT_NE(failure(rough, p).find("is not C^p at r = "), std::string::npos) << "p = " << p << ": " << failure(rough, p);
    EXPECT_NE(failure(rough, p).find("(order " + std::to_string(p) + ")"), std::string::npos) << "p = " << p << ": " << failure(rough, p);
    // ((r - L)(r - S))^k, k >= p + 1 even: positive inside (L, S), zero to order p at both ends.
    QPoly bump = QPoly::constant(q(1));
    for (int k = 0; k < p + 1 + (p + 1) % 2; ++k) bump = bump * (x - QPoly::constant(L)) * (x - QPoly::constant(S));
    ASSERT_EQ(good.size(), 3u);
    for (const auto& [c, why] : {std::pair<Rational, std::string>{q(1000000), "sigma exceeds sigma_max on a transition piece"},
                                 {q(-1000000), "sigma is not positive on a transition piece"}}) {
      auto bad = good;
      bad[1].poly = bad[1].poly + bump * QPoly::constant(c);
      EXPECT_EQ(failure(bad, p), why) << "p = " << p << ", c = " << c;
    }
  }
}
}  // namespace

namespace {
using pbound::testing::q;

// A random polynomial with nonnegative coefficients, P(0) = 0 and P != 0 (a bound polynomial's shape).
QPoly random_bound_polynomial(std::mt19937& rng) {
  std::uniform_int_distribution<int> degree(1, 5), num(0, 40), den(1, 9);
  std::vector<Rational> c(static_cast<std::size_t>(degree(rng)) + 1, Rational(0));
  for (std::size_t k = 1; k < c.size(); ++k) c[k] = q(num(rng), den(rng));
  c.back() += 1;
  return QPoly(c);
}

// The positive threshold t with P(1/t) = R, isolated by the producer's root isolation (CGAL),
// refined to `bits`.
RealRoot threshold_by_isolation(const QPoly& P, const Rational& R, int bits) {
  std::vector<RealRoot> positive;
  for (const RealRoot& r : isolate_all_roots(check::in_lambda(P, R), bits))
    if (r.lo > 0) positive.push_back(r);
  if (positive.size() != 1) throw std::runtime_error("not one positive threshold");
  return positive[0];
}

std::string show(const QPoly& P, const Rational& R) { return "P = " + P.to_string() + ", R = " + exact_string(R); }

TEST(CheckerThresholds, CompareThresholdsIsTheExactOrderOfTheRootsRationalIrrationalAndTied) {
  std::mt19937 rng(41);
  std::uniform_int_distribution<int> small(1, 60);
  int ties = 0, rational = 0, distinct = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const QPoly Pb = random_bound_polynomial(rng);
    QPoly Pj;
    Rational Rb, Rj, lo, hi;
    int expected = 0;
    switch (trial % 3) {
      case 0: {  // rational thresholds, equal on every fifth trial; t_b's interval around it or a point
        const Rational tb = q(small(rng), small(rng)), tj = trial % 5 == 0 ? tb : q(small(rng), small(rng));
        Pj = random_bound_polynomial(rng);
        Rb = Pb(1 / tb), Rj = Pj(1 / tj);
        lo = trial % 2 ? tb : tb / 2, hi = trial % 2 ? tb : tb + q(small(rng), 7);
        expected = tj < tb ? -1 : tj > tb ? 1 : 0;
        ++rational;
        break;
      }
      case 1: {  // equal irrational thresholds: P_j = P_b^2 / c with R_j = R_b^2 / c
        Rb = q(small(rng), small(rng));
        const Rational c = q(small(rng), 3);
        Pj = Pb * Pb * (1 / c), Rj = Rb * Rb / c;
        const RealRoot tb = threshold_by_isolation(Pb, Rb, 20);
        lo = tb.lo, hi = tb.hi;
        expected = 0;
        ++ties;
        break;
      }
      default: {  // thresholds of unrelated polynomials, ordered by refined isolation
        Pj = random_bound_polynomial(rng);
        Rb = q(small(rng), small(rng)), Rj = q(small(rng), small(rng));
        RealRoot tb = threshold_by_isolation(Pb, Rb, 200), tj = threshold_by_isolation(Pj, Rj, 200);
        if (tb.hi >= tj.lo && tj.hi >= tb.lo) continue;  // not separated at 200 bits: no ground truth
        expected = tj.hi < tb.lo ? -1 : 1;
        const RealRoot coarse = threshold_by_isolation(Pb, Rb, 8);
        lo = coarse.lo, hi = coarse.hi;
        ++distinct;
      }
    }
    ASSERT_GT(lo, 0) << show(Pb, Rb);
    EXPECT_EQ(check::compare_thresholds(Pj, Rj, Pb, Rb, lo, hi), expected)
        << "j: " << show(Pj, Rj) << "; b: " << show(Pb, Rb) << "; t_b in [" << exact_string(lo) << ", " << exact_string(hi) << "]";
  }
  EXPECT_GE(rational, 90);
  EXPECT_GE(ties, 90);
  EXPECT_GE(distinct, 80);
}

// A binding order whose root lies within the stated 10^-12 of the claimed lambda but below
// another order's threshold: every other check of the fact passes, only the comparison of
// thresholds can reject it.
TEST(Checker, ABindingOrderBelowAnotherOrdersThresholdIsRejectedEvenWithinTheStatedPrecision) {
  ChainProblem pr = paper_triple_integrator();
  pr.lambda = std::nullopt;
  pr.R[1] = q(1, 10);       // order 1 binds
  pr.R[2] = q(1000000000);  // order 2 far from binding
  ChainCertificate c1 = chain_certificate(pr);
  ASSERT_EQ(c1.lambda_min.binding_order, 1);
  ASSERT_LT(c1.lambda_min.exact.hi, c1.lambda_min.upper);
  // Order 2's threshold strictly between order 1's root and c1's stated upper lambda.
  const Rational lambda2 = (c1.lambda_min.exact.hi + c1.lambda_min.upper) / 2;
  pr.R[2] = c1.bounds.P[1](1 / lambda2);
  std::vector<Fact> honest = chain_log(pr);
  ASSERT_TRUE(check::check_log(honest).ok) << describe(check::check_log(honest));
  ASSERT_EQ(fact(honest, "lambda_min").data["binding_order"], 2);
  std::vector<Fact> order_one_log = chain_proof_log(c1).facts();
  expect_rejected_at(honest, [&](auto& f) { fact(f, "lambda_min").data = fact(order_one_log, "lambda_min").data; }, "lambda_min",
                     "order 1 claimed to bind below order 2's threshold");
  std::vector<Fact> forged = honest;
  fact(forged, "lambda_min").data = fact(order_one_log, "lambda_min").data;
  pbound::testing::restate(forged);
  check::CheckResult r = check::check_log(forged);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.failure->what.find("order 2 binds at a larger lambda"), std::string::npos) << describe(r);
}

// Two orders with the same rational threshold: the first binds, and a log naming the second is
// rejected; the honest one is accepted.
TEST(Checker, OrdersWithEqualThresholdsBindAtTheFirstAndTheSecondIsRejected) {
  ChainProblem pr = paper_triple_integrator();
  pr.lambda = std::nullopt;
  const Rational t = 20;
  ChainCertificate c0 = chain_certificate(pr);
  pr.R[1] = c0.bounds.P[0](1 / t), pr.R[2] = c0.bounds.P[1](1 / t);
  std::vector<Fact> honest = chain_log(pr);
  check::CheckResult ok = check::check_log(honest);
  ASSERT_TRUE(ok.ok) << describe(ok);
  json& lm = fact(honest, "lambda_min").data;
  ASSERT_EQ(lm["binding_order"], 1);
  ASSERT_EQ(parse_rational(lm["upper"]), t);
  expect_rejected_at(honest, [&](auto& f) {
    json& d = fact(f, "lambda_min").data;
    d["binding_order"] = 2;
    const QPoly order_two = check::in_lambda(c0.bounds.P[1], pr.R[2]);
    d["polynomial_in_lambda"] = json::array();
    for (const auto& c : order_two.coefficients()) d["polynomial_in_lambda"].push_back(exact_string(c));
  }, "lambda_min", "the second of two tied orders claimed to bind");
}
}  // namespace

namespace {
// lambda_min = 1 names no root: a polynomial or an interval carried beside it would be data no
// decision reads.
TEST(Checker, ALambdaMinOfOneCarryingARootIsRejectedNotCarriedUnread) {
  ChainProblem pr = paper_triple_integrator();
  pr.lambda = std::nullopt;
  pr.R[1] = q(100000), pr.R[2] = q(1000000);
  std::vector<Fact> honest = chain_log(pr);
  ASSERT_TRUE(check::check_log(honest).ok) << describe(check::check_log(honest));
  ASSERT_EQ(fact(honest, "lambda_min").data["is_one"], true);
  expect_rejected_at(honest, [](auto& f) { fact(f, "lambda_min").data["polynomial_in_lambda"] = json::array({"-1", "1"}); },
                     "lambda_min", "lambda_min = 1 with a polynomial");
  expect_rejected_at(honest, [](auto& f) { fact(f, "lambda_min").data["isolating_interval"] = json::array({"1", "1"}); },
                     "lambda_min", "lambda_min = 1 with an interval");
}
}  // namespace

