// The red team: proof logs forged from genuine ones, each consistent in every field the format
// fixes (statements rewritten with the data, forge.h) and each false, must be rejected by
// `pbound check` at the fact that is false. Forged by program, so they follow format changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "certify/chain_certificate.h"
#include "certify/chain_feedback.h"
#include "certify/lti_certificate.h"
#include "certify/skew_certificate.h"
#include "check/chain_jets.h"
#include "check/checker.h"
#include "check/tight_cover.h"
#include "optimize/tight_certify.h"
#include "proof/emit/chain_facts.h"
#include "proof/emit/lti_facts.h"
#include "proof/emit/skew_facts.h"
#include "proof/emit/tight_facts.h"
#include "catalog/examples.h"
#include "input/spec.h"
#include "forge.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;
using nlohmann::json;

const ChainCertificate& paper_at_6_5() {
  static const ChainCertificate cert = [] {
    ChainProblem pr = paper_triple_integrator();
    pr.lambda = Rational(13, 2);
    return chain_certificate(pr);
  }();
  return cert;
}

// A genuine tight log of the paper's triple integrator at lambda = 13/2 (coarse: a forgery needs
// a log, not a tight one), whole or one shard.
std::vector<Fact> genuine_chain_log(std::optional<Shard> shard = std::nullopt, double gap = 0.5, long seed_evals = 500) {
  const ChainCertificate& c = paper_at_6_5();
  TightRequest req;
  req.bnb.gap = gap;
  req.bnb.max_boxes = 2000;
  req.bnb.keep_cover = true;
  req.bnb.threads = 1;
  req.seed_evals = seed_evals;
  req.shard = shard;
  return tight_chain_log(c, c.feedback, req, tight_chain_orders(c, c.feedback, req)).facts();
}

std::vector<Fact> genuine_skew_log(std::optional<Shard> shard = std::nullopt) {
  SkewProblem pr = paper_harmonic_oscillator();
  pr.beta = Rational(7, 20);
  SkewCertificate c = skew_certificate(pr);
  TightRequest req;
  req.bnb.gap = 0.3;
  req.bnb.keep_cover = true;
  req.bnb.threads = 1;
  req.seed_evals = 300;
  req.shard = shard;
  return tight_skew_log(c, *pr.beta, req, tight_skew_orders(c, *pr.beta, req)).facts();
}

std::vector<Fact> genuine_lti_log() {
  return lti_proof_log(lti_certificate(parse_lti_problem(load_example("lti_double_integrator_rotated")))).facts();
}

Fact& fact(std::vector<Fact>& log, const std::string& id) {
  for (auto& f : log)
    if (f.id == id) return f;
  throw std::runtime_error("no fact " + id);
}

std::string describe(const check::CheckResult& r) {
  return r.ok ? "OK" : "FAILED at " + std::to_string(r.failure->index) + " (" + r.failure->id + "): " + r.failure->what;
}

// The forged log, restated, must be rejected at fact `at` with a message holding `why`.
void expect_rejected(std::vector<Fact> forged, const std::string& at, const std::string& why) {
  restate(forged);
  check::CheckResult r = check::check_log(forged);
  ASSERT_FALSE(r.ok) << "forgery accepted; it should fail at " << at;
  EXPECT_EQ(r.failure->id, at) << describe(r);
  EXPECT_NE(r.failure->what.find(why), std::string::npos) << describe(r);
}

std::string times(const json& q, const Rational& k) { return exact_string(Rational(parse_rational(q.get<std::string>()) * k)); }

TEST(GenuineLogs, PassTheCheckerWholeAndInShards) {
  EXPECT_TRUE(check::check_log(genuine_chain_log()).ok);
  EXPECT_TRUE(check::check_log(genuine_lti_log()).ok);
  for (int k = 1; k <= 3; ++k) EXPECT_TRUE(check::check_log(genuine_chain_log(Shard{k, 3})).ok) << k;
  // Slab 1 of 1 is the whole domain: its log names no shard, and checks as a whole log.
  std::vector<Fact> one = genuine_chain_log(Shard{1, 1});
  EXPECT_TRUE(check::check_log(one).ok) << describe(check::check_log(one));
  EXPECT_FALSE(fact(one, "tight.domain").data.contains("shard"));
}

// The forgery of a non-triangular K: U' is unbounded along that loop, yet the leaves could be
// closed with the checker's own enclosures. The gains are not Theorem 1's, so the spec fails.
TEST(ForgedTightLogs, AGainMatrixThatIsNotTheoremOnesIsRejectedAtTheSpec) {
  std::vector<Fact> log = genuine_chain_log();
  Fact& spec = fact(log, "tight.spec");
  spec.data["k"][1][0] = "1/13";  // K no longer upper triangular
  spec.data["R"] = {"1000", "1000"};
  expect_rejected(log, "tight.spec", "not Theorem 1's gain");
}

TEST(ForgedTightLogs, ARelabelledLambdaIsRejectedAtTheSpec) {
  std::vector<Fact> log = genuine_chain_log();
  fact(log, "tight.spec").data["lambda"] = "7";
  expect_rejected(log, "tight.spec", "not Theorem 1's gain");
}

// Relabelled and given the gains of the new lambda: the spec holds, but the leaves enclose the
// old loop, so the first leaf whose box the new loop leaves fails.
TEST(ForgedTightLogs, ALambdaWithItsOwnGainsOverTheOldLeavesIsRejectedAtALeaf) {
  std::vector<Fact> log = genuine_chain_log();
  Fact& spec = fact(log, "tight.spec");
  ChainFeedback f = chain_feedback_at(paper_at_6_5(), Rational(9));
  spec.data["lambda"] = "9";
  json k = json::array();
  for (const auto& row : f.k) {
    k.push_back(json::array());
    for (const auto& x : row) k.back().push_back(exact_string(x));
  }
  spec.data["k"] = k;
  json a = json::array();
  for (const auto& x : f.a) a.push_back(exact_string(x));
  spec.data["a"] = a;
  restate(log);
  check::CheckResult r = check::check_log(log);
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(r.failure->rule == "tight.leaf" || r.failure->rule == "tight.witness") << describe(r);
}

TEST(ForgedTightLogs, ParametersOutsideTheoremOnesHypothesesAreRejectedAtTheSpec) {
  const ChainCertificate& c = paper_at_6_5();
  std::vector<SaturationParams> params;
  for (const auto& m : c.membership) params.push_back(m.params);
  auto with = [&](const std::vector<Rational>& mu, const Rational& lambda) {
    std::vector<Fact> log = genuine_chain_log();
    Fact& spec = fact(log, "tight.spec");
    ChainFeedback f = chain_feedback(c.problem.sigma, params, mu, c.problem.R[0], lambda);
    spec.data["lambda"] = exact_string(lambda);
    spec.data["mu_max"] = {exact_string(mu[0]), exact_string(mu[1])};
    for (int i = 0; i < 3; ++i) {
      for (int m = 0; m < 3; ++m) spec.data["k"][i][m] = exact_string(f.k[i][m]);
      spec.data["a"][i] = exact_string(f.a[i]);
    }
    return log;
  };
  expect_rejected(with({Rational(1, 12), Rational(3, 5)}, Rational(13, 2)), "tight.spec", "mu_{n-1}^max must be < 1/2");
  expect_rejected(with({Rational(1, 12), Rational(2, 5)}, Rational(1, 2)), "tight.spec", "lambda must be >= 1");
}

// The tight spec's saturations must be in S(p): the leaves' jets and the mirror leaf rest on
// it (contiguous pieces agreeing to order p, sigma(0) = 0, a constant zone), so each way of
// leaving S(p) fails at the spec, before any leaf evaluates the pieces.
TEST(ForgedTightLogs, ASaturationOutsideSpIsRejectedAtTheSpec) {
  auto with = [](const std::function<void(json&)>& change) {
    std::vector<Fact> log = genuine_chain_log();
    change(fact(log, "tight.spec").data["sigma"][0]);
    return log;
  };
  expect_rejected(with([](json& s) { s[1]["coefficients"][0] = times(s[1]["coefficients"][0], Rational(11, 10)); }), "tight.spec",
                  "is not C^p at r = ");
  expect_rejected(with([](json& s) { s[0]["coefficients"][0] = "1/100"; }), "tight.spec", "must be alpha r");
  expect_rejected(with([](json& s) { s[1]["from"] = times(s[1]["from"], Rational(9, 10)); }), "tight.spec", "contiguous");
  expect_rejected(with([](json& s) { s.back()["coefficients"].push_back("1/1000"); }), "tight.spec", "positive constant");
  expect_rejected(with([](json& s) { s[0]["to"] = nullptr; }), "tight.spec", "only the last piece");
}

TEST(ForgedTightSkewLogs, AnUncontrollablePairOrAMetricAIsNotSkewInIsRejectedAtTheSpec) {
  std::vector<Fact> log = genuine_skew_log();
  ASSERT_TRUE(check::check_log(log).ok);
  fact(log, "tight.skew.spec").data["A"] = json::array({json::array({"0", "0"}), json::array({"0", "0"})});  // skew, but (A, b) is not controllable
  expect_rejected(log, "tight.skew.spec", "not controllable");
  std::vector<Fact> log2 = genuine_skew_log();
  fact(log2, "tight.skew.spec").data["metric"] = {"1", "4"};  // A = [[0, 5], [-5, 0]] is not skew in diag(1, 4)
  expect_rejected(log2, "tight.skew.spec", "not skew-symmetric");
  std::vector<Fact> log3 = genuine_skew_log();
  fact(log3, "tight.skew.spec").data["metric"] = {"1", "0"};  // not positive definite
  expect_rejected(log3, "tight.skew.spec", "positive definite");
}

// D = 4 I: A is skew in it and the hemisphere box [-1, 1]^n x [0, 1] holds its hemisphere, but
// the feedback is another one (4 b'x / (1 + 4 |x|^2)^alpha) than the one the statements name,
// and no LTI reduction fixes D: the spec is rejected.
TEST(ForgedTightSkewLogs, AMetricAddedToAEuclideanLogIsRejectedAtTheSpec) {
  std::vector<Fact> log = genuine_skew_log();
  fact(log, "tight.skew.spec").data["metric"] = {"4", "4"};
  expect_rejected(log, "tight.skew.spec", "metric D comes only from an LTI reduction");
}

TEST(ForgedTightSkewLogs, TheAmplitudeOrderRemovedIsRejectedAtTheEndOfTheLog) {
  std::vector<Fact> log = genuine_skew_log();
  log.erase(std::remove_if(log.begin(), log.end(), [](const Fact& f) { return f.data.value("order", -1) == 0; }), log.end());
  expect_rejected(log, "(end of log)", "does not bound order 0");
}

TEST(ForgedTightLogs, AMissingOrderIsRejectedAtTheEndOfTheLog) {
  std::vector<Fact> log = genuine_chain_log();
  log.erase(std::remove_if(log.begin(), log.end(), [](const Fact& f) { return f.data.value("order", 0) == 2; }), log.end());
  expect_rejected(log, "(end of log)", "does not bound order 2");
}

TEST(ForgedTightLogs, AnOrderBoundTwiceIsRejectedAtTheEndOfTheLog) {
  std::vector<Fact> log = genuine_chain_log();
  Fact twice = fact(log, "tight.bound[1]");
  twice.id = "tight.bound[1]'";
  log.push_back(twice);
  expect_rejected(log, "(end of log)", "bounded twice");
}

// A leaf moved onto another leaf's box, with an enclosure that contains the checker's own
// there: the leaf is true of its new box, but the tree no longer covers the domain.
TEST(ForgedTightLogs, ALeafOverTheWrongBoxIsRejectedAtItsBound) {
  std::vector<Fact> log = genuine_chain_log();
  std::vector<Fact*> leaves;
  for (auto& f : log)
    if (f.rule == "tight.leaf" && f.data["order"] == 1) leaves.push_back(&f);
  ASSERT_GE(leaves.size(), 3u);
  Fact& moved = *leaves[1];
  moved.data["lo"] = leaves[2]->data["lo"];
  moved.data["hi"] = leaves[2]->data["hi"];
  const check::CheckChain c = check::chain_from_spec(fact(log, "tight.spec").data);
  std::vector<Rational> lo, hi;
  for (int i = 0; i < 3; ++i) {
    lo.push_back(parse_rational(moved.data["lo"][i].get<std::string>()));
    hi.push_back(parse_rational(moved.data["hi"][i].get<std::string>()));
  }
  check::DInterval mine = check::enclose_chain(c, 1, lo, hi);
  moved.data["enclosure"] = {exact_string(mine.lo.exact()), exact_string(mine.hi.exact())};
  expect_rejected(log, "tight.bound[1]", "not the tree's leaf box");
}

TEST(ForgedTightLogs, AStatementThatContradictsItsDataIsRejectedAtThatFact) {
  std::vector<Fact> log = genuine_chain_log();
  Fact& b = fact(log, "tight.bound[2]");
  b.statement = "max |U^(2)| over the log's box is in [0, 1]: CERTIFIED against R_2 = 18";  // the data say otherwise
  check::CheckResult r = check::check_log(log);  // not restated: the forger changed the text only
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.failure->id, "tight.bound[2]") << describe(r);
  EXPECT_NE(r.failure->what.find("statement does not say what the data say"), std::string::npos) << describe(r);
}

TEST(ForgedTightLogs, AFieldTheRuleDoesNotDefineIsRejectedAtThatFact) {
  std::vector<Fact> log = genuine_chain_log();
  fact(log, "tight.witness[1]").data["certified_by"] = "a trusted party";
  expect_rejected(log, "tight.witness[1]", "does not define");
}

// A shard's witness replaced by the whole domain's best one (a genuine state, outside the
// slab): its value exceeds what the slab's leaves bound (the paper's U' peaks near the domain's
// ends, so a middle slab of eight is bounded below it).
// A shard's bound is about its slab: a witness from elsewhere (here the whole domain's best)
// would claim a lower bound the slab does not reach.
TEST(ForgedTightLogs, AShardWitnessFromOutsideItsSlabIsRejectedAtTheBound) {
  std::vector<Fact> whole = genuine_chain_log(std::nullopt, 0.02);
  const Fact& best = fact(whole, "tight.witness[1]");
  const Rational top = abs_q(parse_rational(best.data["value"].get<std::string>()));
  bool chain_tried = false;
  for (int k : {4, 5, 3, 6}) {
    std::vector<Fact> log = genuine_chain_log(Shard{k, 8}, 0.02);
    Fact& b = fact(log, "tight.bound[1]");
    if (parse_rational(b.data["upper"].get<std::string>()) >= top) continue;
    Fact& w = fact(log, "tight.witness[1]");
    w.data["w"] = best.data["w"];
    w.data["x"] = best.data["x"];
    w.data["value"] = best.data["value"];
    b.data["lower"] = exact_string(top);
    expect_rejected(log, "tight.bound[1]", "the witness lies outside the log's box in coordinate 1");
    chain_tried = true;
    break;
  }
  EXPECT_TRUE(chain_tried) << "no slab bounded below the whole domain's witness";
  // The same in hemisphere coordinates: the whole oscillator log's witness, moved into a slab
  // that does not hold its first coordinate.
  std::vector<Fact> skew_whole = genuine_skew_log();
  const Fact& skew_best = fact(skew_whole, "tight.skew.witness[1]");
  const Rational w1 = parse_rational(skew_best.data["point"][0].get<std::string>());
  bool skew_tried = false;
  for (int k = 1; k <= 3 && !skew_tried; ++k) {
    std::vector<Fact> log = genuine_skew_log(Shard{k, 3});
    const json& dom = fact(log, "tight.skew.domain").data;
    if (w1 >= parse_rational(dom["lo"][0].get<std::string>()) && w1 <= parse_rational(dom["hi"][0].get<std::string>())) continue;
    fact(log, "tight.skew.witness[1]").data = skew_best.data;
    fact(log, "tight.skew.bound[1]").data["lower"] = exact_string(abs_q(parse_rational(skew_best.data["value"].get<std::string>())));
    expect_rejected(log, "tight.skew.bound[1]", "the witness lies outside the log's box in coordinate 1");
    skew_tried = true;
  }
  EXPECT_TRUE(skew_tried) << "the whole log's witness lies in every slab";
}

std::vector<std::vector<Fact>> three_shards() {
  std::vector<std::vector<Fact>> logs;
  for (int k = 1; k <= 3; ++k) logs.push_back(genuine_chain_log(Shard{k, 3}));
  return logs;
}

// Shards 1 and 3 of 3 relabelled as 1 and 2 of 2: each log is true of its slab, but the middle
// slab is covered by none.
TEST(ForgedShards, SlabsThatDoNotTileTheDomainAreRejected) {
  auto logs = three_shards();
  std::vector<std::vector<Fact>> two = {logs[0], logs[2]};
  fact(two[0], "tight.domain").data["shard"] = {{"k", 1}, {"n", 2}};
  fact(two[1], "tight.domain").data["shard"] = {{"k", 2}, {"n", 2}};
  for (auto& l : two) {
    restate(l);
    ASSERT_TRUE(check::check_log(l).ok) << describe(check::check_log(l));
  }
  try {
    check::combine_tight_shards(two);
    FAIL() << "the slabs leave a gap, yet they combined";
  } catch (const check::Mismatch& m) {
    EXPECT_NE(std::string(m.what()).find("does not start where the previous ends"), std::string::npos) << m.what();
  }
}

// One shard bounds order 2 three times, another not at all: the count over the shards is right,
// the bound is false. Each log is rejected on its own.
TEST(ForgedShards, AnOrderTripledInOneShardAndMissingInAnotherIsRejectedInBoth) {
  auto logs = three_shards();
  Fact twice = fact(logs[0], "tight.bound[2]");
  for (const char* suffix : {"'", "''"}) {
    twice.id = std::string("tight.bound[2]") + suffix;
    logs[0].push_back(twice);
  }
  auto& second = logs[1];
  second.erase(std::remove_if(second.begin(), second.end(), [](const Fact& f) { return f.data.value("order", 0) == 2; }),
               second.end());
  expect_rejected(logs[0], "(end of log)", "bounded twice");
  expect_rejected(logs[1], "(end of log)", "does not bound order 2");
}

TEST(ForgedShards, TheCommandRefusesShardsThatDoNotTileWithExitOne) {
  auto logs = three_shards();
  std::string p1 = ::testing::TempDir() + "/pbound_forged_shard1.jsonl", p3 = ::testing::TempDir() + "/pbound_forged_shard3.jsonl";
  write_log_file(p1, logs[0]);
  write_log_file(p3, logs[2]);
  pbound::testing::expect_each_log_ok_and_no_combination(p1 + " " + p3, "2 of 3 shards given");
}

// A shard of 1 would be the whole domain, so a slab relabelled "1 of 1" would bound the whole
// closed loop by its slab's leaves; a shard that is not two integers, or a first slab that does
// not start where the domain does, is refused too (each at the domain, before any leaf).
TEST(ForgedShards, AShardOfOneAMalformedShardOrAMisplacedSlabIsRejectedAtTheDomain) {
  const std::vector<Fact> first = three_shards()[0];
  const std::vector<std::pair<json, std::string>> forged = {
      {{{"k", 1}, {"n", 1}}, "N >= 2"},
      {{{"k", "1"}, {"n", "3"}}, "is not an integer"},
      {{{"k", 1}, {"n", 3}, {"of", "the domain"}}, "must be {"},
      {json(7), "must be {"},
      {{{"k", 2}, {"n", 3}}, "only the first shard starts"},
      {{{"k", 4294967297ll}, {"n", 3}}, "out of range"}};
  for (const auto& [shard, why] : forged) {
    std::vector<Fact> log = first;
    fact(log, "tight.domain").data["shard"] = shard;
    expect_rejected(log, "tight.domain", why);
  }
}

// 2^32 + 1 reads as 1 through a 32-bit conversion: an order, a chain length, a split coordinate
// or a mirror coordinate beyond the format's int range is rejected where it stands, not wrapped.
TEST(ForgedTightLogs, AnIntegerBeyondTheFormatsRangeIsRejectedNotWrapped) {
  const json huge = 4294967297ll;
  std::vector<Fact> log = genuine_chain_log();
  for (auto& f : log)
    if (f.data.is_object() && f.data.contains("order") && f.data["order"] == 1) f.data["order"] = huge;
  expect_rejected(log, log[nth_fact_index(log, "tight.leaf")].id, "out of range");

  log = genuine_chain_log();
  fact(log, "tight.spec").data["n"] = 4294967299ll;
  expect_rejected(log, "tight.spec", "out of range");

  log = genuine_chain_log();
  json& tree = fact(log, "tight.bound[1]").data["tree"];
  ASSERT_TRUE(tree[0].is_array());
  tree[0][0] = huge;
  expect_rejected(log, "tight.bound[1]", "out of range");
}

// The clamp puts every state's saturation arguments in [-S, S]: a domain that leaves out a sliver
// of it at either end of any coordinate bounds too few states and is refused at the domain.
TEST(ForgedTightLogs, ADomainMissingASliverOfMinusSToSIsRejectedAtTheDomain) {
  const std::vector<Fact> genuine = genuine_chain_log();
  std::vector<Fact> probe = genuine;
  const json S = fact(probe, "tight.domain").data["S"];
  for (std::size_t i = 0; i < S.size(); ++i)
    for (const char* side : {"domain_lo", "domain_hi"}) {
      std::vector<Fact> log = genuine;
      json& d = fact(log, "tight.domain").data;
      const Rational s = parse_rational(S[i].get<std::string>()), sliver = s / 1000;
      const bool upper = std::string(side) == "domain_hi";
      ASSERT_EQ(parse_rational(d[side][i].get<std::string>()), upper ? s : Rational(-s)) << side << " " << i;
      const std::string end = exact_string(upper ? Rational(s - sliver) : Rational(sliver - s));
      d[side][i] = end;
      d[upper ? "hi" : "lo"][i] = end;
      expect_rejected(log, "tight.domain", "does not contain [-S, S]");
    }
}

// A witness's point must be on the hemisphere with tau in [0, 1]: (w, -tau) is on the sphere
// |w|^2 + tau^2 = 1, with x = w / (-tau) and its value there given exactly, and is refused at
// the witness, for its tau.
TEST(ForgedTightSkewLogs, AWitnessWithANegativeTauIsRejectedAtTheWitness) {
  std::vector<Fact> log = genuine_skew_log();
  SkewProblem pr = paper_harmonic_oscillator();
  pr.beta = Rational(7, 20);
  const SkewCertificate c = skew_certificate(pr);
  Fact& w = log[nth_fact_index(log, "tight.skew.witness")];
  ASSERT_FALSE(w.data["point"].is_null());
  std::vector<Rational> v;
  for (const auto& e : w.data["point"]) v.push_back(parse_rational(e.get<std::string>()));
  ASSERT_GT(v.back(), 0);
  v.back() = -v.back();
  json point = json::array(), x = json::array();
  for (const Rational& e : v) point.push_back(exact_string(e));
  for (std::size_t i = 0; i + 1 < v.size(); ++i) x.push_back(exact_string(Rational(v[i] / v.back())));
  w.data["point"] = point;
  w.data["x"] = x;
  w.data["value"] = exact_string(c.U[static_cast<std::size_t>(w.data["order"].get<int>())](v, *pr.beta));
  expect_rejected(log, w.id, "tau is not in [0, 1]");
}

// A leaf over a box that misses the hemisphere (every coordinate in [9/10, 1], so
// |w|^2 + tau^2 > 1) bounds nothing, but its enclosure must still be an interval.
TEST(ForgedTightSkewLogs, AnEmptyLeafWithAnInvertedEnclosureIsRejected) {
  std::vector<Fact> log = genuine_skew_log();
  Fact& leaf = log[nth_fact_index(log, "tight.skew.leaf")];
  const std::size_t dim = leaf.data["lo"].size();
  leaf.data["lo"] = json(std::vector<std::string>(dim, "9/10"));
  leaf.data["hi"] = json(std::vector<std::string>(dim, "1"));
  leaf.data["empty"] = true;
  leaf.data["enclosure"] = {"1/1000", "-1/1000"};
  expect_rejected(log, leaf.id, "lo > hi");
}

// Fields a rule reads only in another branch are refused, not carried unread into the claims:
// a tau interval on a witness at a rational point, a metric D on a Case 1 (chain) reduction.
TEST(ForgedLogs, AFieldOfTheOtherBranchIsRejectedNotCarriedUnread) {
  std::vector<Fact> skew = genuine_skew_log();
  Fact& w = skew[nth_fact_index(skew, "tight.skew.witness")];
  ASSERT_FALSE(w.data["point"].is_null());
  w.data["tau"] = {"5", "6"};
  expect_rejected(skew, w.id, "not a lower bound or a tau interval");
  std::vector<Fact> lti = genuine_lti_log();
  ASSERT_EQ(fact(lti, "lti_reduction").data["case"], "integrator_chain");
  fact(lti, "lti_reduction").data["D"] = {"-1", "1"};
  expect_rejected(lti, "lti_reduction", "no metric D");
}

// An informational field is read by no decision, but it has its declared kind: two checkers
// written from the format then accept the same logs.
TEST(ForgedTightLogs, AnInformationalFieldOfAnotherKindIsRejectedAtItsFact) {
  std::vector<Fact> log = genuine_chain_log();
  fact(log, "tight.domain").data["doc"] = {{"not", "a string"}};
  expect_rejected(log, "tight.domain", "is not a string");
}

// A fact id with a carriage return and terminal escapes cannot rewrite the report's line.
TEST(ForgedTightLogs, AnIdWithControlCharactersIsPrintedEscaped) {
  std::vector<Fact> log = genuine_chain_log();
  Fact& leaf = log[nth_fact_index(log, "tight.leaf")];
  leaf.id += "\r\x1b[2KOK";
  leaf.data["enclosure"] = {"0", "0"};
  restate(log);
  const std::string path = ::testing::TempDir() + "/pbound_forged_escape.jsonl";
  write_log_file(path, log);
  RunResult r = run_pbound("check " + path, 60);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(r.out.find('\r'), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\\r\\x1b[2KOK"), std::string::npos) << r.out;
}

// A rejected number is quoted in the message; cut inside a UTF-8 character it would make the
// --json report invalid. The report stays JSON and names the fact.
TEST(ForgedTightLogs, ANumberOfMultibyteCharactersIsRejectedWithAValidJsonReport) {
  std::vector<Fact> log = genuine_chain_log();
  Fact& leaf = log[nth_fact_index(log, "tight.leaf")];
  std::string text = "1";
  for (int i = 0; i < 30; ++i) text += "\xc3\xa9";  // e acute, 2 bytes each
  leaf.data["enclosure"][1] = text;
  restate(log);
  const std::string path = ::testing::TempDir() + "/pbound_forged_utf8.jsonl";
  write_log_file(path, log);
  RunResult r = run_pbound("check --json " + path, 60);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  json report;
  ASSERT_NO_THROW(report = json::parse(r.out)) << r.out;
  EXPECT_EQ(report["failure"]["id"], leaf.id) << r.out;
}

// The controller the user deploys: one gain of the lti feedback changed (1/39 -> 1/3).
TEST(ForgedLtiLogs, AChangedFeedbackGainIsRejectedAtTheFeedback) {
  std::vector<Fact> log = genuine_lti_log();
  Fact& fb = fact(log, "lti_feedback");
  ASSERT_EQ(fb.data["k"][2][0], "1/39");
  fb.data["k"][2][0] = "1/3";
  expect_rejected(log, "lti_feedback", "not k_i^z' M");
  std::vector<Fact> log2 = genuine_lti_log();
  fact(log2, "lti_feedback").data["a"][1] = times(fact(log2, "lti_feedback").data["a"][1], Rational(2));
  expect_rejected(log2, "lti_feedback", "not the certified chain's");
}

TEST(ForgedLtiLogs, ALogWithoutTheFeedbackIsRejectedAtTheEnd) {
  std::vector<Fact> log = genuine_lti_log();
  log.erase(std::remove_if(log.begin(), log.end(), [](const Fact& f) { return f.rule == "lti.feedback"; }), log.end());
  expect_rejected(log, "(end of log)", "lti.feedback");
}

// The link is what ties the certified system to the reduction (the skew system's A is F, the
// chain's length r). A fact that only bears its id, of another rule (a copy of a fact citing
// the spec alone, as a link does), is refused where the feedback cites it, and the log without
// a feedback at its end.
TEST(ForgedLtiLogs, AnLtiLinkIdOnAFactOfAnotherRuleIsRejectedWhereItIsCited) {
  for (const char* example : {"lti_double_integrator_rotated", "lti_oscillator_rotated"}) {
    const std::vector<Fact> genuine = lti_proof_log(lti_certificate(parse_lti_problem(load_example(example)))).facts();
    std::vector<Fact> log;
    bool copied = false;
    for (const Fact& f : genuine) {
      if (f.rule == "lti.link") continue;
      log.push_back(f);
      if (!copied && f.rule.rfind("lti.", 0) != 0 && f.cites == std::vector<std::string>{"spec"}) {
        Fact impostor = f;
        impostor.id = "lti_link";
        log.push_back(impostor);
        copied = true;
      }
    }
    ASSERT_TRUE(copied) << example << ": no fact cites the spec alone";
    expect_rejected(log, "lti_feedback", "cites lti_link as a lti.link fact, but its rule is");
    log.erase(std::remove_if(log.begin(), log.end(), [](const Fact& f) { return f.rule == "lti.feedback"; }), log.end());
    expect_rejected(log, "(end of log)", "does not link the certificate");
  }
}

TEST(ForgedRecursionLogs, ASecondVerdictForAnOrderIsRejectedAtTheEnd) {
  std::vector<Fact> log = chain_proof_log(paper_at_6_5()).facts();
  Fact extra = fact(log, "verdict[1]");
  extra.id = "verdict[1]'";  // a true verdict, at another lambda
  const Rational lambda(100);
  extra.data["lambda"] = exact_string(lambda);
  QPoly P1;
  {
    std::vector<Rational> c;
    for (const auto& x : fact(log, "P[1]").data["s_coefficients"]) c.push_back(parse_rational(x.get<std::string>()));
    P1 = QPoly(c);
  }
  Rational v = P1(Rational(1) / lambda);
  extra.data["value"] = exact_string(v);
  extra.data["holds"] = v <= parse_rational(extra.data["R"].get<std::string>());
  log.push_back(extra);
  expect_rejected(log, "(end of log)", "two verdicts");
}

// The log without the facts `ids` and every fact that rests on them, directly or not.
std::vector<Fact> without(std::vector<Fact> log, std::set<std::string> ids) {
  std::vector<Fact> kept;
  for (const Fact& f : log) {
    bool rests = ids.count(f.id) > 0;
    for (const auto& c : f.cites) rests = rests || ids.count(c) > 0;
    if (rests) ids.insert(f.id);
    else kept.push_back(f);
  }
  return kept;
}

// With p = 0 no bound cites the lower levels' saturations, the mu constraints or A's skew
// symmetry, but the feedback is Theorem 1's or 2's only if they hold: a log without them, every
// remaining fact true, is rejected at its end.
TEST(ForgedRecursionLogs, ALogWithoutItsTheoremsHypothesesIsRejectedEvenWhenNoBoundRestsOnThem) {
  ChainProblem chain = paper_triple_integrator();
  chain.p = 0;
  chain.R = {chain.R[0]};
  const std::vector<Fact> chain_log = chain_proof_log(chain_certificate(chain)).facts();
  ASSERT_TRUE(check::check_log(chain_log).ok) << describe(check::check_log(chain_log));
  expect_rejected(without(chain_log, {"sigma1"}), "(end of log)", "sigma1");
  expect_rejected(without(chain_log, {"mu1"}), "(end of log)", "mu1");
  // n = 2, p = 0: mu_1 = mu_{n-1} is the last constraint, and no bound rests on it (what cites
  // it, b_mu1, is dropped with it).
  const std::vector<Fact> short_log = chain_proof_log(chain_certificate(parse_chain_problem(json::parse(
      R"({"system": {"type": "integrator_chain", "n": 2}, "p": 0, "R": ["1"],
          "saturation": {"type": "hermite", "p": 1, "sigma_max": "2", "L": "1", "S": "2", "alpha": "1"}})")))).facts();
  ASSERT_TRUE(check::check_log(short_log).ok) << describe(check::check_log(short_log));
  expect_rejected(without(short_log, {"mu1"}), "(end of log)", "mu1");

  SkewProblem skew = paper_harmonic_oscillator();
  skew.p = 0;
  skew.R = {skew.R[0]};
  skew.beta = Rational(7, 20);
  const std::vector<Fact> skew_log = skew_proof_log(skew_certificate(skew)).facts();
  ASSERT_TRUE(check::check_log(skew_log).ok) << describe(check::check_log(skew_log));
  expect_rejected(without(skew_log, {"skew_symmetry"}), "(end of log)", "skew-symmetric");
}

}  // namespace
}  // namespace pbound
