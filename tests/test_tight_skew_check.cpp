// Tight proof logs of skew-symmetric systems (rules tight.skew.*, check/tight_skew_rules.cpp):
// the oscillator's log written by `pbound certify --tight --proof-log` passes `pbound check`;
// each tampering (a dropped leaf, a shrunk enclosure, a moved box edge, a witness off the
// hemisphere or with another value, another beta, a leaf falsely claimed empty, a lowered
// bound) is rejected at the fact that carries it; shards combine to the one-run bound.
// The checker's pieces for q > 1 (2 alpha - 1 not an integer) are tested directly against the
// producer's polynomials, since the producer's tight search is for q = 1 here.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "certify/skew_certificate.h"
#include "check/checker.h"
#include "check/hemisphere_enclosure.h"
#include "optimize/tight_certify.h"
#include "optimize/tight_skew.h"
#include "proof/emit/tight_facts.h"
#include "proof/emit/proof_log_writer.h"
#include "catalog/examples.h"
#include "input/spec.h"
#include "forge.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;
using nlohmann::json;

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/pbound_skewlog_" + std::to_string(::getpid()) + "_" + name + ".jsonl";
}

std::vector<Fact> read_log(const std::string& path) {
  std::ifstream in(path);
  return read_proof_log(in);
}

void write_log(const std::string& path, const std::vector<Fact>& facts) {
  std::ofstream out(path);
  write_proof_log(out, facts);
}

const std::string& oscillator() {
  static const std::string s = source_path("examples/harmonic_oscillator.json");
  return s;
}

// The oscillator's tight log at a 5% gap (fast, and deep enough that some leaves miss the
// hemisphere and are claimed empty), written by the CLI.
const std::string& honest_path() {
  static const std::string path = shared_proof_log("tight_oscillator_5pct", oscillator() + " --tight --gap 0.05");
  return path;
}
const std::vector<Fact>& honest_log() {
  static const std::vector<Fact> log = read_log(honest_path());
  return log;
}


TEST(SkewTightLog, TheOscillatorsLogPassesTheCheckerWithBothOrdersCertified) {
  RunResult r = run_pbound("check " + honest_path() + " --json", 120);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  json j = json::parse(r.out);
  EXPECT_EQ(j["claims"]["system"], "tight_skew");
  ASSERT_EQ(j["claims"]["orders"].size(), 2u);
  for (const auto& o : j["claims"]["orders"]) {
    EXPECT_EQ(o["status"], "CERTIFIED");
    EXPECT_LE(parse_rational(o["lower"]), parse_rational(o["upper"]));
    ASSERT_EQ(o["witness_point"].size(), 3u);  // (w1, w2, tau), and its state when tau > 0
    EXPECT_TRUE(o.contains("witness_state") || o.contains("witness_at_infinity"));
  }
  // The log's empty leaves are there, and each was proven empty (the log passed).
  EXPECT_GT(std::count_if(honest_log().begin(), honest_log().end(), claimed_empty), 0);
  std::ifstream md(markdown_path_for(honest_path()));
  EXPECT_TRUE(md.good()) << "FILE.md is written beside FILE";
}

TEST(SkewTightLog, ADroppedLeafIsRejectedAtItsBound) {
  std::vector<Fact> log = honest_log();
  std::size_t i = nth_fact_index(log, "tight.skew.leaf", 4);
  std::string id = log[i].id;
  int order = log[i].data["order"];
  log.erase(log.begin() + static_cast<long>(i));
  for (auto& f : log) f.cites.erase(std::remove(f.cites.begin(), f.cites.end(), id), f.cites.end());
  EXPECT_EQ(rejection(log).first, "tight.skew.bound[" + std::to_string(order) + "]");
}

TEST(SkewTightLog, AShrunkEnclosureIsRejectedAtItsLeaf) {
  std::vector<Fact> log = honest_log();
  const std::string id_of_leaf = log[shrink_a_leaf_below_the_witness(log)].id;
  auto [id, what] = rejection(log);
  EXPECT_EQ(id, id_of_leaf);
  EXPECT_NE(what.find("does not contain"), std::string::npos) << what;
}

// A rational point of the round hemisphere |w|^2 + tau^2 = 1 inside the box, if the one found
// there lies in it: the box's centre projected stereographically from (0, .., 0, -1), the image
// rounded to a short rational and mapped back (inverse stereographic maps are rational).
std::optional<std::vector<Rational>> round_hemisphere_point_in(const LeafBox& box) {
  std::vector<Rational> c = centre(box);
  double norm = 0;
  for (const Rational& x : c) norm += x.get_d() * x.get_d();
  norm = std::sqrt(norm);
  if (!(norm > 0)) return std::nullopt;
  const std::size_t n = c.size() - 1;
  const double tau = c[n].get_d() / norm;
  std::vector<Rational> u(n);
  Rational u2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = Rational(static_cast<long>(std::llround(c[i].get_d() / norm / (1 + tau) * (1L << 40))), 1L << 40);
    u[i].canonicalize();
    u2 += u[i] * u[i];
  }
  std::vector<Rational> v(n + 1);
  for (std::size_t i = 0; i < n; ++i) v[i] = 2 * u[i] / (1 + u2);
  v[n] = (1 - u2) / (1 + u2);
  for (std::size_t i = 0; i <= n; ++i)
    if (v[i] < box.lo[i] || v[i] > box.hi[i]) return std::nullopt;
  return v;
}

// A leaf's claim is about every point of its box on the hemisphere: a true claim narrower than
// the checker's enclosure of the whole box (the union of its enclosures of the two halves, or its
// enclosure of the box narrowed to the hemisphere) is accepted; a claim above the polynomial's
// exact value at a point of the hemisphere in the box is false and rejected at that leaf.
TEST(SkewTightLog, ATrueClaimNarrowerThanTheWholeBoxEnclosureIsAcceptedAndAFalseOneIsNot) {
  const SkewCertificate cert = skew_certificate(parse_skew_problem(load_example("harmonic_oscillator")));
  const std::vector<Fact>& log = honest_log();
  int by_halves = 0, by_hemisphere = 0, falsified = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const Fact& f = log[i];
    if (f.rule != "tight.skew.leaf" || claimed_empty(f)) continue;
    const int j = f.data["order"].get<int>();
    check::BoxPolynomial P(cert.U[j], cert.beta_used);
    LeafBox box = leaf_box(f);  // the box the claim is judged on: the narrowed one, when recorded
    if (f.data.contains("narrowed_lo"))
      for (std::size_t k = 0; k < box.lo.size(); ++k)
        box.lo[k] = parse_rational(f.data["narrowed_lo"][k]), box.hi[k] = parse_rational(f.data["narrowed_hi"][k]);
    const check::DInterval whole = P.enclose(box.lo, box.hi);
    auto narrower = [&](const Rational& lo, const Rational& hi) { return !(lo <= whole.lo.exact() && whole.hi.exact() <= hi); };
    const auto accepted_with = [&](const Rational& lo, const Rational& hi) {
      std::vector<Fact> forged = log;
      forged[i].data["enclosure"] = {exact_string(lo), exact_string(hi)};
      restate(forged[i]);
      return check::check_log(forged).ok;
    };
    const auto [left, right] = halves(box);
    const check::DInterval a = P.enclose(left.lo, left.hi), b = P.enclose(right.lo, right.hi);
    const Rational u_lo = std::min(a.lo.exact(), b.lo.exact()), u_hi = std::max(a.hi.exact(), b.hi.exact());
    if (by_halves < 3 && narrower(u_lo, u_hi)) {
      EXPECT_TRUE(accepted_with(u_lo, u_hi)) << f.id << " halves";
      ++by_halves;
    }
    std::vector<Rational> lo = box.lo, hi = box.hi;
    ASSERT_TRUE(check::contract_to_hemisphere(lo, hi, 1)) << f.id;  // the leaf is not claimed empty: it passed
    const check::DInterval on_h = P.enclose(lo, hi);
    if (by_hemisphere < 3 && narrower(on_h.lo.exact(), on_h.hi.exact())) {
      EXPECT_TRUE(accepted_with(on_h.lo.exact(), on_h.hi.exact())) << f.id << " narrowed to the hemisphere";
      ++by_hemisphere;
    }
    const std::optional<std::vector<Rational>> point = round_hemisphere_point_in(box);
    if (falsified < 3 && point) {
      const Rational v = cert.U[j](*point, cert.beta_used);
      std::vector<Fact> forged = log;
      forged[i].data["enclosure"] = {exact_string(v + abs_q(v) / 1000 + Rational(1, 1L << 40)), exact_string(u_hi + 1)};
      restate(forged[i]);
      EXPECT_EQ(rejection(forged).first, f.id);
      ++falsified;
    }
  }
  EXPECT_GT(by_halves, 0);
  EXPECT_GT(by_hemisphere, 0);
  EXPECT_GT(falsified, 0);
}

// A random rational point (y_1..y_n, s) of the unit sphere of R^(n+1) with s >= 0: the inverse
// stereographic image (2u, 1 - |u|^2) / (1 + |u|^2) of u with entries in [-1, 1] of denominator 7.
std::vector<Rational> random_sphere_point(std::mt19937& rng, std::size_t n) {
  std::vector<Rational> u(n);
  Rational u2 = 0;
  for (auto& x : u) x = Rational(static_cast<long>(rng() % 15) - 7, 7), u2 += x * x;
  std::vector<Rational> v(n + 1);
  for (std::size_t i = 0; i < n; ++i) v[i] = 2 * u[i] / (1 + u2);
  v[n] = abs_q((1 - u2) / (1 + u2));
  return v;
}

// A random exact point of a random hemisphere |w|_D^2 + tau^(2q) = 1: n in 1..3, q in 1..3, half
// the time a metric D_i = d_i^2 (d_i rational), w_i = y_i / d_i and tau^q = s for (y, s) a
// random rational point of the unit sphere with s >= 0.
struct HemispherePoint {
  std::size_t n;
  int q;
  std::vector<Rational> metric, w;
  Rational s;  // tau^q
};
HemispherePoint random_hemisphere_point(std::mt19937& rng) {
  HemispherePoint h;
  h.n = 1 + rng() % 3;
  h.q = 1 + static_cast<int>(rng() % 3);
  std::vector<Rational> d(h.n, Rational(1));
  if (rng() % 2) {
    for (std::size_t i = 0; i < h.n; ++i) d[i] = Rational(1 + static_cast<long>(rng() % 4), 1 + static_cast<long>(rng() % 3));
    for (std::size_t i = 0; i < h.n; ++i) h.metric.push_back(d[i] * d[i]);
  }
  const std::vector<Rational> y = random_sphere_point(rng, h.n);
  h.s = y[h.n];
  for (std::size_t i = 0; i < h.n; ++i) h.w.push_back(y[i] / d[i]);
  return h;
}

// contract_to_hemisphere keeps every point of the hemisphere |w|_D^2 + tau^(2q) = 1 that lies in
// the box: exact points (w, tau) with tau^q = s for (y, s) a rational point of the unit sphere
// and w_i = y_i / d_i in the metric D_i = d_i^2, in random boxes around them, one-sided or not.
TEST(HemisphereContraction, EveryPointOfTheHemisphereInTheBoxStaysInTheNarrowedBox) {
  std::mt19937 rng(20261225);
  auto small = [&](int den) { return Rational(static_cast<long>(rng() % (2 * den + 1)) - den, den); };
  int narrowed = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const HemispherePoint h = random_hemisphere_point(rng);
    const std::size_t n = h.n;
    const int q = h.q;
    const std::vector<Rational>& metric = h.metric;
    const std::vector<Rational>& w = h.w;
    const Rational& s = h.s;
    std::vector<Rational> lo(n + 1), hi(n + 1);
    for (std::size_t i = 0; i < n; ++i) {
      lo[i] = w[i] - abs_q(small(16)) / 4;
      hi[i] = rng() % 5 ? w[i] + abs_q(small(16)) / 4 : w[i];
    }
    Rational t_lo = abs_q(small(8)) / 2, t_hi = abs_q(small(8)) / 2;  // tau's box: ends with t_lo^q <= s <= t_hi^q
    if (s == 0) t_lo = 0;  // the equator
    while (power(t_lo, static_cast<unsigned long>(q)) > s) t_lo /= 2;
    while (power(t_hi, static_cast<unsigned long>(q)) < s) t_hi = t_hi * 2 + Rational(1, 8);
    lo[n] = t_lo, hi[n] = std::min(t_hi, Rational(1));
    const std::vector<Rational> lo0 = lo, hi0 = hi;
    const bool meets = check::contract_to_hemisphere(lo, hi, q, metric);
    std::string inputs = "q = " + std::to_string(q) + ", s = " + exact_string(s) + ", box";
    for (std::size_t i = 0; i <= n; ++i) inputs += " [" + exact_string(lo0[i]) + ", " + exact_string(hi0[i]) + "]";
    for (const Rational& x : metric) inputs += ", D " + exact_string(x);
    ASSERT_TRUE(meets) << inputs;
    for (std::size_t i = 0; i < n; ++i) ASSERT_TRUE(lo[i] <= w[i] && w[i] <= hi[i]) << inputs << ": w_" << i + 1 << " = " << exact_string(w[i]);
    const auto qq = static_cast<unsigned long>(q);
    ASSERT_TRUE(lo[n] >= 0 && power(lo[n], qq) <= s && s <= power(hi[n], qq)) << inputs << ": tau^q = " << exact_string(s);
    if (lo != lo0 || hi != hi0) ++narrowed;
  }
  EXPECT_GT(narrowed, 1000);  // it narrows, not only keeps
}

// The narrowing reaches the roots the other terms leave: with w_1 in [9/10, 1], tau^4 <= 19/100
// on |w|^2 + tau^4 = 1, and with tau in [0, 1/2] and w_2 in [0, 1/10], w_1 >= (1 - 1/16 - 1/100)^(1/2).
TEST(HemisphereContraction, NarrowsEachCoordinateToTheRootOfWhatTheOthersLeave) {
  std::vector<Rational> lo = {q(9, 10), q(0), q(0)}, hi = {q(1), q(1, 10), q(1)};
  ASSERT_TRUE(check::contract_to_hemisphere(lo, hi, 2));
  const Rational tau4 = power(hi[2], 4);
  EXPECT_TRUE(tau4 >= q(19, 100) && tau4 - q(19, 100) < Rational(1, 1L << 50)) << exact_string(hi[2]);
  lo = {q(0), q(0), q(0)}, hi = {q(1), q(1, 10), q(1, 2)};
  ASSERT_TRUE(check::contract_to_hemisphere(lo, hi, 2));
  const Rational w1sq = lo[0] * lo[0], bound = 1 - q(1, 16) - q(1, 100);
  EXPECT_TRUE(w1sq <= bound && bound - w1sq < Rational(1, 1L << 50)) << exact_string(lo[0]);
}

TEST(SkewTightLog, AMovedBoxEdgeIsRejected) {
  std::vector<Fact> log = honest_log();
  Fact& leaf = log[nth_fact_index(log, "tight.skew.leaf", 3, [](const Fact& f) { return !claimed_empty(f); })];
  Rational lo = parse_rational(leaf.data["lo"][1]), hi = parse_rational(leaf.data["hi"][1]);
  leaf.data["hi"][1] = exact_string(Rational((lo + hi) / 2));  // the leaf now covers less
  auto [id, what] = rejection(log);
  EXPECT_EQ(id, "tight.skew.bound[" + std::to_string(leaf.data["order"].get<int>()) + "]");
  EXPECT_NE(what.find(leaf.id), std::string::npos) << what;
}

TEST(SkewTightLog, AWitnessOffTheHemisphereOrWithAnotherValueIsRejectedAtTheWitness) {
  std::vector<Fact> log = honest_log();
  Fact& w = log[nth_fact_index(log, "tight.skew.witness")];
  w.data["point"][0] = exact_string(Rational(parse_rational(w.data["point"][0]) + Rational(1, 1024)));
  auto [id, what] = rejection(log);
  EXPECT_EQ(id, w.id);
  EXPECT_NE(what.find("not on the hemisphere"), std::string::npos) << what;

  std::vector<Fact> log2 = honest_log();
  Fact& w2 = log2[nth_fact_index(log2, "tight.skew.witness", 1)];
  w2.data["value"] = exact_string(Rational(parse_rational(w2.data["value"]) * Rational(11, 10)));
  EXPECT_EQ(rejection(log2).first, w2.id);

  std::vector<Fact> log3 = honest_log();  // the point is right, the state it names is not
  Fact& w3 = log3[nth_fact_index(log3, "tight.skew.witness")];
  ASSERT_TRUE(w3.data["x"].is_array());
  w3.data["x"][0] = exact_string(Rational(parse_rational(w3.data["x"][0]) + 1));
  EXPECT_EQ(rejection(log3).first, w3.id);
}

TEST(SkewTightLog, AnotherBetaInTheSpecIsRejectedAtTheFirstFactItBreaks) {
  std::vector<Fact> log = honest_log();
  log[0].data["beta"] = "1/2";  // a valid spec, but not the loop the leaves bound
  auto [id, what] = rejection(log);
  EXPECT_NE(id, "");
  EXPECT_NE(id, "tight.skew.spec");
  EXPECT_EQ(id.rfind("tight.skew.leaf", 0), 0u) << id << ": " << what;
}

// The checker derives U^(0..p) from a spec of a few hundred bytes: it refuses, at the spec,
// an order above its limit, and a U^(j) whose derivation would form too many term products,
// before deriving it; at the limit it derives them and fails only where the leaves are missing.
TEST(SkewTightLog, ASpecAskingForMoreThanTheCheckersLimitsIsRefusedAtTheSpec) {
  auto spec_only = [](int n, int p) {
    std::vector<Fact> log{honest_log()[0]};
    json& d = log[0].data;
    json A = json::array(), b = json::array();
    for (int i = 0; i < n; ++i) {
      json row = json::array();
      for (int k = 0; k < n; ++k) row.push_back(k == (i ^ 1) ? std::to_string(i % 2 ? -(i / 2 + 1) : i / 2 + 1) : "0");
      A.push_back(row);
      b.push_back(i % 2 ? "1" : "0");
    }
    d["n"] = n;
    d["p"] = p;
    d["A"] = A;  // rotations of frequencies 1..n/2, each driven: skew-symmetric and controllable
    d["b"] = b;
    d["R"] = json(std::vector<std::string>(static_cast<std::size_t>(p + 1), "2"));
    return rejection(log);
  };
  auto [id17, what17] = spec_only(2, 17);
  EXPECT_EQ(id17, "tight.skew.spec");
  EXPECT_NE(what17.find("above this checker's limit of 16"), std::string::npos) << what17;
  auto [id16, what16] = spec_only(2, 16);
  EXPECT_NE(id16, "tight.skew.spec") << what16;  // derived, then the missing domain fails
  auto [id32, what32] = spec_only(32, 4);
  EXPECT_EQ(id32, "tight.skew.spec");
  EXPECT_NE(what32.find("would take more term products"), std::string::npos) << what32;
}

TEST(SkewTightLog, ALeafFalselyClaimedEmptyIsRejectedAtTheLeaf) {
  std::vector<Fact> log = honest_log();
  Fact& leaf = log[nth_fact_index(log, "tight.skew.leaf", 1, [](const Fact& f) { return !claimed_empty(f); })];
  leaf.data["empty"] = true;
  leaf.data["enclosure"] = json::array({"0", "0"});
  auto [id, what] = rejection(log);
  EXPECT_EQ(id, leaf.id);
  EXPECT_NE(what.find("claimed empty"), std::string::npos) << what;
}

// A leaf's claim is about its box's points of the hemisphere: a box without any holds every
// enclosure, marked empty or not; a box that has some must contain the checker's enclosure, even
// with the mark set (previous test).
TEST(SkewTightLog, ABoxOffTheHemisphereHoldsAnyClaimMarkedEmptyOrNot) {
  std::vector<Fact> log = honest_log();
  Fact& leaf = log[nth_fact_index(log, "tight.skew.leaf", 0, claimed_empty)];
  leaf.data.erase("empty");
  leaf.data["enclosure"] = json::array({"1/1000", "1/500"});  // excludes 0, the honest claim: no point of H is here
  restate(leaf);
  const check::CheckResult r = check::check_log(log);
  EXPECT_TRUE(r.ok) << (r.failure ? r.failure->id + ": " + r.failure->what : "");
}

TEST(SkewTightLog, ALoweredBoundOrAFlippedStatusIsRejectedAtTheBound) {
  std::vector<Fact> log = honest_log();
  Fact& b = log[nth_fact_index(log, "tight.skew.bound")];
  b.data["upper"] = exact_string(Rational(parse_rational(b.data["upper"]) / 2));
  EXPECT_EQ(rejection(log).first, b.id);
  std::vector<Fact> log2 = honest_log();
  Fact& b2 = log2[nth_fact_index(log2, "tight.skew.bound", 1)];
  b2.data["status"] = "VIOLATED";
  EXPECT_EQ(rejection(log2).first, b2.id);
}

TEST(SkewTightLog, TheCommandExitsOneAndNamesTheTamperedFact) {
  std::vector<Fact> log = honest_log();
  Fact& leaf = log[nth_fact_index(log, "tight.skew.leaf", 0, [](const Fact& f) { return !claimed_empty(f); })];
  leaf.data["enclosure"] = json::array({"0", "0"});
  std::string bad = temp_path("tampered");
  write_log(bad, log);
  RunResult r = run_pbound("check " + bad + " --json", 120);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(json::parse(r.out)["failure"]["id"], leaf.id);
}

TEST(SkewTightLog, TwoShardsCombineToTheOneRunBoundWithinTheGapAndOneAloneCoversItsSlab) {
  const double gap = 0.05;
  std::string parts[2];
  for (int k = 1; k <= 2; ++k) {
    parts[k - 1] = temp_path("shard" + std::to_string(k));
    RunResult c = run_pbound("certify " + oscillator() + " --tight --gap 0.05 --shard " + std::to_string(k) + "/2 --proof-log " + parts[k - 1], 120);
    ASSERT_EQ(c.exit_code, 0) << c.out;
  }
  std::string whole = temp_path("whole");
  ASSERT_EQ(run_pbound("certify " + oscillator() + " --tight --gap 0.05 --proof-log " + whole, 120).exit_code, 0);
  RunResult one = run_pbound("check " + whole + " --json", 120);
  ASSERT_EQ(one.exit_code, 0) << one.out;
  json single = json::parse(one.out)["claims"]["orders"];
  RunResult both = run_pbound("check " + parts[0] + " " + parts[1] + " --json", 120);
  ASSERT_EQ(both.exit_code, 0) << both.out;
  json combined = json::parse(both.out)["combined"];
  ASSERT_EQ(combined.size(), single.size()) << both.out;
  for (std::size_t i = 0; i < combined.size(); ++i) {
    Rational cu = parse_rational(combined[i]["upper"]), cl = parse_rational(combined[i]["lower"]);
    Rational su = parse_rational(single[i]["upper"]), sl = parse_rational(single[i]["lower"]);
    EXPECT_EQ(combined[i]["status"], single[i]["status"]);
    // Both bracket the same sup: each lower bound is below each upper bound, within the gap.
    EXPECT_LE(cl, su);
    EXPECT_LE(sl, cu);
    EXPECT_LE(abs_q(Rational(cu - su)), Rational(gap) * su);
  }
  RunResult alone = run_pbound("check " + parts[0], 120);
  EXPECT_EQ(alone.exit_code, 0) << alone.out;
  EXPECT_NE(alone.out.find("its slab only"), std::string::npos) << alone.out;
  RunResult twice = run_pbound("check " + parts[1] + " " + parts[1], 120);
  EXPECT_EQ(twice.exit_code, 1) << twice.out;
}

TEST(SkewTightLog, AFourDimensionalLogWithUndecidedOrdersPassesAndAnUndecidedOrderCannotBeClaimedCertified) {
  std::string path = temp_path("two_frequencies");
  RunResult c = run_pbound("certify " + source_path("examples/skew_two_frequencies.json") +
                               " --tight --gap 0.5 --max-boxes 400 --proof-log " + path, 120);
  ASSERT_EQ(c.exit_code, 0) << c.out;
  std::vector<Fact> log = read_log(path);
  EXPECT_EQ(rejection(log).first, "");
  Fact& b = log[nth_fact_index(log, "tight.skew.bound", 0, [](const Fact& f) { return f.data["status"] == "UNDECIDED"; })];
  b.data["status"] = "CERTIFIED";
  EXPECT_EQ(rejection(log).first, b.id);
}

// --- the checker's pieces for q > 1 -------------------------------------------------------

// alpha = 3/4: 2 alpha - 1 = 1/2, so q = 2 and m = 1 (the hemisphere |w|^2 + tau^4 = 1).
SkewCertificate quartic_hemisphere_oscillator() {
  json spec = load_example("harmonic_oscillator");
  spec["alpha"] = "3/4";
  return skew_certificate(parse_skew_problem(spec));
}

TEST(SkewTightCheckerQ2, TheWitnessCheckUsesTauToThe2qAndTheProducersPolynomialAgrees) {
  SkewCertificate cert = quartic_hemisphere_oscillator();
  ASSERT_EQ(cert.field.q, 2);
  const Rational beta = cert.beta_used;
  std::vector<Fact> spec = tight_skew_facts(cert, beta, TightRequest{}, {});
  ASSERT_EQ(spec.size(), 1u);
  auto rules = check::tight_skew_rule_checkers();
  check::Earlier earlier;
  rules.at("tight.skew.spec")(spec[0], earlier);  // derives U^(0..p) with the checker's own code
  earlier.add(spec[0]);
  // (1/9)^2 + (8/9)^2 + (2/3)^4 = 1: a rational point of the quartic hemisphere.
  std::vector<Rational> point = {q(1, 9), q(8, 9), q(2, 3)};
  for (int j = 0; j <= cert.problem.p; ++j) {
    Rational s = point[2] * point[2];  // tau^q
    Fact w{"tight.skew.witness[" + std::to_string(j) + "]", "tight.skew.witness", {"tight.skew.spec"},
           {{"order", j},
            {"point", {exact_string(point[0]), exact_string(point[1]), exact_string(point[2])}},
            {"x", {exact_string(Rational(point[0] / s)), exact_string(Rational(point[1] / s))}},
            {"value", exact_string(cert.U[j](point, beta))}}};
    EXPECT_NO_THROW(rules.at("tight.skew.witness")(w, earlier)) << "order " << j;
    Fact off = w;  // on the round hemisphere |w|^2 + tau^2 = 1, not on the quartic one
    off.data["point"] = {"3/5", "0", "4/5"};
    EXPECT_THROW(rules.at("tight.skew.witness")(off, earlier), check::Mismatch);
  }
}

TEST(SkewTightCheckerQ2, TheEmptinessTestIsExactForTauToThe2q) {
  // The point (1/9, 8/9, 2/3) is on |w|^2 + tau^4 = 1, so no box around it misses; with q = 1
  // |w|^2 + tau^2 = 65/81 + 4/9 > 1 there, and a small box around it misses the round hemisphere.
  std::vector<Rational> lo = {q(1, 9) - q(1, 1000), q(8, 9) - q(1, 1000), q(2, 3) - q(1, 1000)};
  std::vector<Rational> hi = {q(1, 9) + q(1, 1000), q(8, 9) + q(1, 1000), q(2, 3) + q(1, 1000)};
  EXPECT_FALSE(check::misses_hemisphere(lo, hi, 2));
  EXPECT_TRUE(check::misses_hemisphere(lo, hi, 1));
  // A box touching the hemisphere at a single corner does not miss it.
  EXPECT_FALSE(check::misses_hemisphere({q(1), q(0), q(0)}, {q(2), q(1, 2), q(1, 2)}, 2));
  EXPECT_TRUE(check::misses_hemisphere({q(1, 10), q(1, 10), q(0)}, {q(1, 5), q(1, 5), q(1, 2)}, 2));
}

TEST(SkewTightCheckerQ2, BoxEnclosuresContainTheExactValuesAtPointsOfTheBox) {
  SkewCertificate cert = quartic_hemisphere_oscillator();
  std::mt19937 rng(11);
  for (int j = 0; j <= cert.problem.p; ++j) {
    check::BoxPolynomial P(cert.U[j], cert.beta_used);
    for (int t = 0; t < 200; ++t) {
      std::vector<Rational> lo(3), hi(3), v(3);
      for (int i = 0; i < 3; ++i) {
        Rational a = random_rational(rng, 1000, 1000) / 1000, w = Rational(std::uniform_int_distribution<int>(1, 64)(rng), 256);
        if (i == 2) a = abs_q(a);
        lo[i] = a, hi[i] = a + w;
        v[i] = a + w * Rational(std::uniform_int_distribution<int>(0, 16)(rng), 16);
      }
      check::DInterval e = P.enclose(lo, hi);
      Rational exact = cert.U[j](v, cert.beta_used);
      EXPECT_LE(e.lo.exact(), exact) << "order " << j << " box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi) << " point " << pbound::testing::text_of(v);
      EXPECT_GE(e.hi.exact(), exact) << "order " << j << " box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi) << " point " << pbound::testing::text_of(v);
    }
  }
}

}  // namespace
}  // namespace pbound

namespace pbound {
namespace {
using namespace pbound::testing;
using nlohmann::json;

// The leaves record the box their enclosure is of, narrowed to the hemisphere; the log passes
// (both orders CERTIFIED, above). A recorded box that leaves out a point of H in the leaf's box
// (an end moved past the point of the witness), lies outside the leaf's box, or comes with one end
// only is rejected at that leaf.
TEST(SkewTightLog, ANarrowedBoxThatLeavesOutAPointOfTheHemisphereIsRejectedAtItsLeaf) {
  const std::vector<Fact>& log = honest_log();
  const auto narrowed = [](const Fact& f) { return f.rule == "tight.skew.leaf" && f.data.contains("narrowed_lo"); };
  ASSERT_GT(std::count_if(log.begin(), log.end(), narrowed), 0);
  // The witness's point lies in some leaf of its order: move that leaf's narrowed lower end in tau
  // (or its box's, when it records none) just above the point's tau.
  const Fact* witness = nullptr;
  for (const Fact& f : log)
    if (f.rule == "tight.skew.witness" && f.data["point"].is_array() && !witness) witness = &f;
  ASSERT_NE(witness, nullptr);
  const std::size_t N = witness->data["point"].size();
  const Rational tau = parse_rational(witness->data["point"][N - 1]);
  ASSERT_GT(tau, 0);
  bool moved = false;
  for (std::size_t i = 0; i < log.size() && !moved; ++i) {
    const Fact& f = log[i];
    if (f.rule != "tight.skew.leaf" || f.data["order"] != witness->data["order"] || claimed_empty(f)) continue;
    bool holds = true;
    for (std::size_t k = 0; k < N; ++k) {
      const Rational x = parse_rational(witness->data["point"][k]);
      holds = holds && parse_rational(f.data["lo"][k]) <= x && x <= parse_rational(f.data["hi"][k]);
    }
    if (!holds) continue;
    std::vector<Fact> forged = log;
    json& d = forged[i].data;
    if (!d.contains("narrowed_lo")) d["narrowed_lo"] = d["lo"], d["narrowed_hi"] = d["hi"];
    const Rational top = parse_rational(d["narrowed_hi"][N - 1]);
    if (!(tau < top)) continue;
    d["narrowed_lo"][N - 1] = exact_string(Rational((tau + top) / 2));
    restate(forged[i]);
    const auto [id, what] = rejection(forged);
    EXPECT_EQ(id, f.id) << what;
    EXPECT_NE(what.find("meets the hemisphere"), std::string::npos) << what;
    moved = true;
  }
  EXPECT_TRUE(moved);

  const std::size_t i = nth_fact_index(log, "tight.skew.leaf", 0, narrowed);
  std::vector<Fact> outside = log;
  outside[i].data["narrowed_hi"][0] = exact_string(Rational(parse_rational(log[i].data["hi"][0]) + 1));
  restate(outside[i]);
  auto [id, what] = rejection(outside);
  EXPECT_EQ(id, log[i].id);
  EXPECT_NE(what.find("not inside the leaf's box"), std::string::npos) << what;

  std::vector<Fact> one_end = log;
  one_end[i].data.erase("narrowed_hi");
  restate(one_end[i]);
  EXPECT_EQ(rejection(one_end).first, log[i].id);

  // On a box off the hemisphere too: a leaf claimed empty records none, and one not claimed empty
  // has its narrowed box checked all the same.
  const std::size_t e = nth_fact_index(log, "tight.skew.leaf", 0, claimed_empty);
  std::vector<Fact> empty_with_box = log;
  empty_with_box[e].data["narrowed_lo"] = log[e].data["lo"];
  empty_with_box[e].data["narrowed_hi"] = log[e].data["hi"];
  restate(empty_with_box[e]);
  const auto [eid, ewhat] = rejection(empty_with_box);
  EXPECT_EQ(eid, log[e].id);
  EXPECT_NE(ewhat.find("records no narrowed box"), std::string::npos) << ewhat;
  std::vector<Fact> inverted = log;
  inverted[e].data.erase("empty");
  inverted[e].data["narrowed_lo"] = log[e].data["hi"];
  inverted[e].data["narrowed_hi"] = log[e].data["lo"];
  restate(inverted[e]);
  const auto [iid, iwhat] = rejection(inverted);
  EXPECT_EQ(iid, log[e].id);
  EXPECT_NE(iwhat.find("not inside the leaf's box"), std::string::npos) << iwhat;
}

// The same property for the narrowing as the search computes it (optimize/tight_skew.h), for
// q = 1, 2, 3, with and without a metric: every exact point of H in a random box stays in the
// narrowed box (tau^q = s compared exactly), each slab it cuts off, closed, misses H by the
// checker's exact test, and it narrows as far as the checker's exact contraction, up to rounding.
TEST(HemisphereContraction, TheSearchsNarrowedBoxKeepsEveryPointAndItsCutOffSlabsMissTheHemisphere) {
  std::mt19937 rng(20261226);
  auto width = [&] { return static_cast<double>(rng() % 17) / 64; };
  int cut = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const HemispherePoint h = random_hemisphere_point(rng);
    const std::size_t n = h.n;
    const int q = h.q;
    const std::vector<Rational>& metric = h.metric;
    const Rational& s = h.s;
    std::vector<Rational> v = h.w;
    v.push_back(Rational(std::pow(s.get_d(), 1.0 / q)));  // near tau; the box's tau ends are checked exactly below
    std::vector<double> lo(n + 1), hi(n + 1);
    for (std::size_t i = 0; i <= n; ++i) {
      lo[i] = std::nextafter(std::nextafter(v[i].get_d() - width(), -HUGE_VAL), -HUGE_VAL);
      hi[i] = std::nextafter(std::nextafter(v[i].get_d() + width(), HUGE_VAL), HUGE_VAL);
    }
    lo[n] = std::max(lo[n], 0.0);
    const auto qq = static_cast<unsigned long>(q);
    if (!(power(Rational(lo[n]), qq) <= s && s <= power(Rational(hi[n]), qq))) continue;  // tau itself outside
    std::vector<Interval> D;
    for (std::size_t i = 0; i < n; ++i) D.push_back(Interval::enclose(metric.empty() ? Rational(1) : metric[i]));
    const auto N = narrow_to_hemisphere(lo, hi, q, D);
    std::string inputs = "trial " + std::to_string(trial) + ", q = " + std::to_string(q) + ", box";
    for (std::size_t i = 0; i <= n; ++i) inputs += " [" + std::to_string(lo[i]) + ", " + std::to_string(hi[i]) + "]";
    ASSERT_TRUE(N.has_value()) << inputs;
    std::vector<Rational> L(lo.begin(), lo.end()), H(hi.begin(), hi.end()), cl = L, ch = H;
    ASSERT_TRUE(check::contract_to_hemisphere(cl, ch, q, metric)) << inputs;
    for (std::size_t i = 0; i <= n; ++i) {
      const Rational a = N->first[i], b = N->second[i];
      ASSERT_TRUE(Rational(lo[i]) <= a && a <= b && b <= Rational(hi[i])) << inputs << ", coordinate " << i;
      if (i < n) ASSERT_TRUE(a <= v[i] && v[i] <= b) << inputs << ", w_" << i + 1 << " cut off";
      else ASSERT_TRUE(power(a, qq) <= s && s <= power(b, qq)) << inputs << ", tau cut off";
      // Compared through the monotone x -> sign(x) |x|^k of the coordinate's term (k = 2, or 2q for
      // tau): the roots are steep near 0, where a rounding of the root's argument moves them far.
      const unsigned long k = i < n ? 2 : 2 * qq;
      auto term = [&](const Rational& x) { return x < 0 ? Rational(-power(x, k)) : power(x, k); };
      EXPECT_LE(Rational(term(cl[i]) - term(a)).get_d(), 1e-9) << inputs << ": the search narrows less than the checker from below, coordinate " << i;
      EXPECT_LE(Rational(term(b) - term(ch[i])).get_d(), 1e-9) << inputs << ": the search narrows less than the checker from above, coordinate " << i;
      std::vector<Rational> below = H, above = L;
      below[i] = a;
      above[i] = b;
      if (a > Rational(lo[i])) {
        EXPECT_TRUE(check::misses_hemisphere(L, below, q, metric)) << inputs << ", below, coordinate " << i;
        ++cut;
      }
      if (b < Rational(hi[i])) {
        EXPECT_TRUE(check::misses_hemisphere(above, H, q, metric)) << inputs << ", above, coordinate " << i;
        ++cut;
      }
    }
  }
  EXPECT_GT(cut, 500);
}
}  // namespace
}  // namespace pbound
