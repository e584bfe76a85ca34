// The sup search (optimize/sup_search.h) and `pbound measure`: it finds at least a known value,
// never exceeds the chain certificate, is deterministic under a seed, shows the failing
// feedbacks' growth, and rejects bad input with exit code 2 and one line.
#include <gtest/gtest.h>

#include <fstream>

#include "certify/chain_certificate.h"
#include "certify/skew_certificate.h"
#include "closed_loops_for_tests.h"
#include "catalog/failing_feedbacks.h"
#include "numeric/jets.h"
#include "optimize/sup_search.h"
#include "exact/rational_convert.h"

using namespace pbound;
using pbound::testing::q;
using pbound::testing::run_pbound;
using pbound::testing::write_spec_file;
using pbound::testing::source_path;

namespace {
SearchOptions small_budget() {
  SearchOptions o;
  o.max_evals = 6000;
  o.starts = 3;
  return o;
}
}  // namespace

TEST(SupSearch, ChainFindsAtLeastAKnownValueAndStaysBelowTheCertificate) {
  ChainProblem pr = parse_chain_problem(load_spec_file(source_path("examples/triple_integrator.json")));
  ChainCertificate cert = chain_certificate(pr);
  ClosedLoop L = chain_closed_loop(cert.feedback, 2);
  ChainBox box(cert.feedback, {q(2), q(2), q(2)});
  SearchReport rep = search_sup(L, box, small_budget());
  ASSERT_EQ(rep.orders.size(), 2u);
  // |U^(j)| at a fixed state, exactly: the sup is at least this.
  JetEvaluator<Rational> exact(L, 2);
  auto known = exact.derivatives(std::vector<Rational>{q(31, 10), q(-6, 5), q(2, 5)});
  for (int j = 1; j <= 2; ++j) {
    const OrderResult& r = rep.orders[j - 1];
    EXPECT_GE(r.sup_found, abs_q(known[j]).get_d()) << j;
    EXPECT_LE(r.sup_found, cert.bounds.P[j - 1](Rational(1) / cert.lambda_used).get_d()) << j;
    // The witness reproduces the value it reports.
    JetEvaluator<double> jet(L, 2);
    EXPECT_DOUBLE_EQ(std::fabs(jet.derivatives(r.witness)[j]), r.sup_found);
    EXPECT_LE(r.evals, 6000 + 100);  // the cap is checked once per Ipopt iteration
  }
}

TEST(SupSearch, SameSeedGivesTheSameResult) {
  ClosedLoop L = pbound::testing::paper_triple_loop();
  ChainBox box(pbound::testing::paper_chain_feedback(q(13, 2)), {q(2), q(2), q(2)});
  SearchReport a = search_sup(L, box, small_budget()), b = search_sup(L, box, small_budget());
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(a.orders[j].sup_found, b.orders[j].sup_found);
    EXPECT_EQ(a.orders[j].witness, b.orders[j].witness);
    EXPECT_EQ(a.orders[j].evals, b.orders[j].evals);
  }
}

TEST(SupSearch, SkewSupIsApproachedAtInfinityNearFiveBeta) {
  // Far from the origin nu ~ -beta x2/|x| and the state turns at rate 5, so |U'| -> 5 beta |cos|.
  ClosedLoop L = pbound::testing::paper_oscillator_loop(q(7, 20));
  SearchReport rep = search_sup(L, Compactified{2}, small_budget());
  EXPECT_GE(rep.orders[0].sup_found, 1.75 * (1 - 1e-6));
  EXPECT_TRUE(rep.orders[0].at_infinity_cap);
  // A value found is a value of |U'|, so it cannot exceed Theorem 2's certified bound M_1(beta).
  SkewProblem pr = pbound::testing::paper_oscillator_problem();
  pr.beta = q(7, 20);
  const SkewCertificate cert = skew_certificate(pr);
  EXPECT_LE(rep.orders[0].sup_found, cert.M[0](q(7, 20)).get_d() * (1 + 1e-12)) << "M_1(7/20) = " << cert.M[0](q(7, 20));
}

TEST(SupSearch, SSYFeedbackDerivativeGrowsWithTheRadius) {
  ClosedLoop L = parse_ssy_double_integrator(nlohmann::json::parse(
      R"({"system":{"type":"ssy_double_integrator"},"p":1,"a":"1","b":"1","c":"1","d":"1","saturation":{"type":"paper_quartic"}})"));
  double prev = 0;
  for (double R : {10.0, 100.0, 1000.0}) {
    double s = search_sup(L, Ball{2, R}, small_budget()).orders[0].sup_found;
    // Remark 1: at x = (-x20, x20) with sigma1'(x20) = 0, |U'| = |x20 + U| >= |x20| - 2.
    EXPECT_GE(s, R / std::sqrt(2.0) - 2);
    EXPECT_GT(s, 5 * prev);
    prev = s;
  }
}

TEST(MeasureCli, JsonHasDerivativesWithCertifiedAndRatio) {
  auto r = run_pbound("measure " + source_path("examples/triple_integrator.json") + " --json --max-evals 3000");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["derivatives"].size(), 2u);
  for (const auto& d : j["derivatives"]) {
    // Search results are numbers, the certificate's bound exact (docs/output-format.md).
    EXPECT_TRUE(d["sup_found"].is_number());
    EXPECT_TRUE(d["certified"].is_string());
    EXPECT_TRUE(d["ratio"].is_number());
    EXPECT_EQ(d["witness"].size(), 3u);
    EXPECT_LE(pbound::Rational(d["sup_found"].get<double>()), pbound::parse_rational(d["certified"].get<std::string>()));
    EXPECT_GE(d["ratio"].get<double>(), 1.0);
  }
}

namespace {

void expect_one_line_exit_2(const std::string& args, const std::string& needle) {
  auto r = run_pbound(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
  EXPECT_EQ(pbound::testing::line_count(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(needle), std::string::npos) << r.out;
}
}  // namespace

TEST(MeasureCli, BadInputsExitWithCode2AndOneLine) {
  std::string tri = source_path("examples/triple_integrator.json");
  std::string osc = source_path("examples/harmonic_oscillator.json");
  expect_one_line_exit_2("measure " + tri + " --lambda 1/2", "--lambda");
  expect_one_line_exit_2("measure " + tri + " --lambda abc", "--lambda");
  expect_one_line_exit_2("measure " + tri + " --beta 1", "--beta");
  expect_one_line_exit_2("measure " + osc + " --lambda 2", "--lambda");
  expect_one_line_exit_2("measure " + osc + " --beta -1", "--beta");
  expect_one_line_exit_2("measure " + tri + " --max-evals 5", "--max-evals");
  expect_one_line_exit_2("measure " + tri + " --radius -3", "--radius");
  expect_one_line_exit_2("measure " + tri + " --time-limit -1", "--time-limit");
  expect_one_line_exit_2("measure /nonexistent.json", "spec");
  std::string ssy = R"({"system":{"type":"ssy_double_integrator"},"p":1,"a":"1","b":"0","c":"1","d":"1","saturation":{"type":"paper_quartic"}})";
  expect_one_line_exit_2("measure " + write_spec_file("ssy_b0", ssy), "b: must be > 0");
  std::string ssy_extra = R"({"system":{"type":"ssy_double_integrator"},"p":1,"a":"1","b":"1","c":"1","d":"1","e":"1","saturation":{"type":"paper_quartic"}})";
  expect_one_line_exit_2("measure " + write_spec_file("ssy_extra", ssy_extra), "e");
  std::string osc_p3 = R"({"system":{"type":"oscillator_saturated"},"p":3,"saturation":{"type":"paper_quartic"}})";
  expect_one_line_exit_2("measure " + write_spec_file("osc_p3", osc_p3), "saturation");  // quartic is not C^3
  std::string osc_nosat = R"({"system":{"type":"oscillator_saturated"},"p":1})";
  expect_one_line_exit_2("measure " + write_spec_file("osc_nosat", osc_nosat), "saturation");
  expect_one_line_exit_2("measure " + write_spec_file("unknown", R"({"system":{"type":"pendulum"}})"), "system.type");
}
