// Tight bounds for chains (optimize/tight_chain.h, optimize/branch_and_bound.h): the enclosure
// contains exact values, its overestimation shrinks like the square of the box width, the
// branch-and-bound brackets the exact sup with a witness checked exactly, the cover and the
// verdict do not depend on the thread count, and the CLI rejects bad options with exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "certify/chain_certificate.h"
#include "numeric/jets.h"
#include "optimize/shard.h"
#include "optimize/tight_certify.h"
#include "optimize/tight_chain.h"
#include "optimize/tight_skew.h"
#include "optimize/tight_tune.h"
#include "certify/skew_certificate.h"
#include "catalog/examples.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;

const ChainCertificate& paper_certificate() {
  static const ChainCertificate cert = [] {
    ChainProblem pr = paper_triple_integrator();
    pr.lambda = Rational(13, 2);
    return chain_certificate(pr);
  }();
  return cert;
}

ChainTightObjective paper_objective(int order) {
  const auto& c = paper_certificate();
  return ChainTightObjective(c.feedback, saturation_ends(c), c.problem.p, order);
}

TEST(TightEnclosure, ContainsExactValuesAtPointsOfTheBox) {
  std::mt19937 rng(7);
  for (int order = 1; order <= 2; ++order) {
    ChainTightObjective obj = paper_objective(order);
    auto ev = obj.evaluator();
    std::uniform_real_distribution<double> u(-2, 2), wdist(0.001, 0.5), t(0, 1);
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<double> lo(3), hi(3), v(3);
      for (int i = 0; i < 3; ++i) {
        lo[i] = u(rng);
        hi[i] = std::min(2.0, lo[i] + wdist(rng));
        if (hi[i] <= lo[i]) lo[i] = hi[i] - 0.01;
      }
      Interval e = ev->enclose(lo, hi);
      for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 3; ++i) v[i] = lo[i] + t(rng) * (hi[i] - lo[i]);
        EXPECT_TRUE(e.contains(obj.exact(v))) << "order " << order << " trial " << trial << " box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi) << " point " << pbound::testing::text_of(v);
        EXPECT_TRUE(ev->at_point(v).contains(obj.exact(v))) << "order " << order << " point " << pbound::testing::text_of(v);
      }
    }
  }
}

// Excess of the enclosure's width over the range sampled on a grid (a lower bound on the
// true range), for a box of half-width h around a point where F is not flat.
double excess(TightEvaluator& ev, const TightObjective& obj, const std::vector<double>& c, double h, int order) {
  const ClosedLoop loop = static_cast<const ChainTightObjective&>(obj).loop();
  JetEvaluator<double> jet(loop, order);
  std::vector<double> lo(3), hi(3);
  for (int i = 0; i < 3; ++i) lo[i] = c[i] - h, hi[i] = c[i] + h;
  Interval e = ev.enclose(lo, hi);
  double mn = 1e300, mx = -1e300;
  const int g = 8;
  const auto& box = static_cast<const ChainTightObjective&>(obj).box();
  for (int a = 0; a <= g; ++a)
    for (int b = 0; b <= g; ++b)
      for (int d = 0; d <= g; ++d) {
        double w[3] = {lo[0] + 2 * h * a / g, lo[1] + 2 * h * b / g, lo[2] + 2 * h * d / g}, x[3];
        box.to_state(w, x);
        double f = jet.derivatives(std::vector<double>(x, x + 3))[order];
        mn = std::min(mn, f), mx = std::max(mx, f);
      }
  return (e.hi() - e.lo()) - (mx - mn);
}

TEST(TightEnclosure, OverestimationShrinksLikeTheSquareOfTheWidth) {
  for (int order = 1; order <= 2; ++order) {
    ChainTightObjective obj = paper_objective(order);
    auto ev = obj.evaluator();
    std::vector<double> c = {1.3, 1.2, -1.4};  // every level in the nonlinear part of sigma
    double e1 = excess(*ev, obj, c, 0.02, order), e8 = excess(*ev, obj, c, 0.0025, order);
    ASSERT_GE(e1, 0);
    // Quadratic: 1/64 over three halvings; linear (plain interval evaluation) would be 1/8.
    // Where F is monotone in every coordinate over the box (here at order 1), the forms on
    // the faces leave only rounding (about 1e-14): the floor of 1e-12.
    EXPECT_LT(e8, std::max(e1 / 24, 1e-12)) << "order " << order << ": " << e1 << " -> " << e8;
  }
}

TEST(TightBranchAndBound, BracketsTheSupWithAnExactWitnessWithinTheGap) {
  ChainTightObjective obj = paper_objective(1);
  BnbOptions o;
  o.gap = 0.05;
  BnbResult r = maximize_abs(obj, o);
  EXPECT_TRUE(r.gap_reached);
  EXPECT_LE(r.lower, r.upper);
  EXPECT_LE(relative_gap(r.upper, r.lower), 0.05);
  // The witness value is exact: recompute it on the original loop from the exact state.
  JetEvaluator<Rational> jet(obj.loop(), 1);
  EXPECT_EQ(jet.derivatives(obj.state(r.witness))[1], r.witness_value.rational());
  // measure's sup (0.5313808 at lambda = 6.5) lies in the bracket.
  EXPECT_LE(r.lower, Rational(5313809, 10000000));
  EXPECT_GE(r.upper, Rational(5313808, 10000000));
}

TEST(TightBranchAndBound, CoverAndVerdictDoNotDependOnTheThreadCount) {
  ChainTightObjective obj = paper_objective(2);
  BnbOptions o;
  o.max_boxes = 3000;
  o.keep_cover = true;
  o.threads = 1;
  BnbResult a = maximize_abs(obj, o);
  o.threads = 3;
  BnbResult b = maximize_abs(obj, o);
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.witness, b.witness);
  EXPECT_EQ(a.boxes, b.boxes);
  ASSERT_EQ(a.leaves.size(), b.leaves.size());
  for (std::size_t i = 0; i < a.leaves.size(); ++i) EXPECT_EQ(a.leaves[i].lo, b.leaves[i].lo);
}

TEST(TightBranchAndBound, LeavesTileTheDomainAndTheBoundIsTheirMax) {
  ChainTightObjective obj = paper_objective(1);
  BnbOptions o;
  o.max_boxes = 2000;
  o.keep_cover = true;
  BnbResult r = maximize_abs(obj, o);
  Rational volume = 0, root = 1, mx = 0;
  for (int i = 0; i < 3; ++i) root *= Rational(r.root_hi[i]) - Rational(r.root_lo[i]);
  for (const auto& L : r.leaves) {
    Rational v = 1;
    for (int i = 0; i < 3; ++i) v *= Rational(L.hi[i]) - Rational(L.lo[i]);
    volume += v;
    mx = std::max(mx, std::max(abs_q(Rational(L.enclosure.lo())), abs_q(Rational(L.enclosure.hi()))));
  }
  // The root's lower half w_3 <= 0 is a mirror leaf (the odd symmetry), the leaves tile the rest.
  ASSERT_TRUE(r.tree.size() > 1 && r.tree[1].mirror);
  EXPECT_EQ(volume, root / 2);
  EXPECT_EQ(mx, r.upper);
}

TEST(TightVerdict, AViolationCarriesAnExactWitnessAboveTheBound) {
  ChainProblem pr = paper_triple_integrator();
  pr.lambda = Rational(1);
  ChainCertificate cert = chain_certificate(pr);
  TightRequest req;
  req.decide_only = true;
  req.stop_at_violation = true;
  auto orders = tight_chain_orders(cert, cert.feedback, req);
  ASSERT_EQ(overall(orders), TightStatus::Violated);
  const TightOrder& v = orders.back();
  EXPECT_EQ(v.status, TightStatus::Violated);
  JetEvaluator<Rational> jet(chain_closed_loop(cert.feedback, 2), v.order);
  EXPECT_GT(abs_q(jet.derivatives(v.witness_state)[v.order]), v.R);
}

TEST(TightShards, SlabsShareTheirEdgesAndCoverTheDomain) {
  std::vector<double> lo = {-2, -2, -2}, hi = {2, 2, 2};
  double prev = lo[0];
  for (int k = 1; k <= 7; ++k) {
    auto [a, b] = shard_box(lo, hi, Shard{k, 7});
    EXPECT_EQ(a[0], prev);
    EXPECT_LT(a[0], b[0]);
    EXPECT_EQ(a[1], lo[1]);
    prev = b[0];
  }
  EXPECT_EQ(prev, hi[0]);
}

TEST(TightShards, FourShardsGiveTheSingleRunsBoundWithinTheGap) {
  ChainTightObjective obj = paper_objective(1);
  BnbOptions o;
  o.gap = 0.05;
  BnbResult whole = maximize_abs(obj, o);
  Rational upper = 0, lower = 0;
  for (int k = 1; k <= 4; ++k) {
    BnbOptions s = o;
    s.seeds = {whole.witness};  // as the CLI seeds every shard from one search over the domain
    std::tie(s.root_lo, s.root_hi) = shard_box(obj.lower(), obj.upper(), Shard{k, 4});
    BnbResult r = maximize_abs(obj, s);
    upper = std::max(upper, r.upper);
    lower = std::max(lower, r.lower);
  }
  EXPECT_LE(lower, whole.upper);
  EXPECT_LE(whole.lower, upper);
  EXPECT_LE(Rational(abs_q(upper - whole.upper) / whole.upper).get_d(), 0.05);
}

TEST(TightCli, BadTightOptionsExitTwoWithOneLine) {
  std::string spec = source_path("examples/triple_integrator.json");
  for (std::string args : {"--gap 0", "--gap 1", "--gap -0.5", "--max-boxes 0", "--max-boxes -3", "--time-limit 0",
                           "--time-limit -1", "--shard 5/4", "--shard 0/4", "--shard x", "--shard 3/"}) {
    RunResult r = run_pbound("certify " + spec + " --tight " + args, 30);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_EQ(line_count(r.out), 1) << args << ": " << r.out;
  }
  for (std::string args : {"--tight --free foo", "--tight --bracket 0", "--tight --gap 2"}) {
    RunResult r = run_pbound("tune " + spec + " " + args, 30);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_EQ(line_count(r.out), 1) << args << ": " << r.out;
  }
  RunResult r = run_pbound("certify " + spec + " --gap 0.1", 30);  // --gap without --tight
  EXPECT_EQ(r.exit_code, 2) << r.out;
}

}  // namespace
}  // namespace pbound

namespace pbound {
namespace {

const SkewCertificate& oscillator_certificate() {
  static const SkewCertificate cert = skew_certificate([] { SkewProblem p = paper_harmonic_oscillator(); p.beta.reset(); return p; }());
  return cert;
}

TEST(TightSkew, HemispherePointsAreExactlyOnTheSphereAndEnclosuresContainTheirValues) {
  const SkewCertificate& cert = oscillator_certificate();
  const Rational beta(7, 20);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), t(0, 1), wd(0.001, 0.3);
  for (int order = 0; order <= cert.problem.p; ++order) {
    SkewTightObjective obj(cert, beta, order);
    auto ev = obj.evaluator();
    for (int k = 0; k < 60; ++k) {
      std::vector<double> v = {u(rng), u(rng), t(rng)};
      std::vector<Rational> h = obj.hemisphere_point(v);
      EXPECT_EQ(h[0] * h[0] + h[1] * h[1] + h[2] * h[2], 1);
      EXPECT_GE(h[2], 0);
      // A box around the exact point contains its exact value.
      std::vector<double> lo(3), hi(3);
      for (int i = 0; i < 3; ++i) {
        double c = h[i].get_d(), w = wd(rng);
        lo[i] = std::max(i == 2 ? 0.0 : -1.0, c - w);
        hi[i] = std::min(1.0, c + w);
      }
      bool inside = true;
      for (int i = 0; i < 3; ++i) inside = inside && Rational(lo[i]) <= h[i] && h[i] <= Rational(hi[i]);
      if (inside) {
        EXPECT_TRUE(ev->enclose(lo, hi).contains(obj.exact(v)));
      }
    }
  }
}

TEST(TightSkew, TheExactWitnessIsTheFeedbackDerivativeAtItsState) {
  const SkewCertificate& cert = oscillator_certificate();
  const Rational beta(7, 20);
  SkewTightObjective obj(cert, beta, 1);
  BnbOptions o;
  o.gap = 0.01;
  BnbResult r = maximize_abs(obj, o);
  EXPECT_TRUE(r.gap_reached);
  // sup |U'| = 5 beta, approached at infinity (docs/where-the-sup-lives.md).
  EXPECT_LE(r.lower, 5 * beta);
  EXPECT_GE(r.upper, 5 * beta);
  std::vector<Rational> x = obj.state(r.witness);
  ASSERT_FALSE(x.empty());
  // At that state, the jets agree with the hemisphere polynomial exactly when 1 + |x|^2 is a
  // square (always for a rational point of the sphere: 1 + |x|^2 = 1 / tau^2).
  JetEvaluator<Rational> jet(skew_closed_loop(cert.problem, beta), 1);
  EXPECT_EQ(jet.derivatives(x)[1], r.witness_value.rational());
}

TEST(TightTune, TheTunedBetaIsCertifiedAndAMoreAggressiveOneIsRefutedExactly) {
  const SkewCertificate& cert = oscillator_certificate();
  TightRequest req;
  TightTuneResult r = tune_skew_tight(cert, req, 0.01);
  ASSERT_EQ(r.status, TightStatus::Certified);
  EXPECT_TRUE(r.bracket_reached);
  EXPECT_GE(r.gain, cert.beta_max.lower);  // at least the hemisphere certificate's beta
  for (const auto& t : r.orders) EXPECT_EQ(combined_status(t), TightStatus::Certified);
  ASSERT_TRUE(r.refuted && r.refuting);
  EXPECT_LE(Rational((*r.refuted - r.gain) / r.gain), Rational(1, 100));
  const TightOrder& v = *r.refuting;
  ASSERT_FALSE(v.witness_state.empty());
  JetEvaluator<Rational> jet(skew_closed_loop(cert.problem, *r.refuted), v.order);
  EXPECT_GT(abs_q(jet.derivatives(v.witness_state)[v.order]), v.R);
  // sup |U'| -> 5 beta at infinity, so the largest beta is at most R_1 / 5 = 2/5.
  EXPECT_LE(r.gain, Rational(2, 5));
}

}  // namespace
}  // namespace pbound

namespace pbound {
namespace {
using namespace pbound::testing;

TEST(TightCli, JsonBoundsCarryStatusUpperLowerWitnessAndGap) {
  std::string spec = write_spec_file("tight_double", R"({"system": {"type": "integrator_chain", "n": 2}, "p": 1,
    "R": ["1", "1"], "saturation": {"type": "hermite", "p": 2, "sigma_max": "2", "L": "1", "S": "2", "alpha": "1"}})");
  RunResult r = run_pbound("certify " + spec + " --tight --json --quiet --time-limit 30", 60);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& b = j["bounds"][0];
  EXPECT_TRUE(b.contains("coefficients"));  // the recursion's fields stay
  EXPECT_EQ(b["status"], "CERTIFIED");
  Rational upper = parse_rational(b["upper"]), lower = parse_rational(b["lower"]);
  EXPECT_LE(lower, upper);
  EXPECT_LE(upper, Rational(1));
  EXPECT_EQ(b["witness"].size(), 2u);
  EXPECT_LE(b["gap"].get<double>(), 0.01);
  EXPECT_EQ(j["tight"]["status"], "CERTIFIED");
  RunResult t = run_pbound("tune " + spec + " --tight --json --quiet --time-limit 30", 120);
  ASSERT_EQ(t.exit_code, 0) << t.out;
  nlohmann::json k = nlohmann::json::parse(t.out);
  EXPECT_EQ(k["status"], "CERTIFIED");
  EXPECT_TRUE(k.contains("lambda") && k.contains("refuted") && k.contains("orders"));
}

}  // namespace
}  // namespace pbound

namespace pbound {
namespace {
using namespace pbound::testing;

TEST(TightTune, FreeMuMaxIsNeverWorseThanTheSpecsAndStaysCertified) {
  std::string spec = write_spec_file("tight_mu", R"({"system": {"type": "integrator_chain", "n": 2}, "p": 1,
    "R": ["1", "0.5"], "saturation": {"type": "hermite", "p": 2, "sigma_max": "2", "L": "1", "S": "2", "alpha": "1"}})");
  RunResult r = run_pbound("tune " + spec + " --tight --free mu_max --candidates 4 --json --quiet", 120);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["status"], "CERTIFIED");
  EXPECT_LE(parse_rational(j["lambda"]), parse_rational(j["spec_lambda"]));
  Rational mu = parse_rational(j["mu_max"][0]);
  EXPECT_GT(mu, 0);
  EXPECT_LT(mu, Rational(1, 2));  // the paper's constraint mu_{n-1}^max < 1/2
  for (const auto& o : j["orders"]) EXPECT_EQ(o["status"], "CERTIFIED");
}

}  // namespace
}  // namespace pbound
