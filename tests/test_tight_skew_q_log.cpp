// Tight proof logs of a skew system with q > 1 (alpha = 3/4, 2 alpha - 1 = 1/2): the witness's
// tau = (1 + |x|^2)^(-1/4) is irrational, so its fact gives the state, an interval holding tau
// and a rational lower bound on |U^(j)|, which the checker proves (check/tight_skew_rules.cpp).
// The honest log passes `pbound check`; a moved state, a lower bound above the true |U^(j)| and
// a tau interval missing the root are each rejected at the witness fact.
#include <gtest/gtest.h>

#include <fstream>

#include "check/checker.h"
#include "exact/rational.h"
#include "proof/format/proof_log.h"
#include "forge.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;

const std::string& q2_log_path() {
  static const std::string path =
      shared_proof_log("tight_oscillator_q2", source_path("examples/harmonic_oscillator_alpha_three_quarters.json") + " --tight --gap 0.2");
  return path;
}

std::vector<Fact> q2_log() {
  std::ifstream in(q2_log_path());
  return read_proof_log(in);
}

Fact& witness_of(std::vector<Fact>& log, int order) {
  for (auto& f : log)
    if (f.rule == "tight.skew.witness" && f.data.value("order", -1) == order) return f;
  throw std::runtime_error("no witness of that order");
}

// The id of the first failing fact, or "" when the log passes.
std::string first_failure(std::vector<Fact> log) {
  restate(log);  // a forger rewrites the statements too
  check::CheckResult r = check::check_log(log);
  return r.ok ? "" : r.failure->id;
}

TEST(SkewTightQLog, TheAlphaThreeQuartersLogPassesTheCheckerWithProvenWitnessLowerBounds) {
  RunResult r = run_pbound("check " + q2_log_path() + " --json", 120);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["claims"]["orders"].size(), 2u);
  std::vector<Fact> log = q2_log();
  for (const auto& o : j["claims"]["orders"]) {
    EXPECT_EQ(o["status"], "CERTIFIED");
    const Fact& w = witness_of(log, o["order"].get<int>());
    ASSERT_TRUE(w.data["point"].is_null());  // tau is irrational: no rational hemisphere point
    EXPECT_FALSE(w.data.contains("value"));
    EXPECT_EQ(parse_rational(o["lower"]), parse_rational(w.data["lower"]));
    EXPECT_GT(parse_rational(w.data["lower"]), 0);
    EXPECT_LE(parse_rational(o["lower"]), parse_rational(o["upper"]));
  }
}

TEST(SkewTightQLog, AMovedWitnessStateIsRejectedAtTheWitness) {
  for (int order : {0, 1}) {
    std::vector<Fact> log = q2_log();
    Fact& w = witness_of(log, order);
    w.data["x"][1] = exact_string(Rational(parse_rational(w.data["x"][1]) + Rational(1, 64)));
    EXPECT_EQ(first_failure(log), w.id) << "order " << order;
  }
}

TEST(SkewTightQLog, ALowerBoundAboveTheTrueValueIsRejectedAtTheWitness) {
  for (int order : {0, 1}) {
    std::vector<Fact> log = q2_log();
    Fact& w = witness_of(log, order);
    // lower is within 2^-64 of |U^(j)|: a thousandth more is above it.
    w.data["lower"] = exact_string(Rational(parse_rational(w.data["lower"]) * Rational(1001, 1000)));
    EXPECT_EQ(first_failure(log), w.id) << "order " << order;
  }
}

// The same lower bound, a thousandth above |U^(j)|, with a tau interval that still holds the
// root but reaches far from it on either side, at the witness's state and at its opposite
// (U^(j) is odd: the same |value|, the other sign): the range of Q over the interval is wider
// there, and the checker must still find the band (-lower, lower) around the true value. At
// -x, with the log's own lower, the claim is true and is accepted.
TEST(SkewTightQLog, ALowerBoundAboveTheTrueValueIsRejectedWhateverTheTauIntervalHoldingTheRoot) {
  for (int order : {0, 1}) {
    for (int sign : {1, -1}) {
      std::vector<Fact> honest = q2_log();
      Fact& h = witness_of(honest, order);
      for (auto& xi : h.data["x"]) xi = exact_string(Rational(sign * parse_rational(xi)));
      EXPECT_EQ(first_failure(honest), "") << "order " << order << ", sign " << sign;
      const Rational a = parse_rational(h.data["tau"][0]), b = parse_rational(h.data["tau"][1]);
      for (int k = 1; k <= 12; ++k) {
        const Rational far = Rational(1, 1 << k);
        for (const auto& [lo, hi] : {std::pair<Rational, Rational>{a * (1 - far), b}, {a, b + (1 - b) * far}, {a * (1 - far), b + (1 - b) * far}}) {
          std::vector<Fact> log = honest;
          Fact& w = witness_of(log, order);
          w.data["lower"] = exact_string(Rational(parse_rational(w.data["lower"]) * Rational(1001, 1000)));
          w.data["tau"] = {exact_string(lo), exact_string(hi)};
          EXPECT_EQ(first_failure(log), w.id) << "order " << order << ", sign " << sign << ", tau in [" << lo << ", " << hi << "]";
        }
      }
    }
  }
}

TEST(SkewTightQLog, ATauIntervalMissingTheRootIsRejectedAtTheWitness) {
  std::vector<Fact> log = q2_log();
  Fact& w = witness_of(log, 0);
  Rational hi = parse_rational(w.data["tau"][1]);
  w.data["tau"] = {exact_string(hi), exact_string(Rational((hi + 1) / 2))};  // above the root
  EXPECT_EQ(first_failure(log), w.id);

  std::vector<Fact> log2 = q2_log();
  Fact& w2 = witness_of(log2, 1);
  Rational lo = parse_rational(w2.data["tau"][0]);
  w2.data["tau"] = {exact_string(Rational(lo / 2)), exact_string(lo)};  // below it
  EXPECT_EQ(first_failure(log2), w2.id);
}

TEST(SkewTightQLog, AValueInPlaceOfTheProvenLowerIsRejected) {
  std::vector<Fact> log = q2_log();
  Fact& w = witness_of(log, 0);
  w.data["value"] = w.data["lower"];  // an algebraic witness has no rational value to give
  EXPECT_EQ(first_failure(log), w.id);
}

}  // namespace
}  // namespace pbound
