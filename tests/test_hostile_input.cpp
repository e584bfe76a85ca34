// Hostile and extreme inputs (found by an adversarial review of the skew certificate and the
// measurement code): pbound must answer, or refuse with exit code 2 and one line, never crash,
// hang, or return a NaN witness.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>

#include "certify/chain_certificate.h"
#include "closed_loops_for_tests.h"
#include "interval/interval.h"
#include "numeric/jets.h"
#include "optimize/search_domain.h"
#include "optimize/sup_search.h"
#include "test_support.h"
#include "exact/rational_convert.h"

using namespace pbound;
using pbound::testing::q;
using pbound::testing::RunResult;
using pbound::testing::run_pbound;
using pbound::testing::write_spec_file;
using pbound::testing::source_path;
using pbound::testing::expect_checked_answer_or_refusal;

namespace {

std::string oscillator_spec(const std::string& A01, const std::string& R0, const std::string& R1,
                            const std::string& alpha) {
  return R"({"system": {"type": "skew_symmetric", "A": [["0", ")" + A01 + R"("], ["-)" + A01 +
         R"(", "0"]], "b": ["0", "1"]}, "p": 1, "R": [")" + R0 + R"(", ")" + R1 + R"("], "alpha": ")" + alpha +
         R"("})";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Interval: conversions from Rational.

// interval.cpp Interval::enclose: q.get_d() is +inf for |q| >= 2^1024 and Rational(inf) makes
// GMP raise SIGFPE. The enclosure of such a q is [DBL_MAX, +inf] (or [-inf, -DBL_MAX]).
TEST(HostileInput, IntervalEncloseOfARationalBeyondTheDoubleRangeIsAnEnclosureNotACrash) {
  EXPECT_EXIT(
      {
        Rational big = parse_rational("1e400");
        Interval e = Interval::enclose(big);
        Interval m = Interval::enclose(Rational(-big));
        bool ok = e.contains(big) && m.contains(Rational(-big));
        std::exit(ok ? 0 : 3);
      },
      ::testing::ExitedWithCode(0), "");
}

// ---------------------------------------------------------------------------------------------
// NaN handling in the jets and the search.

// saturation_jet.cpp piece_for: a NaN argument fails every `key <= khi` test and falls through
// to the last (constant) piece, so the double jet of a NaN state is finite (U = -a_n sigma_max,
// U' = U'' = 0). A NaN state must give NaN, so that the search's isfinite check rejects it.
TEST(HostileInput, JetsDoubleJetOfANaNStateIsNotFinite) {
  ClosedLoop L = pbound::testing::paper_triple_loop();
  JetEvaluator<double> jet(L, 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> D = jet.derivatives(std::vector<double>{nan, 0.0, 0.0});
  for (int j = 0; j <= 2; ++j) EXPECT_FALSE(std::isfinite(D[j])) << "order " << j << ": " << D[j];
}

// sup_search.cpp Objective::value checks only that |U^(j)| is finite, never the state: with
// lambda = 1e400 the gain matrix's inverse overflows in double, every searched state is NaN,
// and (because of the previous defect) the NaN state becomes the witness with value 0.
TEST(HostileInput, SearchWitnessIsAlwaysAFiniteState) {
  ChainProblem pr = parse_chain_problem(load_spec_file(source_path("examples/triple_integrator.json")));
  pr.lambda = parse_rational("1e400");
  ChainCertificate cert = chain_certificate(pr);
  ClosedLoop loop = chain_closed_loop(cert.feedback, pr.p);
  std::vector<Rational> S;
  for (const auto& sp : cert.constants.sigma) S.push_back(sp.S);
  SearchOptions o;
  o.max_evals = 300;
  o.starts = 1;
  SearchReport rep = search_sup(loop, ChainBox(cert.feedback, S), o);
  ASSERT_EQ(rep.orders.size(), 2u);  // U' and U'': no order dropped
  for (const auto& r : rep.orders) {
    EXPECT_TRUE(std::isfinite(r.sup_found) && r.sup_found >= 0) << "order " << r.order << ": sup found " << r.sup_found;
    EXPECT_TRUE(r.witness.empty() || r.witness.size() == 3u) << "order " << r.order << ": a witness of " << r.witness.size() << " coordinates";
    for (double w : r.witness) EXPECT_TRUE(std::isfinite(w)) << "order " << r.order << ": witness coordinate " << w;
  }
}

// The same through the CLI: measure_run.cpp verified_lower builds Interval(NaN) and the run ends
// with "internal error: Interval: lower end above upper end (or NaN)", exit code 1.
TEST(HostileInput, MeasureHugeLambdaIsAnAnswerOrBadInputNotAnInternalError) {
  RunResult r = run_pbound("measure " + source_path("examples/triple_integrator.json") + " --lambda 1e400 --max-evals 300",
                           60, 2000000);
  // Refused (lambda has over 1000 bits), in one line, naming the option.
  EXPECT_EQ(r.exit_code, 2) << r.out.substr(0, 400);
  EXPECT_EQ(pbound::testing::line_count(r.out), 1) << r.out.substr(0, 400);
  EXPECT_NE(r.out.find("--lambda"), std::string::npos) << r.out.substr(0, 400);
}

// ---------------------------------------------------------------------------------------------
// Time limit.

// sup_search.cpp search_sup: duration_cast<steady_clock::duration>(time_limit seconds)
// overflows int64 nanoseconds for time_limit >= ~9.2e9, the deadline lands in the past and the
// polish is skipped with time_hit = true although the search took well under a second.
TEST(HostileInput, SearchALargeTimeLimitDoesNotCutTheSearch) {
  ClosedLoop L = pbound::testing::paper_oscillator_loop(q(7, 20));
  SearchOptions o;
  o.max_evals = 2000;
  o.starts = 2;
  o.time_limit = 1e10;  // finite and >= 0, accepted by measure --time-limit
  SearchReport rep = search_sup(L, Compactified{2}, o);
  ASSERT_EQ(rep.orders.size(), 1u);
  EXPECT_FALSE(rep.orders[0].time_hit);
  EXPECT_GT(rep.orders[0].polish_evals, 0);
}

// ---------------------------------------------------------------------------------------------
// Hostile skew specs: exit code 2 with one line, or a correct answer in reasonable time.

// skew_certificate.cpp positive_root: `while (Q(hi) <= 0) hi *= 2` doubles 330 000 times for
// R_1 = 1e100000 (parse_rational accepts exponents up to 999999), each time evaluating Q on
// huge rationals.
TEST(HostileInput, SkewHugeDerivativeBoundFinishesOrIsRejectedQuickly) {
  std::string spec = write_spec_file("huge_R1", oscillator_spec("5", "2", "1e100000", "1/2"));
  expect_checked_answer_or_refusal(spec, "R_1 = 1e100000", 20, 2000000);
}

// A tiny R_1 (or huge A entries) makes beta_max ~ 1e-100000: isolate_roots is asked for 2^-64
// relative precision, i.e. ~330 000 bits of absolute precision (real_roots.cpp make_root).
TEST(HostileInput, SkewTinyDerivativeBoundFinishesOrIsRejectedQuickly) {
  std::string spec = write_spec_file("tiny_R1", oscillator_spec("5", "2", "1e-100000", "1/2"));
  expect_checked_answer_or_refusal(spec, "R_1 = 1e-100000", 20, 2000000);
}

TEST(HostileInput, SkewHugeMatrixEntriesFinishOrAreRejectedQuickly) {
  std::string spec = write_spec_file("huge_A", oscillator_spec("1e100000", "2", "2", "1/2"));
  expect_checked_answer_or_refusal(spec, "A entries 1e100000", 20, 2000000);
}

// skew_problem.cpp accepts any alpha >= 1/2; hemisphere_field.cpp then throws std::logic_error
// for 2 alpha - 1 > 64, which main reports as an internal error (exit code 1), not bad input.
TEST(HostileInput, SkewAlphaAboveTheSupportedRangeIsBadInput) {
  for (const std::string alpha : {"33", "1e6"}) {
    std::string spec = write_spec_file("alpha_big", oscillator_spec("5", "2", "2", alpha));
    RunResult r = run_pbound("certify " + spec, 20, 2000000);
    EXPECT_EQ(r.exit_code, 2) << "alpha = " << alpha << ": " << r.out;
    EXPECT_NE(r.out.find("alpha"), std::string::npos) << r.out;
  }
}

// 2 alpha - 1 = m/q with a large q: tau = s^(1/q) gives exponents ~ q in every monomial and the
// monomial sups are (q a_i / N)^(q a_i) ... with q ~ 5000: no answer in minutes, memory grows
// without bound (alpha = 501/1000 takes 2 s, 5001/10000 does not finish in 30 s). For q near
// 2^31, q + 1 + m and 2 q overflow int in hemisphere_field.cpp / skew_certificate.cpp.
TEST(HostileInput, SkewAlphaWithALargeDenominatorFinishesOrIsRejectedQuickly) {
  std::string spec = write_spec_file("alpha_q", oscillator_spec("5", "2", "2", "5001/10000"));
  expect_checked_answer_or_refusal(spec, "alpha = 5001/10000", 20, 2000000);
}

// The parser accepts n <= 32 and p <= 12, but the Lie derivatives have combinatorially many
// terms: n = 8, p = 6 (alpha = 1/2) does not finish in 30 s (0.5 GB and growing); n = 32, p = 12
// exhausts memory. A size guard (or a term budget that ends with exit code 2) is missing.
TEST(HostileInput, SkewAcceptedDimensionAndOrderFinishOrAreRejectedQuickly) {
  std::string A = "[";
  for (int i = 0; i < 8; ++i) {
    A += i ? ", [" : "[";
    for (int k = 0; k < 8; ++k) {
      std::string v = "0";
      if (i % 2 == 0 && k == i + 1) v = std::to_string(i / 2 + 1);
      if (i % 2 == 1 && k == i - 1) v = "-" + std::to_string(i / 2 + 1);
      A += (k ? ", \"" : "\"") + v + "\"";
    }
    A += "]";
  }
  A += "]";
  std::string spec = write_spec_file("n8p6", R"({"system": {"type": "skew_symmetric", "A": )" + A +
                                            R"(, "b": ["1","1","1","1","1","1","1","1"]}, "p": 6,)"
                                            R"( "R": ["1","1","1","1","1","1","1"], "alpha": "1/2"})");
  expect_checked_answer_or_refusal(spec, "n = 8, p = 6", 20, 1500000);
}
