// Tight proof logs of lti plants reduced to a skew system in a rational diagonal metric D
// (docs/lti.md, Case 2; rules tight.skew.* with the spec's "metric"): honest logs of the rotated
// oscillator (D non-scalar) and of a tuned design pass `pbound check` and claim reduced_from lti;
// logs forged in one false fact, consistent in every field the format fixes (restate), are
// rejected at that fact; and D = 4 I agrees with the Euclidean system it stands for (v = 2 y,
// b -> 2 b): both logs pass and their claimed enclosures of the same sup meet.
#include <gtest/gtest.h>

#include <fstream>

#include "catalog/examples.h"
#include "certify/lti_certificate.h"
#include "proof/emit/lti_facts.h"
#include "check/checker.h"
#include "check/hemisphere_enclosure.h"
#include "exact/rational.h"
#include "input/spec.h"
#include "forge.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;
using nlohmann::json;

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/pbound_metric_log_" + std::to_string(::getpid()) + "_" + name;
}

// The rotated oscillator: D = (3, 3/4), alpha = 1/2 (q = 1).
const std::string& rotated_log_path() {
  static const std::string path =
      shared_proof_log("tight_skew_metric_rotated", source_path("examples/lti_oscillator_rotated.json") + " --tight --gap 0.05");
  return path;
}

// A design written by `tune` (the decay-rate objective, in the coordinate-free frame), then
// certified tightly with a log.
const std::string& tuned_log_path() {
  static const std::string path = [] {
    const std::string design = temp_path("design.json");
    RunResult t = run_pbound("tune " + source_path("examples/lti_oscillator_stable_mode_rotated.json") + " -o " + design, 300);
    EXPECT_EQ(t.exit_code, 0) << t.out;
    return shared_proof_log("tight_skew_metric_tuned", design + " --tight");
  }();
  return path;
}

const std::vector<Fact>& rotated_log() {
  static const std::vector<Fact> log = read_log_file(rotated_log_path());
  return log;
}

Fact& fact(std::vector<Fact>& log, const std::string& id) {
  for (auto& f : log)
    if (f.id == id) return f;
  throw std::logic_error("no fact " + id);
}

std::vector<Rational> rationals_in(const json& a) {
  std::vector<Rational> v;
  for (const auto& x : a) v.push_back(parse_rational(x));
  return v;
}
json as_json(const std::vector<Rational>& v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(exact_string(x));
  return a;
}

TEST(TightSkewMetricLog, HonestLogsInANonScalarMetricPassAndClaimTheReduction) {
  for (const std::string& p : {rotated_log_path(), tuned_log_path()}) {
    std::vector<Fact> log = read_log_file(p);
    ASSERT_GT(log.size(), 5u) << p;
    const Fact& red = fact(log, "lti_reduction");
    const Fact& spec = fact(log, "tight.skew.spec");
    // The metric is stated, it is the reduction's D, and it is not scalar (not I up to a factor).
    ASSERT_TRUE(spec.data.contains("metric")) << p;
    EXPECT_EQ(spec.data["metric"], red.data["D"]) << p;
    const std::vector<Rational> D = rationals_in(spec.data["metric"]);
    ASSERT_EQ(D.size(), 2u);
    EXPECT_NE(D[0], D[1]) << p;
    check::CheckResult c = check::check_log(log);
    ASSERT_TRUE(c.ok) << p << ": " << (c.failure ? c.failure->id + ": " + c.failure->what : "");
    EXPECT_EQ(c.claims["reduced_from"], "lti");
    RunResult r = run_pbound("check --json " + p, 120);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    json claims = json::parse(r.out)["claims"];
    EXPECT_EQ(claims["reduced_from"], "lti") << r.out;
    for (const auto& o : claims["orders"]) EXPECT_LE(parse_rational(o["lower"]), parse_rational(o["upper"]));
  }
  // The rotated oscillator's domain is wider than [-1, 1] in w_2 (D_2 = 3/4 < 1): leaves beyond
  // |w_2| = 1 lie off the Euclidean sphere but on the metric hemisphere, and are bounded.
  const std::vector<Fact>& log = rotated_log();
  const Fact& domain = log[nth_fact_index(log, "tight.skew.domain")];
  EXPECT_GT(parse_rational(domain.data["domain_hi"][1]), 1);
  EXPECT_GT(std::count_if(log.begin(), log.end(), claimed_empty), 0);
}

TEST(TightSkewMetricLog, AChangedMetricEntryIsRejectedAtTheSpec) {
  std::vector<Fact> log = rotated_log();
  Fact& spec = fact(log, "tight.skew.spec");
  spec.data["metric"][1] = exact_string(Rational(parse_rational(spec.data["metric"][1]) * 2));  // A is not skew in it
  auto [id, what] = rejection(log);
  EXPECT_EQ(id, "tight.skew.spec");
  EXPECT_NE(what.find("not skew-symmetric"), std::string::npos) << what;
}

// 2 D: A is skew in it too (the spec's own rule passes), but it is not the reduction's D. The
// Euclidean claim (no metric) is not the reduction's system either.
TEST(TightSkewMetricLog, AMetricThatIsNotTheReductionsDIsRejectedAtTheLink) {
  std::vector<Fact> log = rotated_log();
  Fact& spec = fact(log, "tight.skew.spec");
  spec.data["metric"] = as_json({parse_rational(spec.data["metric"][0]) * 2, parse_rational(spec.data["metric"][1]) * 2});
  auto [id, what] = rejection(log);
  EXPECT_EQ(id, "lti_link");
  EXPECT_NE(what.find("metric is not the reduction's D"), std::string::npos) << what;
  std::vector<Fact> log2 = rotated_log();
  fact(log2, "tight.skew.spec").data.erase("metric");
  auto [id2, what2] = rejection(log2);
  EXPECT_EQ(id2, "tight.skew.spec") << what2;  // F is skew in D, not in I
  EXPECT_NE(what2.find("not skew-symmetric"), std::string::npos) << what2;
}

// The log without its LTI prefix: every remaining fact is true of the metric feedback, but the
// spec's statement and the summary name the Euclidean one, so a metric comes only with the
// reduction that fixes it (the recursion's log of the same plant too).
TEST(TightSkewMetricLog, AMetricWithoutTheReductionThatFixesItIsRejectedAtTheSpec) {
  auto [id, what] = rejection(without_lti_prefix(rotated_log()));
  EXPECT_EQ(id, "tight.skew.spec");
  EXPECT_NE(what.find("metric D comes only from an LTI reduction"), std::string::npos) << what;
  const std::vector<Fact> recursion =
      lti_proof_log(lti_certificate(parse_lti_problem(load_example("lti_oscillator_rotated")))).facts();
  ASSERT_TRUE(check::check_log(recursion).ok);
  ASSERT_TRUE(std::any_of(recursion.begin(), recursion.end(), [](const Fact& f) { return f.data.contains("metric"); }));
  auto [rid, rwhat] = rejection(without_lti_prefix(recursion));
  EXPECT_EQ(rid, "spec");
  EXPECT_NE(rwhat.find("metric D comes only from an LTI reduction"), std::string::npos) << rwhat;
}

// A non-empty leaf whose box misses the Euclidean hemisphere |w|^2 + tau^2 = 1 but meets the
// metric one: claimed empty, it is rejected (a checker that forgot D would accept it).
TEST(TightSkewMetricLog, ALeafOnTheMetricHemisphereClaimedEmptyIsRejectedAtTheLeaf) {
  std::vector<Fact> log = rotated_log();
  const std::vector<Rational> D = rationals_in(fact(log, "tight.skew.spec").data["metric"]);
  std::size_t i = nth_fact_index(log, "tight.skew.leaf", 0, [&](const Fact& f) {
    const std::vector<Rational> lo = rationals_in(f.data["lo"]), hi = rationals_in(f.data["hi"]);
    return !claimed_empty(f) && check::misses_hemisphere(lo, hi, 1) && !check::misses_hemisphere(lo, hi, 1, D);
  });
  Fact& leaf = log[i];
  ASSERT_EQ(leaf.rule, "tight.skew.leaf");
  leaf.data["empty"] = true;
  leaf.data["enclosure"] = json::array({"0", "0"});
  auto [id, what] = rejection(log);
  EXPECT_EQ(id, leaf.id);
  EXPECT_NE(what.find("claimed empty"), std::string::npos) << what;
}

TEST(TightSkewMetricLog, AShrunkLeafEnclosureIsRejectedAtTheLeaf) {
  std::vector<Fact> log = rotated_log();
  const std::string id_of_leaf = log[shrink_a_leaf_below_the_witness(log)].id;
  auto [id, what] = rejection(log);
  EXPECT_EQ(id, id_of_leaf);
  EXPECT_NE(what.find("does not contain"), std::string::npos) << what;
}

// The Euclidean domain [-1, 1]^2 x [0, 1] misses the points of H with |w_2| in (1, 2/sqrt(3)].
TEST(TightSkewMetricLog, ADomainThatDoesNotHoldTheMetricHemisphereIsRejectedAtTheDomain) {
  std::vector<Fact> log = rotated_log();
  Fact& domain = fact(log, "tight.skew.domain");
  for (const char* key : {"domain_lo", "lo"}) domain.data[key] = json::array({"-1", "-1", "0"});
  for (const char* key : {"domain_hi", "hi"}) domain.data[key] = json::array({"1", "1", "1"});
  auto [id, what] = rejection(log);
  EXPECT_EQ(id, "tight.skew.domain");
  EXPECT_NE(what.find("c^2 D_i < 1"), std::string::npos) << what;
}

// A rational point of the Euclidean sphere, |w|^2 + tau^2 = 1 exactly, with U^(j) there and
// its state x = w / tau stated exactly: true of the Euclidean loop's coordinates, but not a point
// of the metric hemisphere, so not a value of this loop.
TEST(TightSkewMetricLog, AWitnessOffTheMetricHemisphereIsRejectedAtTheWitness) {
  std::vector<Fact> log = rotated_log();
  const Fact& spec = fact(log, "tight.skew.spec");
  LtiCertificate lti = lti_certificate(parse_lti_problem(json::parse(std::ifstream(source_path("examples/lti_oscillator_rotated.json")))));
  ASSERT_TRUE(lti.skew);
  ASSERT_EQ(exact_string(lti.skew->beta_used), spec.data["beta"]);
  Fact& w = log[nth_fact_index(log, "tight.skew.witness", 1)];
  const int j = w.data["order"];
  const std::vector<Rational> point = {Rational(2, 3), Rational(1, 3), Rational(2, 3)};  // 4/9 + 1/9 + 4/9 = 1
  w.data["point"] = as_json(point);
  w.data["x"] = as_json({point[0] / point[2], point[1] / point[2]});
  w.data["value"] = exact_string(lti.skew->U.at(static_cast<std::size_t>(j))(point, lti.skew->beta_used));
  auto [id, what] = rejection(log);
  EXPECT_EQ(id, w.id);
  EXPECT_NE(what.find("not on the hemisphere"), std::string::npos) << what;
  // The honest witness moved along w_1 leaves the metric hemisphere too.
  std::vector<Fact> log2 = rotated_log();
  Fact& w2 = log2[nth_fact_index(log2, "tight.skew.witness")];
  w2.data["point"][0] = exact_string(Rational(parse_rational(w2.data["point"][0]) + Rational(1, 1024)));
  EXPECT_EQ(rejection(log2).first, w2.id);
}

// Metric D = 4 I (metric_scale 4 on a skew system) is, in v = 2 y, the Euclidean system with
// b -> 2 b and the same U(t): both logs pass and their enclosures of the one sup meet (R above
// the sups, so that every order is decided without refinement).
TEST(TightSkewMetricLog, ScalarMetricLogAgreesWithTheEuclideanSystemsLog) {
  json lti = json::parse(R"({"system": {"type": "lti", "A": [["0", "5"], ["-5", "0"]], "b": ["0", "1"]},
                             "p": 2, "R": ["2", "3", "12"], "alpha": "1/2", "beta": "1/5", "metric_scale": "4"})");
  const std::string lti_log = temp_path("scalar_metric.jsonl");
  RunResult a = run_pbound("certify " + write_spec_file("metric_log_scalar", lti.dump()) + " --tight --gap 0.02 --proof-log " + lti_log, 300);
  ASSERT_EQ(a.exit_code, 0) << a.out;
  std::vector<Fact> log = read_log_file(lti_log);
  const Fact& red = fact(log, "lti_reduction");
  EXPECT_EQ(fact(log, "tight.skew.spec").data["metric"], json::array({"4", "4"}));
  // The Euclidean system: A = F, b = 2 g, from the reduction the checker accepted.
  std::vector<Rational> b2 = rationals_in(red.data["g"]);
  for (auto& x : b2) x *= 2;
  json euclid = {{"system", {{"type", "skew_symmetric"}, {"A", red.data["F"]}, {"b", as_json(b2)}}},
                 {"p", 2}, {"R", lti["R"]}, {"alpha", "1/2"}, {"beta", "1/5"}};
  const std::string euclid_log = temp_path("euclid.jsonl");
  RunResult b = run_pbound("certify " + write_spec_file("metric_log_euclid", euclid.dump()) + " --tight --gap 0.02 --proof-log " + euclid_log, 300);
  ASSERT_EQ(b.exit_code, 0) << b.out;
  json orders[2];
  for (int k = 0; k < 2; ++k) {
    RunResult r = run_pbound("check --json " + (k == 0 ? lti_log : euclid_log), 120);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    json claims = json::parse(r.out)["claims"];
    if (k == 0) {
      EXPECT_EQ(claims["reduced_from"], "lti");
    }
    orders[k] = claims["orders"];
  }
  ASSERT_EQ(orders[0].size(), 3u);
  ASSERT_EQ(orders[1].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const Rational lo0 = parse_rational(orders[0][i]["lower"]), up0 = parse_rational(orders[0][i]["upper"]);
    const Rational lo1 = parse_rational(orders[1][i]["lower"]), up1 = parse_rational(orders[1][i]["upper"]);
    EXPECT_LE(lo0, up1) << "order " << i;
    EXPECT_LE(lo1, up0) << "order " << i;
    EXPECT_GT(lo0, 0) << "order " << i;
  }
}

}  // namespace
}  // namespace pbound
