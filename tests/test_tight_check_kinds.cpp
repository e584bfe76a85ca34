// The checker's rules for the leaf kinds of tight chain logs beyond the first-order forms
// (docs/tight-bounds.md): second-order Taylor model leaves (check/chain_leaf.h,
// check/dyadic_taylor.h) and the mirror leaf of the odd symmetry (check/tight_tree.h, TightRules::odd_feedback). The
// checker's models contain exact values at rational points, are never wider than the
// producer's claims beyond rounding (so honest logs pass), and a forged leaf of each kind is
// rejected at that fact.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "check/chain_jets.h"
#include "check/chain_leaf.h"
#include "check/checker.h"
#include "check/dyadic_interval.h"
#include "certify/chain_certificate.h"
#include "optimize/tight_chain.h"
#include "proof/emit/tight_facts.h"
#include "catalog/examples.h"
#include "forge.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;

std::vector<Fact> certified_log(const std::string& name, const std::string& args) {
  std::string path = ::testing::TempDir() + "/pbound_kinds_" + name + "_" + std::to_string(::getpid()) + ".jsonl";
  RunResult r = run_pbound("certify " + args + " --tight --quiet --proof-log " + path, 300);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  return read_log_file(path);
}

// The paper's triple integrator at lambda = 6.5 to a 1% gap: leaves of both kinds and a mirror.
const std::vector<Fact>& chain_log() {
  static const std::vector<Fact> log = certified_log("chain", source_path("examples/triple_integrator.json"));
  return log;
}
const std::vector<Fact>& skew_log() {
  static const std::vector<Fact> log = certified_log("skew", source_path("examples/harmonic_oscillator.json") + " --gap 0.2");
  return log;
}

std::vector<Rational> rationals(const nlohmann::json& a) {
  std::vector<Rational> out;
  for (const auto& v : a) out.push_back(parse_rational(v));
  return out;
}

const check::CheckChain& chain() {
  static const check::CheckChain c = check::chain_from_spec(chain_log().front().data);
  return c;
}

// The first failing fact of a log, or "" when it passes.
std::string failing_fact(std::vector<Fact> log) {
  restate(log);  // a forger rewrites the statements too: the log fails only at its mathematics
  check::CheckResult r = check::check_log(log);
  return r.ok ? std::string() : r.failure->id + ": " + r.failure->what;
}

TEST(TightCheckKinds, AnHonestLogWithSecondOrderAndMirrorLeavesPasses) {
  ASSERT_GT(chain_log().size(), 50u);
  EXPECT_EQ(failing_fact(chain_log()), "");
  int mirrors = 0;
  for (const Fact& f : chain_log())
    if (f.rule == "tight.bound" && f.data["tree"][1] == "M") ++mirrors;
  EXPECT_EQ(mirrors, 2);  // both orders search half the box
}

// A random box in one piece per level: each coordinate inside a cell between consecutive
// breakpoints of sigma_i (the pieces of CheckChain::sigma), a face on a breakpoint now and then.
void random_box(std::mt19937& rng, std::vector<Rational>& lo, std::vector<Rational>& hi) {
  std::uniform_real_distribution<double> u(0, 1);
  const check::CheckChain& c = chain();
  lo.assign(c.n, Rational(0));
  hi.assign(c.n, Rational(0));
  for (int i = 0; i < c.n; ++i) {
    std::vector<Rational> ends;
    for (const auto& pc : c.sigma[i])
      if (!pc.from_inf && pc.from >= -2 && pc.from <= 2) ends.push_back(pc.from);
    ends.push_back(Rational(2));
    const std::size_t cell = std::min(ends.size() - 2, static_cast<std::size_t>(u(rng) * (ends.size() - 1)));
    const Rational a = ends[cell], b = ends[cell + 1];
    const Rational w = (b - a) * Rational(1, 1 << static_cast<int>(4 * u(rng)));
    const Rational start = u(rng) < 0.3 ? a : a + (b - a - w) * Rational(static_cast<long>(64 * u(rng)), 64);
    lo[i] = start;
    hi[i] = start + w;
  }
}

TEST(TightCheckKinds, TheCheckersTaylorModelContainsExactValuesOnSinglePieceBoxes) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Rational> x;
  for (int j = 1; j <= chain().p; ++j)
    for (int trial = 0; trial < 30; ++trial) {
      std::vector<Rational> lo, hi;
      random_box(rng, lo, hi);
      auto pieces = check::single_pieces(chain(), lo, hi);
      ASSERT_TRUE(pieces.has_value()) << "trial " << trial;
      check::DInterval e = check::enclose_chain_taylor(chain(), j, lo, hi, *pieces);
      for (int k = 0; k < 5; ++k) {
        std::vector<Rational> w(chain().n);
        for (int i = 0; i < chain().n; ++i)
          w[i] = k == 0 ? lo[i] : k == 1 ? hi[i] : lo[i] + (hi[i] - lo[i]) * Rational(static_cast<long>(1000 * u(rng)), 1000);
        Rational v = check::exact_chain(chain(), j, w, x);
        EXPECT_LE(e.lo.exact(), v) << "order " << j << " trial " << trial << " box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi) << " point " << pbound::testing::text_of(w);
        EXPECT_GE(e.hi.exact(), v) << "order " << j << " trial " << trial << " box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi) << " point " << pbound::testing::text_of(w);
      }
    }
}

TEST(TightCheckKinds, SinglePiecesRefusesABoxAcrossABreakpoint) {
  const std::vector<Rational> lo = {Rational(1, 2), Rational(1, 10), Rational(1, 10)}, hi = {Rational(3, 2), Rational(1, 5), Rational(1, 5)};
  EXPECT_FALSE(check::single_pieces(chain(), lo, hi).has_value());  // w_1 crosses 1
  std::vector<Rational> face = lo;
  face[0] = 1;
  EXPECT_TRUE(check::single_pieces(chain(), face, {Rational(5, 4), hi[1], hi[2]}).has_value());
}

// Honest logs pass because the checker's model, computed with its own (finer) rounding, is never
// wider than the producer's: its range lies in the producer's widened by the 2^-30 of its
// magnitude that every claimed enclosure carries.
TEST(TightCheckKinds, TheCheckersTaylorModelIsNoWiderThanTheProducersBeyondTheSlack) {
  ChainProblem pr = paper_triple_integrator();
  pr.lambda = Rational(13, 2);
  ChainCertificate cert = chain_certificate(pr);
  const check::CheckChain c = check::chain_from_spec(tight_chain_facts(cert, cert.feedback, TightRequest{}, {}).front().data);
  std::mt19937 rng(8);
  int compared = 0;
  for (int j = 1; j <= 2; ++j) {
    ChainTightObjective obj(cert.feedback, saturation_ends(cert), 2, j);
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<Rational> lo, hi;
      random_box(rng, lo, hi);
      std::vector<double> dlo, dhi;
      for (int i = 0; i < 3; ++i) dlo.push_back(lo[i].get_d()), dhi.push_back(hi[i].get_d());
      for (int i = 0; i < 3; ++i) lo[i] = Rational(dlo[i]), hi[i] = Rational(dhi[i]);  // the same (dyadic) box
      auto model = obj.taylor_model(dlo, dhi);
      auto pieces = check::single_pieces(c, lo, hi);
      ASSERT_TRUE(model && pieces);
      const Interval producer = model->range();
      const check::DInterval mine = check::enclose_chain_taylor(c, j, lo, hi, *pieces);
      const double slack = std::ldexp(std::max(std::fabs(producer.lo()), std::fabs(producer.hi())), -30);
      EXPECT_LE(Rational(producer.lo() - slack), mine.lo.exact()) << "order " << j << " trial " << trial << " box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi);
      EXPECT_GE(Rational(producer.hi() + slack), mine.hi.exact()) << "order " << j << " trial " << trial << " box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 80);
}

// Every leaf of the honest log is accepted, and where the first-order forms alone do not fit
// in its claim (a second-order leaf), a claim whose end excludes U^(j) at the box's centre, by
// a thousandth of the enclosure's width, is false and rejected at that leaf.
TEST(TightCheckKinds, AForgedSecondOrderLeafIsRejectedAtThatLeaf) {
  std::vector<Fact> log = chain_log();
  std::size_t forged = log.size();
  for (std::size_t i = 0; i < log.size() && forged == log.size(); ++i) {
    if (log[i].rule != "tight.leaf") continue;
    const int j = log[i].data["order"];
    std::vector<Rational> lo = rationals(log[i].data["lo"]), hi = rationals(log[i].data["hi"]), claim = rationals(log[i].data["enclosure"]);
    check::DInterval first = check::enclose_chain(chain(), j, lo, hi);
    if (claim[0] <= first.lo.exact() && first.hi.exact() <= claim[1]) continue;  // a first-order leaf
    check::DInterval mine = check::enclose_leaf(chain(), j, lo, hi, claim[0], claim[1]);
    ASSERT_TRUE(claim[0] <= mine.lo.exact() && mine.hi.exact() <= claim[1]) << log[i].id;
    const Rational width = mine.hi.exact() - mine.lo.exact();
    const bool upper = abs_q(mine.hi.exact()) >= abs_q(mine.lo.exact());
    std::vector<Rational> centre(lo.size()), x;
    for (std::size_t d = 0; d < lo.size(); ++d) centre[d] = (lo[d] + hi[d]) / 2;
    const Rational v = check::exact_chain(chain(), j, centre, x);
    log[i].data["enclosure"][upper ? 1 : 0] = exact_string(upper ? Rational(v - width / 1000) : Rational(v + width / 1000));
    forged = i;
  }
  ASSERT_LT(forged, log.size()) << "no second-order leaf in the log";
  std::string f = failing_fact(log);
  EXPECT_EQ(f.substr(0, log[forged].id.size()), log[forged].id) << f;
  EXPECT_NE(f.find("does not contain"), std::string::npos) << f;
}

std::size_t first_bound(const std::vector<Fact>& log, const std::string& rule) {
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i].rule == rule) return i;
  return log.size();
}

TEST(TightCheckKinds, AMirrorLeafSplitOffZeroIsRejectedAtTheBound) {
  std::vector<Fact> log = chain_log();
  Fact& b = log[first_bound(log, "tight.bound")];
  ASSERT_EQ(b.data["tree"][1], "M");
  b.data["tree"][0][1] = "1/1024";  // the mirror of [lo, 1/1024] is not the other half
  std::string f = failing_fact(log);
  EXPECT_EQ(f.substr(0, b.id.size()), b.id) << f;
  EXPECT_NE(f.find("split at 0"), std::string::npos) << f;
}

TEST(TightCheckKinds, AMirrorLeafBelowTheRootIsRejectedAtTheBound) {
  std::vector<Fact> log = chain_log();
  Fact& b = log[first_bound(log, "tight.bound")];
  nlohmann::json& tree = b.data["tree"];
  // Replace the first leaf of the searched half by a mirror leaf (its leaf fact stays cited).
  for (std::size_t k = 2; k < tree.size(); ++k)
    if (tree[k] == "L") {
      tree[k] = "M";
      break;
    }
  std::string f = failing_fact(log);
  EXPECT_EQ(f.substr(0, b.id.size()), b.id) << f;
}

TEST(TightCheckKinds, AMirrorLeafOnABoxNotSymmetricAboutZeroIsRejected) {
  std::vector<Fact> log = chain_log();
  for (Fact& f : log)
    if (f.rule == "tight.domain") {  // a wider domain on one side only: still holds [-S, S]
      f.data["domain_lo"][0] = "-3";
      f.data["lo"][0] = "-3";
    }
  std::string f = failing_fact(log);
  const Fact& b = log[first_bound(log, "tight.bound")];
  EXPECT_EQ(f.substr(0, b.id.size()), b.id) << f;
  EXPECT_NE(f.find("not symmetric"), std::string::npos) << f;
}

TEST(TightCheckKinds, ASkewLogHasNoMirrorRule) {
  std::vector<Fact> log = skew_log();
  ASSERT_EQ(failing_fact(log), "");
  Fact& b = log[first_bound(log, "tight.skew.bound")];
  ASSERT_TRUE(b.data["tree"][0].is_array());
  b.data["tree"][0][1] = "0";
  b.data["tree"][1] = "M";
  std::string f = failing_fact(log);
  EXPECT_EQ(f.substr(0, b.id.size()), b.id) << f;
  EXPECT_NE(f.find("no symmetry rule"), std::string::npos) << f;
}

}  // namespace
}  // namespace pbound
