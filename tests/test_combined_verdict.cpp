// Tight verdicts from both proven bounds: where the exact certificate (recursion, hemisphere)
// and the branch-and-bound both bound an order, the verdict uses the better one. The undamped
// mass-spring (eigenvalues +-2i) at its hemisphere beta has sup |U| = c0 beta = R_0 exactly (the
// amplitude binds, approached at infinity): no search can prove it below R_0, the exact
// certificate does.
#include <gtest/gtest.h>

#include <regex>

#include "numeric/closed_loop.h"
#include "numeric/jets.h"
#include "optimize/certified_loop.h"
#include "optimize/lti_tight.h"
#include "optimize/tight_tune.h"
#include "input/spec.h"
#include "test_support.h"

namespace pbound {
namespace {

using testing::run_pbound;

const char* kMassSpring = R"({"name": "undamped mass-spring", "system": {"type": "lti", "A": [["0", "1"], ["-4", "0"]], "b": ["0", "1"]},
  "p": 1, "R": ["1", "20"], "alpha": "1/2"})";

TEST(CombinedVerdict, TheMassSpringsAmplitudeIsCertifiedByTheExactBoundTheSearchCannotReach) {
  CertifiedLoop c = certified_loop(json::parse(kMassSpring), "", "");
  ASSERT_TRUE(c.lti && c.skew);
  ASSERT_EQ(c.skew->beta_max.binding_order, 0) << "the amplitude must bind for this test to mean anything";
  TightRequest req;
  req.bnb.max_boxes = 200000;  // the search alone stays UNDECIDED whatever the budget
  std::vector<TightOrder> orders = lti_tight_orders(*c.lti, req);
  ASSERT_EQ(orders.size(), 2u);
  const TightOrder& u = orders[0];
  ASSERT_TRUE(u.exact.has_value());
  EXPECT_TRUE(u.exact->holds);
  EXPECT_EQ(u.exact->source, "hemisphere");
  EXPECT_EQ(combined_status(u), TightStatus::Certified);
  EXPECT_NE(u.status, TightStatus::Certified) << "the search alone cannot prove sup |U| <= R_0 when they are equal";
  EXPECT_LE(u.bnb.lower, u.exact->upper) << "two proven bounds: the witness lies below the exact bound";
  EXPECT_LE(combined_upper(u), u.bnb.upper);
  EXPECT_EQ(overall(orders), TightStatus::Certified);
  // Both bounds in CertifiedLoop: the better one per order, and every order holds.
  set_tight(c, orders);
  EXPECT_TRUE(c.all_hold());
}

TEST(CombinedVerdict, TuningTheMassSpringIsCertifiedAndRefutedNeighbourIsExact) {
  CertifiedLoop c = certified_loop(json::parse(kMassSpring), "", "");
  TightTuneResult r = tune_skew_tight(*c.skew, TightRequest{}, 0.01);
  ASSERT_EQ(r.status, TightStatus::Certified);
  EXPECT_GE(r.gain, c.skew->beta_max.lower);
  ASSERT_TRUE(r.refuted && r.refuting);
  EXPECT_EQ(r.refuting->status, TightStatus::Violated);
  EXPECT_GT(r.refuting->bnb.lower, r.refuting->R);
  // The refutation recomputed apart from the search: exact rational jets of the loop at the
  // refuted beta, at the witness state, exceed R_j.
  const TightOrder& v = *r.refuting;
  ASSERT_FALSE(v.witness_state.empty()) << "a refutation at infinity";
  JetEvaluator<Rational> jet(skew_closed_loop(c.skew->problem, *r.refuted), v.order);
  const Rational value = jet.derivatives(v.witness_state)[static_cast<std::size_t>(v.order)];
  EXPECT_GT(abs_q(value), v.R) << "U^(" << v.order << ") = " << value << " at beta = " << *r.refuted;
}

TEST(CombinedVerdict, CertifyTightLinesShowTheirOwnTimeAndTheDecidingCertificate) {
  auto r = run_pbound("certify " + testing::write_spec_file("mass_spring", kMassSpring) + " --tight", 120);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("U^(0): CERTIFIED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the hemisphere certificate proves max |U^(0)|"), std::string::npos) << r.out;
  std::regex line(R"(U\^\((\d)\): \w+ .*, ([0-9.]+) s[,)])");
  int lines = 0;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), line); it != std::sregex_iterator(); ++it) ++lines;
  EXPECT_EQ(lines, 2) << r.out;
}

TEST(CombinedVerdict, AnUndecidedOrderSaysWhatStoppedItAndHowFarItIsFromDeciding) {
  // The paper's lambda = 6.5 with a tiny box budget: U'' (recursion 59.45 > 18) stays UNDECIDED.
  auto r = run_pbound("certify " + testing::source_path("examples/triple_integrator.json") + " --tight --max-boxes 40", 120);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ASSERT_NE(r.out.find("UNDECIDED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the proven bound must fall by"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("The box budget stopped the search after"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("raise --max-boxes"), std::string::npos) << "advice is measured, not a reflex";
}

}  // namespace
}  // namespace pbound
