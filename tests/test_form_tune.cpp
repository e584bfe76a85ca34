// Tuning by decay rate (optimize/form_tune.h, optimize/decay_rate.h): the same plant in other
// coordinates gets the same design, never slower than the canonical frame's largest beta, with
// a decay rate that encloses the eigenvalues of the plant's own linearization; the design file
// is re-verified by the checker, and bad invariant forms are refused.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <fstream>
#include <limits>
#include <random>

#include "certify/lti_certificate.h"
#include "exact/matrix_poly.h"
#include "optimize/decay_rate.h"
#include "optimize/form_tune.h"
#include "input/spec.h"
#include "lti_fixtures.h"
#include "test_support.h"

using namespace pbound;
using namespace pbound::testing::lti;
using pbound::testing::q;
using pbound::testing::random_rational;
using pbound::testing::run_pbound;
using pbound::testing::scratch_dir;
using pbound::testing::source_path;
using pbound::testing::write_spec_file;

namespace {
struct Plant {
  const char* name;
  Hidden h;
  nlohmann::json keys;
};
// Case 2 plants: one frequency with a stable mode, a frequency and a zero eigenvalue (two
// scales), two frequencies (two scales), the paper's oscillator with a stable mode.
std::vector<Plant> case2_plants() {
  return {
      {"frequency 3 and a stable mode at -2", {mat({{0, 3, 0}, {-3, 0, 0}, {0, 0, -2}}), vec({0, 1, 1})},
       {{"p", 2}, {"R", {"1", "2", "5"}}, {"alpha", "1/2"}}},
      {"frequency 2 and a zero eigenvalue", {mat({{0, 2, 0}, {-2, 0, 0}, {0, 0, 0}}), vec({0, 1, 1})},
       {{"p", 1}, {"R", {"1", "2"}}, {"alpha", "1/2"}}},
      {"frequencies 1 and 2", {mat({{0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 0, 2}, {0, 0, -2, 0}}), vec({0, 1, 0, 1})},
       {{"p", 1}, {"R", {"1", "2"}}, {"alpha", "3/4"}}},
      {"the paper's oscillator with a stable mode", {mat({{0, 5, 0}, {-5, 0, 0}, {1, 0, -2}}), vec({0, 1, 1})},
       {{"p", 1}, {"R", {"2", "2"}}, {"alpha", "1/2"}}},
  };
}

double eigen_decay(const RationalMatrix& A) {
  Eigen::MatrixXd M(A.size(), A.size());
  for (std::size_t i = 0; i < A.size(); ++i)
    for (std::size_t j = 0; j < A.size(); ++j) M(i, j) = A[i][j].get_d();
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < M.rows(); ++i) worst = std::max(worst, es.eigenvalues()[i].real());
  return -worst;
}
}  // namespace

// Roots of (s + a) and (s^2 + 2 c s + c^2 + d^2) are known: the rate is min(a, c), exactly.
TEST(DecayRate, EnclosureContainsTheRateOfPolynomialsWithKnownRoots) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> count(1, 4), kind(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    QPoly p = QPoly::constant(q(1));
    Rational rate;
    bool first = true;
    std::string factors;
    for (int f = count(rng); f > 0; --f) {
      Rational c = random_rational(rng, 5, 3) - q(1);  // may be <= 0: a root on or right of the axis
      if (kind(rng) == 0) {
        p *= QPoly({c, q(1)});
        factors += "(s + " + exact_string(c) + ")";
      } else {
        Rational d = random_rational(rng, 4, 3);
        p *= QPoly({c * c + d * d, 2 * c, q(1)});
        factors += "(s^2 + 2 (" + exact_string(c) + ") s + ...)";
      }
      if (first || c < rate) rate = c;
      first = false;
    }
    DecayEnclosure e = polynomial_decay_enclosure(p, 1e-9);
    EXPECT_LT(e.lower, rate) << factors;
    EXPECT_LE(rate, e.upper) << factors;
    EXPECT_LE(Rational(e.upper - e.lower).get_d(), 1e-9 * std::max(1.0, std::fabs(rate.get_d())) * 1.01) << factors;
  }
}

// Coefficients beyond the doubles ((s + 10^300)^2 has the constant 10^600): the double guess
// is not finite, and the ends are still found and decided exactly.
TEST(DecayRate, EnclosureContainsTheRateWhenTheCoefficientsLeaveTheDoubles) {
  const Rational big(mpz_class("1" + std::string(300, '0')));
  const Rational small(Rational(1) / big), floor(Rational(1) / Rational(mpz_class(1) << 40));
  for (const Rational& rate : std::vector<Rational>{big, small}) {
    QPoly p = QPoly({rate, q(1)}) * QPoly({rate, q(1)}) * QPoly({rate * big, q(1)});
    DecayEnclosure e = polynomial_decay_enclosure(p, 1e-9);
    EXPECT_LT(e.lower, rate);
    EXPECT_LE(rate, e.upper);
    EXPECT_LE(Rational(e.upper - e.lower), Rational(1e-9) * std::max(e.upper, floor) * 2);
  }
  QPoly p = QPoly({big, q(1)}) * QPoly({big, q(1)});
  EXPECT_NEAR(polynomial_decay_rate(p), 1e300, 1e294);
}

// The same plant behind three random rational changes of coordinates: the linear stage sees
// only eigenvalues and the scale stage runs in the Krylov frame, so beta, theta and the decay
// rate are equal as exact rationals. And the rate is never below the one of the canonical
// frame's largest certified beta (the gain objective), in any of the frames.
TEST(FormTune, SamePlantInThreeRandomFramesGetsTheSameDesignAndIsNeverSlowerThanTheGainObjective) {
  std::mt19937 rng(5);
  for (const Plant& plant : case2_plants()) {
    std::optional<FormTuneResult> first;
    for (int frame = 0; frame < 3; ++frame) {
      const int n = static_cast<int>(plant.h.b.size());
      Hidden h = frame == 0 ? plant.h : hide(plant.h.A, plant.h.b, random_invertible(rng, n));
      LtiProblem pr = parse_lti_problem(lti_spec(h, plant.keys));
      FormTuneResult r = tune_invariant_form(pr, std::nullopt, 0.01);
      ASSERT_EQ(r.status, TightStatus::Certified) << plant.name << ", frame " << frame;
      EXPECT_LE(r.decay.lower, r.decay.upper);
      EXPECT_GE(r.decay.upper.get_d(), r.family_optimum * (1 - 1e-6)) << plant.name;
      if (!first) {
        first = r;
      } else {
        EXPECT_EQ(r.beta, first->beta) << plant.name << ", frame " << frame;
        EXPECT_EQ(r.theta, first->theta) << plant.name << ", frame " << frame;
        EXPECT_EQ(r.decay.lower, first->decay.lower) << plant.name << ", frame " << frame;
      }
      // The gain objective in this frame: the canonical form's beta_max.
      SkewProblem s = *pr.skew;
      s.beta.reset();
      SkewCertificate c = skew_certificate(s);
      double canonical = skew_decay_rate(s, c.beta_max.lower);
      if (pr.reduction.stable.degree() >= 1) canonical = std::min(canonical, polynomial_decay_rate(pr.reduction.stable));
      EXPECT_GE(r.decay.upper.get_d(), canonical) << plant.name << ", frame " << frame;
    }
  }
}

// One frequency omega: s^2 + g s + omega^2 decays at most at rate omega (critical damping), and
// the family reaches it; far from omega = 1 the certified beta is many orders of magnitude
// below 1 (near 10^-61 for omega = 10^12), and the scale stage still reaches a certified design.
TEST(FormTune, FastOscillatorGetsACertifiedDesignAtTheCriticallyDampedRate) {
  const Rational omega(mpz_class("1000000000000"));
  Hidden h{{{q(0), omega}, {Rational(-omega), q(0)}}, vec({0, 1})};
  nlohmann::json spec = lti_spec(h, {{"p", 2}, {"R", {"1", "2", "5"}}, {"alpha", "1/2"}});
  FormTuneResult r = tune_invariant_form(parse_lti_problem(spec), std::nullopt, 0.01);
  ASSERT_EQ(r.status, TightStatus::Certified) << r.designs << " designs";
  EXPECT_LE(r.decay.upper, omega);
  EXPECT_GE(r.decay.upper.get_d(), 0.99 * omega.get_d());
  // The design as reported certifies on its own.
  spec["beta"] = exact_string(r.beta);
  spec["invariant_form"] = rat_json(r.theta);
  const LtiCertificate cert = lti_certificate(parse_lti_problem(spec));
  for (const auto& v : cert.skew->verdicts) EXPECT_TRUE(v.holds) << "order " << v.order;
}

// The claimed rate is the plant's: the eigenvalues of A - beta b form' (the feedback's gradient
// at 0 in the plant's coordinates, n x n, stable part included) by Eigen lie in the enclosure.
TEST(FormTune, ClaimedDecayRateEnclosesTheEigenvaluesOfThePlantsLinearization) {
  std::mt19937 rng(8);
  for (const Plant& plant : case2_plants()) {
    Hidden h = hide(plant.h.A, plant.h.b, random_invertible(rng, static_cast<int>(plant.h.b.size())));
    nlohmann::json spec = lti_spec(h, plant.keys);
    FormTuneResult r = tune_invariant_form(parse_lti_problem(spec), std::nullopt, 0.01);
    ASSERT_EQ(r.status, TightStatus::Certified) << plant.name;
    spec["beta"] = exact_string(r.beta);
    spec["invariant_form"] = rat_json(r.theta);
    LtiCertificate cert = lti_certificate(parse_lti_problem(spec));
    for (const auto& v : cert.skew->verdicts) EXPECT_TRUE(v.holds) << plant.name << ": order " << v.order;
    RationalMatrix closed = h.A;
    for (std::size_t i = 0; i < closed.size(); ++i)
      for (std::size_t j = 0; j < closed.size(); ++j) closed[i][j] -= r.beta * h.b[i] * cert.feedback.form[j];
    const double eig = eigen_decay(closed);
    const double tol = 1e-6 * std::max(1.0, eig);  // Eigen near a double eigenvalue: sqrt(eps)
    EXPECT_GE(eig, r.decay.lower.get_d() - tol) << plant.name;
    EXPECT_LE(eig, r.decay.upper.get_d() + tol) << plant.name;
    // And exactly: the characteristic polynomial of the plant's loop has the claimed rate.
    DecayEnclosure exact = decay_rate_enclosure(closed);
    EXPECT_LE(exact.lower, r.decay.upper) << plant.name;
    EXPECT_LE(r.decay.lower, exact.upper) << plant.name;
  }
}

// tune -o writes a design whose invariant_form and beta certify again, and whose proof log the
// checker accepts; with --tight, the same design in two frames (the same exact beta).
TEST(FormTuneCli, TunedDesignIsCertifiedAgainAndItsProofLogChecks) {
  const std::string dir = scratch_dir("form_tune");
  Plant plant = case2_plants()[0];
  std::mt19937 rng(3);
  std::vector<std::string> betas;
  for (int frame = 0; frame < 2; ++frame) {
    Hidden h = frame == 0 ? plant.h : hide(plant.h.A, plant.h.b, random_invertible(rng, 3));
    const std::string spec = write_spec_file("form_tune_" + std::to_string(frame) + ".json", lti_spec(h, plant.keys).dump());
    const std::string design = dir + "/design" + std::to_string(frame) + ".json";
    auto t = run_pbound("tune " + spec + " -o " + design + " --json", 120);
    ASSERT_EQ(t.exit_code, 0) << t.out;
    const std::string log = dir + "/design" + std::to_string(frame) + ".jsonl";
    auto c = run_pbound("certify " + design + " --proof-log " + log + " --json", 120);
    ASSERT_EQ(c.exit_code, 0) << c.out;
    EXPECT_EQ(nlohmann::json::parse(c.out)["status"], "CERTIFIED") << c.out;
    auto k = run_pbound("check " + log + " --json", 120);
    ASSERT_EQ(k.exit_code, 0) << k.out;
    // The checker's own reading of the log: every claimed verdict holds.
    const nlohmann::json checked = nlohmann::json::parse(k.out);
    EXPECT_EQ(checked["status"], "OK") << k.out;
    ASSERT_FALSE(checked["claims"]["verdicts"].empty()) << k.out;
    for (const auto& v : checked["claims"]["verdicts"]) EXPECT_TRUE(v["holds"].get<bool>()) << "order " << v["order"] << ": " << k.out;
    auto tight = run_pbound("tune " + spec + " --tight --quiet --json", 300);
    ASSERT_EQ(tight.exit_code, 0) << tight.out;
    nlohmann::json j = nlohmann::json::parse(tight.out);
    EXPECT_EQ(j["status"], "CERTIFIED");
    EXPECT_EQ(j["objective"], "decay_rate");
    betas.push_back(j["beta"].get<std::string>());
  }
  EXPECT_EQ(betas[0], betas[1]);
}

TEST(FormTuneCli, BadInvariantFormsAndObjectivesExitTwoWithOneLine) {
  Plant plant = case2_plants()[0];
  int written = 0;
  auto with = [&](nlohmann::json extra) {
    nlohmann::json s = lti_spec(plant.h, plant.keys);
    for (auto it = extra.begin(); it != extra.end(); ++it) s[it.key()] = it.value();
    return write_spec_file("form_bad_" + std::to_string(++written) + ".json", s.dump());
  };
  struct Case {
    std::string args, names;
  };
  const std::string chain = source_path("examples/lti_double_integrator_rotated.json");
  nlohmann::json chain_spec = nlohmann::json::parse(std::ifstream(chain));
  chain_spec["invariant_form"] = {"1"};
  const std::string chain_with_form = write_spec_file("form_bad_chain.json", chain_spec.dump());
  for (const Case& c : std::vector<Case>{
           {"certify " + with({{"invariant_form", {"1", "2"}}}), "invariant_form"},
           {"certify " + with({{"invariant_form", {"-1"}}}), "invariant_form"},
           {"certify " + with({{"invariant_form", "1"}}), "invariant_form"},
           {"certify " + with({{"invariant_form", {"1"}}, {"metric_scale", "2"}}), "metric_scale"},
           {"certify " + chain_with_form, "invariant_form"},
           {"tune " + with({}) + " --objective fastest", "--objective"},
       }) {
    auto r = run_pbound(c.args, 60);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out;
    EXPECT_EQ(pbound::testing::line_count(r.out), 1) << r.out;
    EXPECT_NE(r.out.find(c.names), std::string::npos) << r.out;
  }
}

// Case 1: the triple integrator with a Hurwitz block behind three random frames; tune by decay
// rate with the mu^max free (the recursion's lambda_min per design) picks the same mu^max and
// lambda, and so the same rate, in every frame.
TEST(FormTuneCli, HiddenChainInThreeFramesGetsTheSameMuLambdaAndDecayRate) {
  nlohmann::json keys = nlohmann::json::parse(std::ifstream(source_path("examples/triple_integrator.json")));
  keys.erase("system");
  keys.erase("lambda");
  keys.erase("simulation");
  const Hidden chain{mat({{0, 1, 0, 0, 0}, {0, 0, 1, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 1, -1, 2}, {1, 0, 0, -2, -1}}),
                     vec({0, 0, 1, 1, 0})};
  std::mt19937 rng(13);
  std::optional<nlohmann::json> first;
  for (int frame = 0; frame < 3; ++frame) {
    Hidden h = frame == 0 ? chain : hide(chain.A, chain.b, random_invertible(rng, 5));
    const std::string spec = write_spec_file("form_chain_" + std::to_string(frame) + ".json", lti_spec(h, keys).dump());
    auto r = run_pbound("tune " + spec + " --free mu_max --json", 120);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["status"], "CERTIFIED") << r.out;
    EXPECT_EQ(j["objective"], "decay_rate");
    EXPECT_GE(j["decay_rate"].get<double>(), j["spec_decay_rate"].get<double>()) << r.out;
    if (!first) {
      first = j;
    } else {
      EXPECT_EQ(j["lambda"], (*first)["lambda"]) << "frame " << frame;
      EXPECT_EQ(j["mu_max"], (*first)["mu_max"]) << "frame " << frame;
      EXPECT_EQ(j["decay_rate"], (*first)["decay_rate"]) << "frame " << frame;
    }
  }
}
