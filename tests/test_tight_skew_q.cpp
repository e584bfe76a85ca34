// Tight bounds for skew-symmetric systems with 2 alpha - 1 not an integer (q > 1,
// optimize/tight_skew.h): exact algebraic values (exact/exact_value.h) decide signs and
// comparisons exactly, the emptiness test never drops a box holding a point of the hemisphere
// |w|^2 + tau^(2q) = 1, the enclosure contains the true sup (a closed form for the amplitude,
// the `measure` search for U'), a witness's exact value lies in the interval jets' enclosure
// of U^(j) at its state (numeric/jets.h: another code path), and the tuned bracket is decided
// exactly.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "certify/skew_certificate.h"
#include "interval/interval_root.h"
#include "numeric/jets.h"
#include "optimize/measure_run.h"
#include "optimize/tight_certify.h"
#include "optimize/tight_skew.h"
#include "optimize/tight_tune.h"
#include "catalog/examples.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;

RealRoot sqrt_two() { return isolate_roots(QPoly(std::vector<Rational>{-2, 0, 1}), Rational(0), Rational(2)).front(); }

TEST(ExactValue, DecidesSignsAndComparisonsOfPolynomialsAtAnAlgebraicNumber) {
  const RealRoot r = sqrt_two();
  const QPoly t = QPoly::monomial(Rational(1), 1);
  ExactValue v(t, r);  // sqrt 2
  ASSERT_FALSE(v.is_rational());
  EXPECT_EQ(v.sign(), 1);
  EXPECT_EQ(v.compare(Rational(141421356, 100000000)), 1);
  EXPECT_EQ(v.compare(Rational(141421357, 100000000)), -1);
  EXPECT_EQ(ExactValue(t * Rational(-1), r).compare_abs(Rational(141421356, 100000000)), 1);
  // Reduced modulo t^2 - 2: t^3 - 2t = 0 and t^2 + 1 = 3 are rationals.
  EXPECT_EQ(ExactValue(QPoly(std::vector<Rational>{0, -2, 0, 1}), r).rational(), 0);
  EXPECT_EQ(ExactValue(QPoly(std::vector<Rational>{1, 0, 1}), r).rational(), 3);
  EXPECT_THROW(v.rational(), std::logic_error);
  // A zero that reduction does not see: sqrt 2 as a root of (t^2 - 2)(t^2 - 3), Q = t^2 - 2.
  RealRoot r4 = isolate_roots(QPoly(std::vector<Rational>{6, 0, -5, 0, 1}), Rational(1), Rational(3, 2)).front();
  ExactValue z(QPoly(std::vector<Rational>{-2, 0, 1}), r4);
  ASSERT_FALSE(z.is_rational());
  EXPECT_EQ(z.sign(), 0);
  EXPECT_EQ(z.compare_abs(Rational(0)), 0);
  EXPECT_EQ(z.abs_lower(), 0);
  // Enclosures and lower bounds are exact bounds: l^2 <= 2 <= h^2.
  QInterval e = v.enclosure(80);
  EXPECT_LE(e.lo * e.lo, 2);
  EXPECT_GE(e.hi * e.hi, 2);
  EXPECT_TRUE(relatively_narrow(e, 80));
  Rational c(1414213562373095, 1000000000000000);  // just below sqrt 2
  Rational l = v.abs_lower_above(c);
  EXPECT_GT(l, c);
  EXPECT_LE(l * l, 2);
  EXPECT_THROW(v.abs_lower_above(Rational(3, 2)), std::logic_error);
}

TEST(IntervalRoot, ContainsTheExactRootOfEveryPointOfTheInterval) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    double a = u(rng), b = a + u(rng) * (1 - a);
    unsigned long k = 1 + trial % 7;
    Interval r = root_interval(Interval(a, b), k);
    Rational lo(r.lo()), hi(r.hi()), pl = 1, ph = 1;
    for (unsigned long i = 0; i < k; ++i) {
      pl *= lo;
      ph *= hi;
    }
    EXPECT_LE(pl, Rational(a)) << k;
    EXPECT_GE(ph, Rational(b)) << k;
    EXPECT_LE(r.hi() - r.lo(), std::pow(b, 1.0 / k) - std::pow(a, 1.0 / k) + 1e-12);
  }
  EXPECT_EQ(root_interval(Interval(0.0), 4).hi(), 0.0);
  EXPECT_THROW(root_interval(Interval(-1.0, 1.0), 2), std::domain_error);
}

SkewCertificate oscillator_with_alpha(const Rational& alpha) {
  SkewProblem p = paper_harmonic_oscillator();
  p.alpha = alpha;
  return skew_certificate(p);
}

// P(y, t) as a polynomial in t at a rational y (the test's own substitution).
QPoly at_w(const MPoly& P, const Rational& beta, const std::vector<Rational>& y) {
  QPoly out;
  for (const auto& [e, c] : P.terms()) {
    Rational m = c(beta);
    for (std::size_t i = 0; i < y.size(); ++i)
      for (int k = 0; k < e[i]; ++k) m *= y[i];
    out += QPoly::monomial(m, e[y.size()]);
  }
  return out;
}

// Exact points of H = {|w|^2 + tau^(2q) = 1}: (y, z) a rational point of the unit circle with
// z >= 0, w = y and tau = z^(1/q) (the root of t^q - z in [0, 1]). A box holds the point iff
// lo_i <= y_i <= hi_i and lo_tau^q <= z <= hi_tau^q, decided exactly. Every box that holds it
// must have an enclosure containing P_j there: never the [0, 0] of an empty box, unless P_j = 0.
TEST(TightSkewQ, TheEmptinessTestNeverDropsABoxHoldingAHemispherePoint) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-3.14159, 3.14159), wd(0, 0.05);  // angles, box widths
  std::uniform_int_distribution<int> edge(0, 3);
  const Rational beta(7, 20);
  for (const Rational& alpha : {Rational(3, 4), Rational(2, 3)}) {
    SkewCertificate cert = oscillator_with_alpha(alpha);
    const int q = cert.field.q;
    ASSERT_GT(q, 1);
    for (int order = 0; order <= 1; ++order) {
      SkewTightObjective obj(cert, beta, order);
      auto ev = obj.evaluator();
      int held = 0;
      for (int k = 0; k < 150; ++k) {
        // A rational point (a, z) of the circle with z >= 0 (|u| <= 1), and w = a (c, s) with
        // (c, s) a rational point of the circle: |w|^2 + z^2 = 1.
        Rational uu = round_dyadic(Rational(std::tan(ang(rng) / 4)), 30, Rounding::Nearest);
        Rational vv = round_dyadic(Rational(std::tan(ang(rng) / 2)), 30, Rounding::Nearest);
        if (abs_q(uu) > 1) continue;
        Rational a = 2 * uu / (1 + uu * uu), z = (1 - uu * uu) / (1 + uu * uu);
        std::vector<Rational> y = {Rational(a * (1 - vv * vv) / (1 + vv * vv)), Rational(a * 2 * vv / (1 + vv * vv))};
        ASSERT_EQ(y[0] * y[0] + y[1] * y[1] + z * z, 1);
        std::vector<Rational> f(static_cast<std::size_t>(q) + 1);
        f[0] = -z;
        f.back() = 1;
        RealRoot tau = z == 0 ? RealRoot{QPoly::monomial(Rational(1), 1), Rational(0), Rational(0)}
                              : isolate_roots(QPoly(f), Rational(0), Rational(1)).front();
        ExactValue value(at_w(cert.U.at(order), beta, y), tau);
        // A box around it, sometimes with an edge exactly at the point's double neighbours.
        std::vector<double> lo(3), hi(3);
        const double c[3] = {y[0].get_d(), y[1].get_d(), std::pow(z.get_d(), 1.0 / q)};
        for (int i = 0; i < 3; ++i) {
          double w = edge(rng) == 0 ? 0 : wd(rng);
          lo[i] = std::max(i == 2 ? 0.0 : -1.0, edge(rng) == 1 ? std::nextafter(c[i], -2.0) : c[i] - w);
          hi[i] = std::min(1.0, edge(rng) == 2 ? std::nextafter(c[i], 2.0) : c[i] + w);
        }
        Rational tl = 1, th = 1;
        for (int i = 0; i < q; ++i) {
          tl *= Rational(lo[2]);
          th *= Rational(hi[2]);
        }
        bool inside = tl <= z && z <= th;
        for (int i = 0; i < 2; ++i) inside = inside && Rational(lo[i]) <= y[i] && y[i] <= Rational(hi[i]);
        if (!inside) continue;
        ++held;
        Interval e = ev->enclose(lo, hi);
        EXPECT_GE(value.compare(Rational(e.lo())), 0) << "alpha " << alpha << " order " << order << " point " << k << " (y " << pbound::testing::text_of(y) << ", z " << z << ") box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi);
        EXPECT_LE(value.compare(Rational(e.hi())), 0) << "alpha " << alpha << " order " << order << " point " << k << " (y " << pbound::testing::text_of(y) << ", z " << z << ") box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi);
      }
      EXPECT_GE(held, 50);
    }
  }
}

const SkewCertificate& three_quarters() {
  static const SkewCertificate cert = oscillator_with_alpha(Rational(3, 4));
  return cert;
}

// At infinity (|w| >= 1) the witness is a rational point (w, 0) of H with |w| = 1 exactly and no
// state; its value is the limit 0, because for q > 1 every P_j has the factor tau^m (m >= 1).
TEST(TightSkewQ, PointsAtInfinityAreRationalPointsOfTheBoundaryWhereEveryOrderVanishes) {
  const SkewCertificate& cert = oscillator_with_alpha(Rational(2, 3));
  const int n = cert.field.n, m = cert.field.m;
  ASSERT_GE(m, 1);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int order = 0; order <= 1; ++order) {
    for (const auto& [e, c] : cert.U.at(order).terms()) EXPECT_GE(e[static_cast<std::size_t>(n)], m) << "order " << order;
    SkewTightObjective obj(cert, Rational(7, 20), order);
    for (int k = 0; k < 50; ++k) {
      std::vector<double> v = {u(rng), u(rng), 0.5};
      double r2 = v[0] * v[0] + v[1] * v[1];
      if (r2 < 1) {  // push the point out to |w| >= 1
        v[0] /= std::sqrt(r2) * 0.999;
        v[1] /= std::sqrt(r2) * 0.999;
      }
      SkewPoint p = obj.point(v);
      EXPECT_TRUE(p.x.empty());
      ASSERT_EQ(p.w_tau.size(), 3u);
      EXPECT_EQ(p.w_tau[0] * p.w_tau[0] + p.w_tau[1] * p.w_tau[1], 1);
      EXPECT_EQ(p.w_tau[2], 0);
      EXPECT_LT(std::fabs(p.w_tau[0].get_d() - v[0] / std::sqrt(v[0] * v[0] + v[1] * v[1])), 1e-9);
      EXPECT_EQ(obj.exact(v).rational(), 0);
    }
  }
}

// The amplitude's sup is known in closed form (Theorem 2's c0: sup |U| = c0 beta with
// c0^4 = 4/27 for alpha = 3/4): the tight enclosure must contain it, decided on 4th powers.
TEST(TightSkewQ, TheAmplitudeEnclosureContainsTheClosedFormSup) {
  const Rational beta(7, 20);
  SkewTightObjective obj(three_quarters(), beta, 0);
  BnbOptions o;
  o.gap = 0.001;
  BnbResult r = maximize_abs(obj, o);
  ASSERT_TRUE(r.gap_reached);
  auto p4 = [](const Rational& x) { return Rational(x * x * x * x); };
  const Rational sup4 = Rational(4, 27) * p4(beta);
  EXPECT_LE(p4(r.lower), sup4);
  EXPECT_GE(p4(r.upper), sup4);
  EXPECT_FALSE(r.witness_value.is_rational());  // 1 + |x|^2 at a dyadic state is not a 4th power
}

// U' at the witness: the exact algebraic value lies in the interval jets' enclosure of U' at
// the witness state (jets on the original loop, G^(-alpha) by MPFR: not the hemisphere
// polynomial), and that enclosure is narrow, so the agreement means something.
TEST(TightSkewQ, TheWitnessValueAgreesWithIntervalJetsAtItsState) {
  const Rational beta(7, 20);
  for (int order = 0; order <= 1; ++order) {
    SkewTightObjective obj(three_quarters(), beta, order);
    BnbOptions o;
    o.gap = 0.01;
    BnbResult r = maximize_abs(obj, o);
    std::vector<Rational> x = obj.state(r.witness);
    ASSERT_EQ(x.size(), 2u);
    std::vector<Interval> X;
    for (const auto& xi : x) X.push_back(Interval::enclose(xi));
    JetEvaluator<Interval> jet(skew_closed_loop(three_quarters().problem, beta), order);
    Interval u = jet.derivatives(X)[order];
    EXPECT_LT(u.hi() - u.lo(), 1e-9);
    EXPECT_GE(r.witness_value.compare(Rational(u.lo())), 0) << "order " << order;
    EXPECT_LE(r.witness_value.compare(Rational(u.hi())), 0) << "order " << order;
    EXPECT_LE(r.lower, r.upper);
  }
}

// An independent lower bound of the sup (measure's search, verified by interval jets) never
// exceeds the tight upper bound; the recursion's upper bound never falls below the tight lower.
TEST(TightSkewQ, TheTightBoundsBracketTheMeasuredSupAndLieBelowTheRecursion) {
  const std::string spec = source_path("examples/harmonic_oscillator_alpha_three_quarters.json");
  MeasureRequest mr;
  mr.search.max_evals = 3000;
  Measurement m = measure_spec(load_spec_file(spec), mr);
  const SkewCertificate& cert = three_quarters();
  TightRequest req;
  std::vector<TightOrder> orders = tight_skew_orders(cert, Rational(7, 20), req);
  ASSERT_EQ(orders.size(), 2u);
  for (const auto& mo : m.orders) {
    const TightOrder& t = orders.at(static_cast<std::size_t>(mo.found.order));
    EXPECT_LE(Rational(mo.verified_lower), t.bnb.upper) << "order " << t.order;
    ASSERT_TRUE(mo.certified.has_value());
    EXPECT_GE(*mo.certified, t.bnb.lower) << "order " << t.order;
    EXPECT_EQ(t.status, TightStatus::Certified);
  }
}

TEST(TightSkewQ, TheTunedBetaIsCertifiedAndTheRefutedOneViolatedExactly) {
  const SkewCertificate& cert = three_quarters();
  TightTuneResult r = tune_skew_tight(cert, TightRequest{}, 0.01);
  ASSERT_EQ(r.status, TightStatus::Certified);
  for (const auto& t : r.orders) EXPECT_EQ(combined_status(t), TightStatus::Certified);
  EXPECT_GE(r.gain, cert.beta_max.lower);
  ASSERT_TRUE(r.refuted && r.refuting);
  EXPECT_TRUE(r.bracket_reached);
  const TightOrder& v = *r.refuting;
  EXPECT_EQ(v.status, TightStatus::Violated);
  EXPECT_GT(v.bnb.witness_value.compare_abs(v.R), 0);  // exact: |U^(j)(x)| > R_j
  EXPECT_GT(v.bnb.lower, v.R);
  EXPECT_GE(v.bnb.witness_value.compare_abs(v.bnb.lower), 0);  // lower <= |value|, exactly
  // The same state through interval jets at the refuted beta.
  ASSERT_FALSE(v.witness_state.empty());
  std::vector<Interval> X;
  for (const auto& xi : v.witness_state) X.push_back(Interval::enclose(xi));
  JetEvaluator<Interval> jet(skew_closed_loop(cert.problem, *r.refuted), v.order);
  Interval u = jet.derivatives(X)[v.order];
  EXPECT_GT(std::max(std::fabs(u.lo()), std::fabs(u.hi())), v.R.get_d());
}

TEST(TightSkewQ, CliCertifiesAndTunesAQGreaterThanOneSpec) {
  const std::string spec = source_path("examples/harmonic_oscillator_alpha_three_quarters.json");
  RunResult r = run_pbound("certify " + spec + " --tight --json --quiet --time-limit 30", 60);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["tight"]["status"], "CERTIFIED");
  const auto& b = j["bounds"][0];
  for (const char* k : {"witness", "lower", "upper", "witness_value_enclosure", "witness_tau"})
    EXPECT_TRUE(b.contains(k)) << k;
  EXPECT_LE(parse_rational(b["lower"].get<std::string>()), parse_rational(b["upper"].get<std::string>()));
  // tune: a certified beta, and just above it a refuted one whose order exceeds its R by an
  // exact witness (its lower bound above R_j).
  RunResult t = run_pbound("tune " + spec + " --tight --json --quiet", 60);
  ASSERT_EQ(t.exit_code, 0) << t.out;
  nlohmann::json tj = nlohmann::json::parse(t.out);
  EXPECT_EQ(tj["status"], "CERTIFIED") << t.out;
  ASSERT_TRUE(tj.contains("refuted")) << t.out;
  const Rational beta = parse_rational(tj["beta"].get<std::string>());
  const Rational refuted = parse_rational(tj["refuted"]["beta"].get<std::string>());
  EXPECT_GT(refuted, beta) << t.out;
  EXPECT_EQ(tj["refuted"]["status"], "VIOLATED") << t.out;
  const int order = tj["refuted"]["order"].get<int>();
  const nlohmann::json R = nlohmann::json::parse(read_text_file(spec))["R"];
  EXPECT_GT(parse_rational(tj["refuted"]["lower"].get<std::string>()), parse_rational(R[order].get<std::string>())) << t.out;
}

}  // namespace
}  // namespace pbound
