// --tight for lti specs (optimize/lti_tight.h, docs/lti.md "Tight bounds"): the reduced
// system's tight certificate is the original system's. Checked by an exact identity with the
// plain chain the hidden system came from, by exact jets of the ORIGINAL closed loop at the
// mapped-back witnesses (an independent computation), by the metric hemisphere agreeing with
// the Euclidean one where both apply, and by every shipped example either honouring --tight or
// refusing it with exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "numeric/closed_loop.h"
#include "numeric/jets.h"
#include "optimize/decay_rate.h"
#include "optimize/lti_tight.h"
#include "optimize/tight_certify.h"
#include "optimize/tight_skew.h"
#include "catalog/examples.h"
#include "test_support.h"
#include "exact/rational_convert.h"
#include "exact/matrix_algebra.h"

namespace pbound {
namespace {
using namespace pbound::testing;

LtiCertificate lti_from(const json& spec) { return lti_certificate(parse_lti_problem(spec)); }

TightRequest request(double gap) {
  TightRequest req;
  req.bnb.gap = gap;
  req.bnb.max_boxes = 400000;
  return req;
}

// U^(j) at each finite witness x, by exact jets of x' = A x + b nu(x) in the original coordinates.
void expect_witnesses_are_values_of_the_original_loop(const LtiCertificate& c, const std::vector<TightOrder>& orders) {
  const int p = c.chain ? c.chain->problem.p : c.skew->problem.p;
  JetEvaluator<Rational> exact(lti_closed_loop(c), p);
  JetEvaluator<Interval> enclosed(lti_closed_loop(c), p);
  for (const auto& t : orders) {
    if (t.witness_state.empty()) continue;
    ASSERT_EQ(static_cast<int>(t.witness_state.size()), c.problem.reduction.n);
    if (t.bnb.witness_value.is_rational()) {
      EXPECT_EQ(exact.derivatives(t.witness_state)[t.order], t.bnb.witness_value.rational()) << "order " << t.order;
    } else {  // q > 1: an algebraic value; the interval jets at the state must meet its enclosure
      std::vector<Interval> x;
      for (const auto& xi : t.witness_state) x.push_back(Interval::enclose(xi));
      QInterval e = t.bnb.witness_value.enclosure(64);
      Interval v = enclosed.derivatives(x)[t.order];
      EXPECT_LE(Rational(v.lo()), e.hi) << "order " << t.order;
      EXPECT_GE(Rational(v.hi()), e.lo) << "order " << t.order;
    }
  }
}

void expect_same_bounds_and_boxes(const std::vector<TightOrder>& a, const std::vector<TightOrder>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].bnb.upper, b[i].bnb.upper) << "order " << a[i].order;
    EXPECT_EQ(a[i].bnb.lower, b[i].bnb.lower) << "order " << a[i].order;
    EXPECT_EQ(a[i].bnb.boxes, b[i].bnb.boxes) << "order " << a[i].order;
    EXPECT_EQ(a[i].status, b[i].status) << "order " << a[i].order;
  }
}

TEST(LtiTight, HiddenTripleIntegratorHasExactlyTheChainsTightBoundsAndBoxes) {
  LtiCertificate lti = lti_from(load_example("lti_double_integrator_rotated"));
  ASSERT_TRUE(lti.chain);
  ChainProblem pr = paper_triple_integrator();
  pr.lambda = Rational(13, 2);
  ChainCertificate chain = chain_certificate(pr);
  const TightRequest req = request(0.05);
  std::vector<TightOrder> a = lti_tight_orders(lti, req), b = tight_chain_orders(chain, chain.feedback, req);
  expect_same_bounds_and_boxes(a, b);
  for (std::size_t i = 0; i < a.size(); ++i)  // the witness is the chain's, lifted: M x = z
    EXPECT_EQ(multiply(lti.problem.reduction.M, a[i].witness_state), b[i].witness_state);
  expect_witnesses_are_values_of_the_original_loop(lti, a);
}

// An already skew-symmetric system given as lti: M = I, D = I, and the tight certificate is the
// skew system's own, box for box.
TEST(LtiTight, SkewSystemGivenAsLtiHasExactlyTheSkewTightBounds) {
  json spec = load_example("harmonic_oscillator");
  spec["system"]["type"] = "lti";
  spec.erase("simulation");
  LtiCertificate lti = lti_from(spec);
  ASSERT_TRUE(lti.skew);
  EXPECT_TRUE(lti.skew->problem.metric.empty());
  SkewProblem pr = paper_harmonic_oscillator();
  pr.beta = parse_exact(spec["beta"], "beta");
  SkewCertificate skew = skew_certificate(pr);
  const TightRequest req = request(0.02);
  std::vector<TightOrder> a = lti_tight_orders(lti, req), b = tight_skew_orders(skew, skew.beta_used, req);
  expect_same_bounds_and_boxes(a, b);
  expect_witnesses_are_values_of_the_original_loop(lti, a);
}

// Metric D = 4 I (metric_scale 4 on a skew system): in v = 2 y it is the Euclidean system with
// b -> 2 b and the same U(t), so both tight enclosures contain the same sup and must meet.
TEST(LtiTight, ScalarMetricAgreesWithTheEuclideanSystemItStandsFor) {
  for (const char* alpha : {"1/2", "3/4"}) {
    json spec = json::parse(R"({"system": {"type": "lti", "A": [["0", "5"], ["-5", "0"]], "b": ["0", "1"]},
                                "p": 2, "R": ["2", "2", "3"], "beta": "1/5", "metric_scale": "4"})");
    spec["alpha"] = alpha;
    LtiCertificate lti = lti_from(spec);
    ASSERT_TRUE(lti.skew);
    ASSERT_EQ(lti.skew->problem.metric, (std::vector<Rational>{4, 4}));
    SkewProblem e;
    e.n = 2;
    e.p = 2;
    e.A = lti.skew->problem.A;
    e.b = {0, 2};
    e.R = lti.skew->problem.R;
    e.alpha = lti.skew->problem.alpha;
    e.beta = Rational(1, 5);
    SkewCertificate euclid = skew_certificate(e);
    const TightRequest req = request(0.02);
    std::vector<TightOrder> a = lti_tight_orders(lti, req), b = tight_skew_orders(euclid, euclid.beta_used, req);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_LE(a[i].bnb.lower, b[i].bnb.upper) << alpha << " order " << i;
      EXPECT_LE(b[i].bnb.lower, a[i].bnb.upper) << alpha << " order " << i;
      EXPECT_TRUE(a[i].bnb.gap_reached) << alpha << " order " << i;
    }
    expect_witnesses_are_values_of_the_original_loop(lti, a);
  }
}

// Hidden oscillators (the shipped one has a non-scalar rational metric): every witness is the exact U^(j) of the
// original loop, stable block included.
TEST(LtiTight, HiddenOscillatorWitnessesAreExactValuesOfTheOriginalLoop) {
  // The shipped example, and an oscillator driving a Hurwitz block (n = 3, r = 2).
  const json with_stable_block = json::parse(R"({"system": {"type": "lti", "A": [["0","5","0"],["-5","0","0"],["1","2","-1"]],
                                                "b": ["1","1","1"]}, "p": 2, "R": ["2","2","3"]})");
  for (const json& base : {load_example("lti_oscillator_rotated"), with_stable_block})
    for (const char* alpha : {"1/2", "3/4"}) {
      json spec = base;
      spec["alpha"] = alpha;
      LtiCertificate lti = lti_from(spec);
      ASSERT_TRUE(lti.skew);
      std::vector<TightOrder> a = lti_tight_orders(lti, request(0.02));
      for (const auto& t : a) {
        EXPECT_TRUE(t.bnb.gap_reached) << alpha << " order " << t.order;
        EXPECT_LE(t.bnb.lower, t.bnb.upper);
      }
      expect_witnesses_are_values_of_the_original_loop(lti, a);
    }
}

// The metric hemisphere's pieces: the box covers |w_i| <= 1/sqrt(D_i); for q = 1 the exact points
// lie on |w|_D^2 + tau^2 = 1 and a box around one contains its exact value; for q = 2 every
// search point (also beyond |w|_D = 1, where a finite far state stands in for infinity) has a
// state, at which interval jets of the reduced loop meet the exact (algebraic) value.
TEST(LtiTight, MetricHemispherePointsAreExactAndEnclosuresContainTheirValues) {
  std::mt19937 rng(5);
  for (const char* alpha : {"1/2", "3/4"}) {
    json spec = load_example("lti_oscillator_rotated");
    spec["alpha"] = alpha;
    LtiCertificate lti = lti_from(spec);
    const SkewCertificate& cert = *lti.skew;
    const std::vector<Rational>& D = cert.problem.metric;
    ASSERT_EQ(D.size(), 2u);
    const Rational beta = cert.beta_used;
    SkewTightObjective obj(cert, beta, 1);
    auto ev = obj.evaluator();
    const std::vector<double> lo = obj.lower(), hi = obj.upper();
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(Rational(hi[i]) * Rational(hi[i]) * D[i], 1);
      EXPECT_EQ(lo[i], -hi[i]);
    }
    JetEvaluator<Interval> jet(skew_closed_loop(cert.problem, beta), 1);
    std::uniform_real_distribution<double> w0(lo[0], hi[0]), w1(lo[1], hi[1]), t(0, 1), wd(0.001, 0.1);
    int inside_checked = 0;
    for (int k = 0; k < 80; ++k) {
      std::vector<double> v = {w0(rng), w1(rng), t(rng)};
      ExactValue val = obj.exact(v);
      if (cert.field.q == 1) {
        std::vector<Rational> h = obj.hemisphere_point(v);
        ASSERT_EQ(h.size(), 3u);
        EXPECT_EQ(D[0] * h[0] * h[0] + D[1] * h[1] * h[1] + h[2] * h[2], 1);
        EXPECT_GE(h[2], 0);
        std::vector<double> blo(3), bhi(3);
        for (int i = 0; i < 3; ++i) {
          double c = h[i].get_d(), w = wd(rng);
          blo[i] = std::max(lo[i], c - w);
          bhi[i] = std::min(hi[i], c + w);
        }
        bool inside = true;
        for (int i = 0; i < 3; ++i) inside = inside && Rational(blo[i]) <= h[i] && h[i] <= Rational(bhi[i]);
        if (inside) {
          ++inside_checked;
          EXPECT_TRUE(ev->enclose(blo, bhi).contains(val.rational()));
        }
      } else {
        std::vector<Rational> x = obj.state(v);
        ASSERT_EQ(x.size(), 2u);
        std::vector<Interval> xi;
        for (const auto& c : x) xi.push_back(Interval::enclose(c));
        Interval j = jet.derivatives(xi)[1];
        QInterval e = val.enclosure(64);
        EXPECT_LE(Rational(j.lo()), e.hi);
        EXPECT_GE(Rational(j.hi()), e.lo);
      }
    }
    if (cert.field.q == 1) {
      EXPECT_GT(inside_checked, 20);
    }
  }
}

// No system type silently ignores --tight: every shipped example with a certificate gets a
// tight search (a "tight" key, and a searched bracket lower <= upper for every order), and
// prints a tight section in text; the two failing feedbacks of the paper's Remark 1, which have
// no certificate, exit 2 with one line.
TEST(LtiTight, EveryShippedExampleHonoursOrRefusesTight) {
  const std::set<std::string> refused = {"ssy_double_integrator.json", "oscillator_saturated.json"};
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(examples_dir())) {
    if (entry.path().extension() != ".json") continue;
    ++seen;
    const std::string path = entry.path().string();
    RunResult j = run_pbound("certify " + path + " --tight --json --quiet --gap 0.3 --max-boxes 1000", 120);
    if (refused.count(entry.path().filename().string())) {
      EXPECT_EQ(j.exit_code, 2) << path << ": " << j.out;
      EXPECT_EQ(line_count(j.out), 1) << path << ": " << j.out;
      continue;
    }
    ASSERT_EQ(j.exit_code, 0) << path << ": " << j.out;
    const nlohmann::json out = nlohmann::json::parse(j.out);
    ASSERT_TRUE(out.contains("tight")) << path;
    EXPECT_TRUE(out["tight"].contains("status")) << path;
    ASSERT_FALSE(out["bounds"].empty()) << path;
    for (const auto& b : out["bounds"]) {
      ASSERT_TRUE(b.contains("search_status") && b.contains("lower") && b.contains("upper")) << path << ": order " << b["order"];
      EXPECT_LE(parse_rational(b["lower"].get<std::string>()), parse_rational(b["upper"].get<std::string>())) << path << ": order " << b["order"];
    }
    if (entry.path().filename().string().rfind("lti_", 0) != 0) continue;  // the text report, for the lti examples
    RunResult t = run_pbound("certify " + path + " --tight --gap 0.3 --max-boxes 1000", 120);
    ASSERT_EQ(t.exit_code, 0) << path << ": " << t.out;
    EXPECT_NE(t.out.find("Tight bounds"), std::string::npos) << path << ": " << t.out;
  }
  EXPECT_GE(seen, 10);
}

// The stable factor's rate caps an lti loop's decay rate: -max Re of the roots.
TEST(LtiTight, StableFactorDecayRateIsMinusTheLargestRealPartOfItsRoots) {
  EXPECT_NEAR(polynomial_decay_rate(QPoly({Rational(5), Rational(2), Rational(1)})), 1.0, 1e-12);  // -1 +- 2i
  EXPECT_NEAR(polynomial_decay_rate(QPoly({Rational(6), Rational(5), Rational(1)})), 2.0, 1e-12);  // -2, -3
  EXPECT_NEAR(polynomial_decay_rate(QPoly({Rational(3), Rational(7), Rational(2)})), 0.5, 1e-12);  // -1/2, -3 (lead 2)
  EXPECT_TRUE(std::isinf(polynomial_decay_rate(QPoly({Rational(1)}))));  // no stable part
}

// tune --tight on the hidden triple integrator: the chain's own certified lambda, exactly.
TEST(LtiTight, TuneOnHiddenChainGivesTheChainsTunedLambda) {
  const std::string args = " --tight --json --bracket 0.2 --gap 0.2";
  RunResult a = run_pbound("tune " + source_path("examples/lti_double_integrator_rotated.json") + args, 300);
  RunResult b = run_pbound("tune " + source_path("examples/triple_integrator.json") + args, 300);
  ASSERT_EQ(a.exit_code, 0) << a.out;
  ASSERT_EQ(b.exit_code, 0) << b.out;
  nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["status"], jb["status"]);
  ASSERT_TRUE(jb.contains("lambda")) << b.out;
  EXPECT_EQ(ja["lambda"], jb["lambda"]);
  EXPECT_EQ(ja["refuted"].is_null(), jb["refuted"].is_null());
  // The stable block (eigenvalues -1 +- 2i) caps the original loop's decay rate at 1.
  EXPECT_LE(ja["decay_rate"].get<double>(), 1.0 + 1e-9);
  EXPECT_LE(ja["decay_rate"].get<double>(), jb["decay_rate"].get<double>() + 1e-12);
}

}  // namespace
}  // namespace pbound
