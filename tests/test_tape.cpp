// The recording scalar (numeric/tape.h): a tape recorded from the jets computes the jets. The
// exported C code is printed from these tapes, so this is what makes it the engine's jets.
#include <gtest/gtest.h>

#include <random>

#include "interval/interval.h"
#include "numeric/jets.h"
#include "numeric/tape.h"
#include "optimize/certified_loop.h"
#include "input/spec.h"
#include "test_support.h"

namespace pbound {
namespace {

using testing::source_path;

ClosedLoop example_loop(const std::string& name) {
  return certified_loop(load_spec_file(source_path("examples/" + name + ".json")), "", "").loop;
}

// Random rational states at scales 1e-3..1e6, so that saturations meet every piece.
std::vector<std::vector<Rational>> random_states(int n, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<long> num(-1000000, 1000000);
  std::uniform_int_distribution<int> decade(-3, 6);
  std::vector<std::vector<Rational>> xs;
  for (int k = 0; k < count; ++k) {
    const int d = decade(rng);
    Rational scale = d >= 0 ? Rational(static_cast<long>(std::pow(10, d))) : Rational(1, static_cast<long>(std::pow(10, -d)));
    std::vector<Rational> x;
    for (int i = 0; i < n; ++i) x.push_back(Rational(num(rng), 1000000) * scale);
    xs.push_back(x);
  }
  return xs;
}

// Chains (and lti Case 1, whose feedback is a nested saturation of the plant's states): every
// derivative of the tape, run exactly, is the exact jet's, at random states.
TEST(Tape, ExactEvaluationOfTheRecordedTapeIsTheExactJet) {
  for (std::string ex : {"triple_integrator", "hermite_chain", "piecewise_chain", "lti_double_integrator_rotated"}) {
    ClosedLoop loop = example_loop(ex);
    Tape tape = record_derivatives(loop, loop.p);
    ASSERT_EQ(static_cast<int>(tape.outputs.size()), loop.p + 1) << ex;
    JetEvaluator<Rational> jet(loop, loop.p);
    int saturated = 0;
    for (const auto& x : random_states(loop.n, 300, 5)) {
      std::vector<Rational> want = jet.derivatives(x), got = evaluate(tape, x);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t j = 0; j < want.size(); ++j) ASSERT_EQ(got[j], want[j]) << ex << " order " << j << " at x = " << pbound::testing::text_of(x);
      saturated += want[1] == 0;
    }
    EXPECT_GT(saturated, 10) << ex << ": the outer saturation's constant piece was never met";
  }
}

// The rational-decay law ((1 + |x|^2)^(-alpha), irrational in general): the tape in doubles lies
// within the engine's interval enclosure of every derivative, up to double rounding.
TEST(Tape, DoubleEvaluationOfASkewTapeLiesInTheIntervalJet) {
  for (std::string ex : {"harmonic_oscillator", "skew_two_frequencies", "harmonic_oscillator_alpha_three_quarters",
                         "lti_oscillator_rotated"}) {
    ClosedLoop loop = example_loop(ex);
    Tape tape = record_derivatives(loop, loop.p);
    JetEvaluator<Interval> jet(loop, loop.p);
    for (const auto& xq : random_states(loop.n, 300, 9)) {
      std::vector<double> x;
      std::vector<Interval> xi;
      for (const auto& q : xq) {
        x.push_back(q.get_d());
        xi.push_back(Interval(q.get_d()));
      }
      std::vector<double> got = evaluate(tape, x);
      std::vector<Interval> want = jet.derivatives(xi);
      for (std::size_t j = 0; j < want.size(); ++j) {
        const double slack = 1e-12 * std::max(std::fabs(want[j].lo()), std::fabs(want[j].hi())) + 1e-300;
        EXPECT_GE(got[j], want[j].lo() - slack) << ex << " order " << j << " at x = " << pbound::testing::text_of(x);
        EXPECT_LE(got[j], want[j].hi() + slack) << ex << " order " << j << " at x = " << pbound::testing::text_of(x);
      }
    }
  }
}

TEST(Tape, ConstantsFoldExactlyAndRepeatedOperationsAreOneNode) {
  Tape tape;
  TapeScope scope(tape);
  Traced x = Traced::state(0);
  Traced a = Traced(1) / Traced(3) * Traced(3);  // exactly 1: no operation recorded
  EXPECT_TRUE(tape.is_constant(a.id()));
  EXPECT_EQ(tape.constant_value(a.id()), 1);
  Traced y = x * Traced(2) + Traced(0), z = Traced(2) * x;
  EXPECT_EQ(y.id(), z.id());  // 0 + 2x and x * 2 are the same node
  tape.outputs = {(y - z).id()};
  EXPECT_TRUE(tape.is_constant(tape.outputs[0]));  // y - y folds to 0
}

}  // namespace
}  // namespace pbound
