// The checker of tight certificates (check/tight_rules.cpp, check/tight_cover.h) on proof logs
// written by `pbound certify --tight --proof-log`: an honest log passes, and each tampering
// (a dropped leaf, a shrunk enclosure, a moved box edge, a changed witness, a raised claim)
// is caught; shards are combined only when their slabs tile the domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <optional>
#include <tuple>

#include "check/chain_jets.h"
#include "check/chain_leaf.h"
#include "check/checker.h"
#include "check/dyadic_interval.h"
#include "check/tight_cover.h"
#include "forge.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;

std::vector<Fact> read_log(const std::string& path) { return read_log_file(path); }

// The checker's answer: nullopt when the log passes, else "id: what" of the first failing fact.
std::optional<std::string> failure(const std::vector<Fact>& facts) {
  const check::CheckResult r = check::check_log(facts);
  if (r.ok) return std::nullopt;
  return r.failure->id + ": " + r.failure->what;
}

const std::vector<Fact>& honest_log() {
  static const std::vector<Fact> log = read_log(
      shared_proof_log("tight_triple_integrator_coarse", source_path("examples/triple_integrator.json") + " --tight --gap 0.5 --max-boxes 600"));
  return log;
}

std::size_t index_of(const std::vector<Fact>& log, const std::string& rule, int nth = 0) {
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i].rule == rule && nth-- == 0) return i;
  return log.size();
}

TEST(TightChecker, AnHonestLogPasses) {
  ASSERT_GT(honest_log().size(), 10u);
  EXPECT_EQ(failure(honest_log()), std::nullopt);
}

// Every forgery below is restated (forge.h) so that its statement says what its data say: the
// checker must reject it at the fact the defect is in, for that defect, not at the statement.
TEST(TightChecker, ADroppedLeafIsRejectedAtItsBoundForTheTreesLeaves) {
  std::vector<Fact> log = honest_log();
  std::size_t i = index_of(log, "tight.leaf", 3);
  const std::string id = log[i].id;
  log.erase(log.begin() + static_cast<long>(i));
  std::string bound_id;
  for (auto& f : log) {
    const auto n = f.cites.size();
    f.cites.erase(std::remove(f.cites.begin(), f.cites.end(), id), f.cites.end());
    if (f.cites.size() != n) bound_id = f.id;
  }
  ASSERT_FALSE(bound_id.empty()) << "no fact cited " << id;
  const auto [fid, what] = rejection(log);
  EXPECT_EQ(fid, bound_id) << what;
  // The replay pairs the tree's leaves with the cited ones in order: the next leaf is then at
  // the dropped one's place, or the tree has a leaf more.
  EXPECT_TRUE(what.find("the tree and the cited leaves differ") != std::string::npos ||
              what.find("its box is not the tree's leaf box") != std::string::npos)
      << what;
}

TEST(TightChecker, AShrunkEnclosureIsCaught) {
  std::vector<Fact> log = honest_log();
  Fact& leaf = log[index_of(log, "tight.leaf", 5)];
  shrink_enclosure_to_lower_half(leaf);
  auto f = failure(log);
  ASSERT_NE(f, std::nullopt);
  EXPECT_NE(f->find("does not contain"), std::string::npos) << *f;
}

// The leaf's box then covers less than the tree's leaf box: the bound that cites it fails.
TEST(TightChecker, AMovedBoxEdgeIsRejectedAtTheBoundThatCitesTheLeaf) {
  std::vector<Fact> log = honest_log();
  Fact& leaf = log[index_of(log, "tight.leaf", 2)];
  Rational lo = parse_rational(leaf.data["lo"][0]), hi = parse_rational(leaf.data["hi"][0]);
  leaf.data["hi"][0] = exact_string(Rational((lo + hi) / 2));
  const std::string leaf_id = leaf.id;
  std::string bound_id;
  for (const auto& f : log)
    if (f.rule == "tight.bound" && std::find(f.cites.begin(), f.cites.end(), leaf_id) != f.cites.end()) bound_id = f.id;
  ASSERT_FALSE(bound_id.empty());
  const auto [fid, what] = rejection(log);
  EXPECT_EQ(fid, bound_id) << what;
  EXPECT_NE(what.find(leaf_id + ": its box is not the tree's leaf box"), std::string::npos) << what;
}

TEST(TightChecker, AChangedWitnessValueOrPointIsRejectedAtTheWitness) {
  std::vector<Fact> log = honest_log();
  Fact& w = log[index_of(log, "tight.witness")];
  const std::string wid = w.id;
  Rational v = parse_rational(w.data["value"]);
  w.data["value"] = exact_string(Rational(v * Rational(11, 10)));
  auto [fid, what] = rejection(log);
  EXPECT_EQ(fid, wid) << what;
  EXPECT_NE(what.find("U^(j) at the witness is " + exact_string(v)), std::string::npos) << what;
  std::vector<Fact> log2 = honest_log();
  Fact& w2 = log2[index_of(log2, "tight.witness")];
  w2.data["w"][0] = exact_string(Rational(parse_rational(w2.data["w"][0]) + Rational(1, 1024)));
  std::tie(fid, what) = rejection(log2);
  EXPECT_EQ(fid, wid) << what;
}

TEST(TightChecker, ALoweredBoundOrAFalseVerdictIsRejectedAtTheBoundForThatDefect) {
  std::vector<Fact> log = honest_log();
  Fact& b = log[index_of(log, "tight.bound")];
  const Rational upper = parse_rational(b.data["upper"]);
  b.data["upper"] = exact_string(Rational(upper / 2));
  auto [fid, what] = rejection(log);
  EXPECT_EQ(fid, b.id) << what;
  EXPECT_NE(what.find("upper is not the max over the leaves, " + exact_string(upper)), std::string::npos) << what;
  // Each order's status replaced by each of the two others: rejected at its bound, which names
  // the status its bracket and R_j give.
  for (int order = 0; order < 2; ++order) {
    const Fact& honest = honest_log()[index_of(honest_log(), "tight.bound", order)];
    const std::string status = honest.data["status"];
    for (const char* forged : {"CERTIFIED", "VIOLATED", "UNDECIDED"}) {
      if (status == forged) continue;
      std::vector<Fact> log3 = honest_log();
      log3[index_of(log3, "tight.bound", order)].data["status"] = forged;
      std::tie(fid, what) = rejection(log3);
      EXPECT_EQ(fid, honest.id) << status << " -> " << forged << ": " << what;
      EXPECT_NE(what.find("the status should be " + status), std::string::npos) << status << " -> " << forged << ": " << what;
    }
  }
}

// The bound's replay of its tree, one defect at a time (each restated): rejected at the bound,
// for that defect. The honest log's trees start with a mirror split: [k, 0], "M", ...; its R_2
// is 18.
TEST(TightChecker, EachDefectOfABoundsTreeOrCitationsIsRejectedAtTheBoundForIt) {
  using Edit = std::function<void(std::vector<Fact>&, Fact&)>;
  auto bound_of = [](std::vector<Fact>& log, int order) -> Fact& { return log[nth_fact_index(log, "tight.bound", order - 1)]; };
  const std::vector<std::pair<std::string, Edit>> defects = {
      {"a split point outside its box",
       [](std::vector<Fact>&, Fact& b) {
         for (auto& node : b.data["tree"])
           if (node.is_array() && node[1] != "0") {  // a split at the box's end: the child's ends
             node[1] = "3";                          // are within +-3 (the domain's |w_i| <= 2 box)
             return;
           }
       }},
      {"split along a missing coordinate", [](std::vector<Fact>&, Fact& b) { b.data["tree"][2][0] = 3; }},
      {"a mirror leaf needs the root split at 0", [](std::vector<Fact>&, Fact& b) { b.data["tree"][0][1] = "1/2"; }},
      {"the tree ends early", [](std::vector<Fact>&, Fact& b) { b.data["tree"].erase(b.data["tree"].size() - 1); }},
      {"the tree and the cited leaves differ", [](std::vector<Fact>&, Fact& b) { b.data["tree"].push_back("L"); }},
      {"a leaf of another order",
       [&](std::vector<Fact>& log, Fact& b) { b.cites[1] = log[nth_fact_index(log, "tight.leaf", 0, [](const Fact& f) { return f.data["order"] == 1; })].id; }},
      {"no witness cited", [](std::vector<Fact>&, Fact& b) { b.cites.pop_back(); }},
      {"the witness is of another order", [](std::vector<Fact>&, Fact& b) { b.cites.back() = "tight.witness[1]"; }},
      {"R_j differs from the spec", [](std::vector<Fact>&, Fact& b) { b.data["R"] = "21"; }},
  };
  for (const auto& [why, edit] : defects) {
    std::vector<Fact> log = honest_log();
    Fact& b = bound_of(log, 2);  // U'': the facts of order 1 come before it
    ASSERT_EQ(b.data["tree"][1], "M");
    ASSERT_EQ(b.cites.back(), "tight.witness[2]");
    edit(log, b);
    const auto [fid, what] = rejection(log);
    EXPECT_EQ(fid, "tight.bound[2]") << why << ": " << what;
    EXPECT_NE(what.find(why), std::string::npos) << why << ": " << what;
  }
}

TEST(TightChecker, DyadicArithmeticEnclosesExactResults) {
  std::mt19937 rng(3);
  for (int t = 0; t < 2000; ++t) {
    Rational a = random_rational(rng, 1L << 40, 1L << 20), b = random_rational(rng, 1000, 1L << 30);
    if (t % 3 == 0) b *= Rational(1, 1L << 50);  // very different magnitudes
    check::DInterval A = check::DInterval::from(a), B = check::DInterval::from(b);
    using Case = std::pair<check::DInterval, Rational>;
    for (const auto& [r, e] : {Case{A + B, a + b}, Case{A - B, a - b}, Case{A * B, a * b}}) {
      EXPECT_LE(r.lo.exact(), Rational(e)) << "a = " << a << ", b = " << b << ", exact " << e;
      EXPECT_GE(r.hi.exact(), Rational(e)) << "a = " << a << ", b = " << b << ", exact " << e;
      EXPECT_LE(Rational(r.hi.exact() - r.lo.exact()), abs_q(Rational(e)) * Rational(1, 1L << 58) + Rational(1, 1L << 62))
          << "a = " << a << ", b = " << b << ", exact " << e;
    }
  }
}

// Sums of exact dyadics whose exponents differ by 40 to 120 bits (beyond 64, the smaller one
// only moves the larger's last unit, up or down as its sign asks): each end of the sum is on
// its side of the exact sum and within one unit of the 62-bit mantissa of it.
TEST(TightChecker, DyadicSumsOfVeryDifferentMagnitudesRoundEachEndOutward) {
  std::mt19937_64 rng(31);
  auto dyadic = [&](long exponent) {
    const long long m = static_cast<long long>(rng() >> 2) * (rng() % 2 ? 1 : -1);  // up to 62 bits, a sign
    Rational r{Integer(std::to_string(m))};
    if (exponent >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(exponent));
    else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(-exponent));
    return r;
  };
  for (int t = 0; t < 4000; ++t) {
    const long e1 = static_cast<long>(rng() % 200) - 100, e2 = e1 - 40 - static_cast<long>(rng() % 81);
    const Rational a = dyadic(e1), b = dyadic(e2);
    const check::DInterval A = check::DInterval::from(a), B = check::DInterval::from(b);
    ASSERT_EQ(A.lo.exact(), a);
    ASSERT_EQ(B.hi.exact(), b);
    using Case = std::pair<check::DInterval, Rational>;
    for (const auto& [r, e] : {Case{A + B, a + b}, Case{B + A, a + b}, Case{A - B, a - b}}) {
      EXPECT_LE(r.lo.exact(), e) << "a = " << a << ", b = " << b;
      EXPECT_GE(r.hi.exact(), e) << "a = " << a << ", b = " << b;
      EXPECT_LE(Rational(r.hi.exact() - r.lo.exact()), abs_q(e) * Rational(1, Integer(1) << 60)) << "a = " << a << ", b = " << b;
    }
  }
}

// The checker's enclosure (mean-value forms at the midpoint over the box and on monotone faces
// at Baumann's centers, joined with the natural extension) contains F_j in exact rationals at random rational points of
// random boxes, boxes that straddle the saturations' breakpoints included.
TEST(TightChecker, TheCheckersEnclosureContainsExactValuesAtRationalPointsOfTheBox) {
  const Fact& spec = honest_log()[index_of(honest_log(), "tight.spec")];
  check::CheckChain c = check::chain_from_spec(spec.data);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.2, 2.2), width(0.001, 0.6);
  std::vector<Rational> x;
  for (int j = 1; j <= c.p; ++j)
    for (int trial = 0; trial < 25; ++trial) {
      std::vector<Rational> lo(c.n), hi(c.n), w(c.n);
      for (int i = 0; i < c.n; ++i) {
        double a = u(rng);
        lo[i] = Rational(a);
        hi[i] = Rational(a + width(rng));
      }
      check::DInterval e = check::enclose_chain(c, j, lo, hi);
      for (int k = 0; k < 4; ++k) {
        for (int i = 0; i < c.n; ++i) {
          Rational t = random_rational(rng, 1000, 1000);
          t = t < 0 ? Rational(-t) : t;
          while (t > 1) t /= 2;
          w[i] = lo[i] + t * (hi[i] - lo[i]);
        }
        Rational v = check::exact_chain(c, j, w, x);
        EXPECT_LE(e.lo.exact(), v) << "order " << j << " box " << text_of(lo) << " to " << text_of(hi) << " point " << text_of(w);
        EXPECT_GE(e.hi.exact(), v) << "order " << j << " box " << text_of(lo) << " to " << text_of(hi) << " point " << text_of(w);
      }
    }
}

// The producer's enclosures (forms on monotone faces at Baumann's centers) are never wider
// than the checker's, which is intersected with the first-order form at the midpoint over the
// box, by more than the slack: the faces and the optimal centers never lose against the
// midpoint form (exact arithmetic: Baumann's theorem and inclusion; here up to rounding).
TEST(TightChecker, TheProducersEnclosuresAreNoWiderThanTheMidpointFormBeyondRounding) {
  const std::vector<Fact>& log = honest_log();
  check::CheckChain c = check::chain_from_spec(log[index_of(log, "tight.spec")].data);
  int leaves = 0;
  for (const Fact& f : log) {
    if (f.rule != "tight.leaf") continue;
    std::vector<Rational> lo, hi;
    for (const auto& v : f.data["lo"]) lo.push_back(parse_rational(v));
    for (const auto& v : f.data["hi"]) hi.push_back(parse_rational(v));
    check::DInterval mine = check::enclose_chain(c, f.data["order"].get<int>(), lo, hi);
    Rational a = parse_rational(f.data["enclosure"][0]), b = parse_rational(f.data["enclosure"][1]);
    Rational mag = abs_q(a) > abs_q(b) ? abs_q(a) : abs_q(b);
    Rational slack = mag * Rational(1, 1L << 28) + Rational(1, 1L << 60);
    EXPECT_LE(Rational(b - a), Rational(mine.hi.exact() - mine.lo.exact() + slack)) << f.id;
    ++leaves;
  }
  EXPECT_GT(leaves, 100);
}

// A leaf's claim is about every point of its box, so the checker may prove it piece by piece: a
// true claim narrower than the checker's enclosure of the whole box (the union of its
// enclosures of the two halves) is accepted; a claim above U^(j) at the box's centre is not.
TEST(TightChecker, ATrueClaimNarrowerThanTheWholeBoxEnclosureIsAcceptedAndAFalseOneIsNot) {
  const std::vector<Fact>& log = honest_log();
  check::CheckChain c = check::chain_from_spec(log[index_of(log, "tight.spec")].data);
  int narrowed = 0;
  for (std::size_t i = 0; i < log.size() && narrowed < 3; ++i) {
    const Fact& f = log[i];
    if (f.rule != "tight.leaf") continue;
    const int j = f.data["order"].get<int>();
    const LeafBox box = leaf_box(f);
    const auto [left, right] = halves(box);
    check::DInterval a = check::enclose_chain(c, j, left.lo, left.hi), b = check::enclose_chain(c, j, right.lo, right.hi);
    const Rational u_lo = std::min(a.lo.exact(), b.lo.exact()), u_hi = std::max(a.hi.exact(), b.hi.exact());
    check::DInterval whole = check::enclose_leaf(c, j, box.lo, box.hi, u_lo, u_hi);
    if (u_lo <= whole.lo.exact() && whole.hi.exact() <= u_hi) continue;  // the whole box fits already
    std::vector<Fact> forged = log;
    forged[i].data["enclosure"] = {exact_string(u_lo), exact_string(u_hi)};
    restate(forged[i]);
    EXPECT_EQ(failure(forged), std::nullopt) << f.id;
    std::vector<Rational> x;
    const Rational v = check::exact_chain(c, j, centre(box), x);
    forged = log;
    forged[i].data["enclosure"] = {exact_string(v + abs_q(v) / 1000 + Rational(1, 1L << 40)), exact_string(u_hi + 1)};
    restate(forged[i]);
    auto bad = failure(forged);
    ASSERT_TRUE(bad.has_value()) << f.id;
    EXPECT_EQ(bad->rfind(f.id + ":", 0), 0u) << *bad;
    ++narrowed;
  }
  EXPECT_GT(narrowed, 0);
}

TEST(TightShardCover, ShardsThatTileTheDomainCombineAndAMissingOneIsRefused) {
  std::vector<std::vector<Fact>> logs;
  for (int k = 1; k <= 4; ++k) {
    std::string path = ::testing::TempDir() + "/pbound_shard_" + std::to_string(::getpid()) + "_" + std::to_string(k) + ".jsonl";
    RunResult r = run_pbound("certify " + source_path("examples/triple_integrator.json") + " --tight --gap 0.5 --max-boxes 300 --shard " +
                                 std::to_string(k) + "/4 --proof-log " + path,
                             120);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    logs.push_back(read_log(path));
    EXPECT_EQ(failure(logs.back()), std::nullopt);
  }
  auto combined = check::combine_tight_shards(logs);
  ASSERT_EQ(combined.size(), 2u);
  for (const auto& b : combined) EXPECT_LE(b.lower, b.upper);
  std::vector<std::vector<Fact>> three(logs.begin(), logs.begin() + 3);
  EXPECT_THROW(check::combine_tight_shards(three), check::Mismatch);
  std::vector<std::vector<Fact>> twice = logs;
  twice[3] = logs[2];
  EXPECT_THROW(check::combine_tight_shards(twice), check::Mismatch);
}

}  // namespace
}  // namespace pbound
