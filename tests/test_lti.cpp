// General LTI systems (certify/lti_transform.h, docs/lti.md): the exact half-plane decision
// against polynomials with known roots, the exact identities of the reduction, the same
// certificate as the chain / skew system it hides, U^(j) depending on the state only through
// the certified coordinates, measure confirming the certified beta_max, and the rejections.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "certify/lti_certificate.h"
#include "check/hurwitz.h"
#include "exact/half_plane.h"
#include "exact/matrix_poly.h"
#include "interval/interval.h"
#include "numeric/jets.h"
#include "catalog/examples.h"
#include "input/spec.h"
#include "lti_fixtures.h"
#include "test_support.h"
#include "exact/matrix_algebra.h"
#include "exact/rational_convert.h"

using namespace pbound;
using pbound::testing::q;
using pbound::testing::random_rational;
using pbound::testing::run_pbound;
using pbound::testing::source_path;
using pbound::testing::write_spec_file;
using namespace pbound::testing::lti;

namespace {
// The triple integrator plus a Hurwitz block (eigenvalues -1 +- 2i) driven by the chain and u.
Hidden chain_with_hurwitz_block() {
  return {mat({{0, 1, 0, 0, 0}, {0, 0, 1, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 1, -1, 2}, {1, 0, 0, -2, -1}}), vec({0, 0, 1, 1, 0})};
}
// The paper's oscillator plus a stable mode driven by it.
Hidden oscillator_with_hurwitz_block() {
  return {mat({{0, 5, 0}, {-5, 0, 0}, {1, 0, -2}}), vec({0, 1, 1})};
}
}  // namespace

// (s + a) and (s^2 + 2 c s + c^2 + d^2) factors with known roots -a and -c +- i d.
TEST(HalfPlane, DecisionAgreesWithPolynomialsOfKnownRoots) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> kind(0, 3), count(1, 4);
  int with_rhp = 0, without = 0;
  for (int trial = 0; trial < 300; ++trial) {
    QPoly p = QPoly::constant(q(1));
    bool rhp = false;
    int imaginary = 0;
    for (int f = count(rng); f > 0; --f) {
      Rational a = random_rational(rng, 3, 2);
      int k = kind(rng);
      if (k == 0) a = 0;  // a root at 0
      if (k <= 1) {
        p *= QPoly({a, q(1)});
        rhp = rhp || a < 0;
        imaginary += a == 0;
      } else {
        Rational c = k == 2 ? Rational(0) : a, d = random_rational(rng, 3, 2);
        if (d == 0) d = 1;
        p *= QPoly({c * c + d * d, 2 * c, q(1)});
        rhp = rhp || c < 0;
        imaginary += c == 0 ? 2 : 0;
      }
    }
    ImaginaryAxisSplit s = split_imaginary_axis(p * q(3));
    EXPECT_EQ(s.right_half_plane_root, rhp) << p.to_string("s");
    if (!rhp) {
      EXPECT_EQ(s.critical.degree(), imaginary) << p.to_string("s");
      EXPECT_TRUE(is_hurwitz(s.stable)) << p.to_string("s");
      EXPECT_EQ((s.critical * s.stable).to_string(), (p * q(3)).to_string());
    }
    (rhp ? with_rhp : without)++;
  }
  EXPECT_GT(with_rhp, 50);
  EXPECT_GT(without, 50);
}

TEST(HalfPlane, RouthArrayDecidesTheTextbookCases) {
  EXPECT_TRUE(is_hurwitz(QPoly({q(6), q(11), q(6), q(1)})));    // (s+1)(s+2)(s+3)
  EXPECT_FALSE(is_hurwitz(QPoly({q(1), q(1), q(1), q(1)})));    // (s+1)(s^2+1): imaginary roots
  EXPECT_FALSE(is_hurwitz(QPoly({q(10), q(1), q(1), q(1)})));   // a pair with Re > 0
  EXPECT_FALSE(is_hurwitz(QPoly({q(0), q(1)})));                // s
  EXPECT_TRUE(is_hurwitz(QPoly({q(-2), q(-1)})));               // -(s + 2)
}

TEST(LtiReduction, CharacteristicPolynomialIsInvariantUnderChangeOfCoordinates) {
  std::mt19937 rng(3);
  Hidden base = chain_with_hurwitz_block();
  QPoly expected = QPoly::monomial(q(1), 3) * QPoly({q(5), q(2), q(1)});  // s^3 (s^2 + 2 s + 5)
  EXPECT_EQ(characteristic_polynomial(base.A), expected);
  for (int t = 0; t < 5; ++t) EXPECT_EQ(characteristic_polynomial(hide(base.A, base.b, random_invertible(rng, 5)).A), expected);
}

// M A = F M and M b = g: z = M x solves z' = F z + g u for every trajectory of (A, b).
TEST(LtiReduction, TransformIdentitiesHoldExactly) {
  std::mt19937 rng(11);
  for (int t = 0; t < 4; ++t) {
    Hidden h = hide(chain_with_hurwitz_block().A, chain_with_hurwitz_block().b, random_invertible(rng, 5));
    LtiReduction R = lti_reduce(h.A, h.b);
    ASSERT_EQ(R.kind, LtiCase::IntegratorChain);
    ASSERT_EQ(R.r, 3);
    EXPECT_EQ(R.F, mat({{0, 1, 0}, {0, 0, 1}, {0, 0, 0}}));
    EXPECT_EQ(R.g, vec({0, 0, 1}));
    EXPECT_EQ(multiply(R.M, h.A), multiply(R.F, R.M));
    EXPECT_EQ(multiply(R.M, h.b), R.g);
    EXPECT_EQ(multiply(R.T, R.A2), multiply(R.F, R.T));

    Hidden o = hide(oscillator_with_hurwitz_block().A, oscillator_with_hurwitz_block().b, random_invertible(rng, 3));
    LtiReduction S = lti_reduce(o.A, o.b);
    ASSERT_EQ(S.kind, LtiCase::SkewSymmetric);
    ASSERT_EQ(S.r, 2);
    EXPECT_EQ(multiply(S.M, o.A), multiply(S.F, S.M));
    EXPECT_EQ(multiply(S.M, o.b), S.g);
    for (int i = 0; i < 2; ++i) {
      EXPECT_GT(S.D[i], 0);
      for (int j = 0; j < 2; ++j) EXPECT_EQ(S.D[i] * S.F[i][j], -S.D[j] * S.F[j][i]);
    }
  }
}

// Random small integer systems hit every branch (Re > 0, Hurwitz, uncontrollable, repeated or
// mixed critical eigenvalues, both cases): each is either refused as outside the paper
// (InputError) or reduced with the exact identities; never another failure.
TEST(LtiReduction, RandomSystemsAreRefusedOrReducedWithExactIdentities) {
  std::mt19937 rng(23);
  std::uniform_int_distribution<long> d(-1, 1);
  int reduced = 0, refused = 0;
  for (int t = 0; t < 400; ++t) {
    const int n = 2 + t % 3;
    RationalMatrix A(static_cast<std::size_t>(n), std::vector<Rational>(static_cast<std::size_t>(n)));
    std::vector<Rational> b(static_cast<std::size_t>(n));
    for (auto& row : A)
      for (auto& x : row) x = q(d(rng));
    for (auto& x : b) x = q(d(rng));
    try {
      LtiReduction R = lti_reduce(A, b);
      ++reduced;
      EXPECT_EQ(multiply(R.M, A), multiply(R.F, R.M));
      EXPECT_EQ(multiply(R.M, b), R.g);
      EXPECT_EQ(rank(kalman_matrix(R.F, R.g)), R.r);
    } catch (const InputError&) {
      ++refused;
    }
  }
  EXPECT_GT(reduced, 10);
  EXPECT_GT(refused, 10);
}

TEST(LtiReduction, InvariantFormOfASkewMatrixIsTheIdentity) {
  RationalMatrix A = mat({{0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 0, 2}, {0, 0, -2, 0}});
  EXPECT_EQ(invariant_quadratic_form(A), identity_matrix(4));
}

TEST(LtiCertificate, HiddenChainWithHurwitzBlockHasTheChainsLambdaMin) {
  nlohmann::json base = load_spec_file(source_path("examples/triple_integrator.json"));
  ChainCertificate chain = chain_certificate(parse_chain_problem(base));
  std::mt19937 rng(5);
  for (int t = 0; t < 3; ++t) {
    Hidden h = hide(chain_with_hurwitz_block().A, chain_with_hurwitz_block().b, random_invertible(rng, 5));
    LtiCertificate c = lti_certificate(parse_lti_problem(lti_spec(h, base)));
    ASSERT_TRUE(c.chain);
    EXPECT_EQ(c.chain->lambda_min.upper, chain.lambda_min.upper);
    EXPECT_EQ(c.chain->lambda_min.exact.poly, chain.lambda_min.exact.poly);
    EXPECT_EQ(c.chain->bounds.P, chain.bounds.P);
  }
}

TEST(LtiCertificate, AlreadySkewSymmetricSystemGetsExactlyTheSkewCertificate) {
  for (const char* name : {"examples/harmonic_oscillator.json", "examples/skew_two_frequencies.json"}) {
    nlohmann::json spec = load_spec_file(source_path(name));
    spec.erase("beta");
    SkewCertificate direct = skew_certificate(parse_skew_problem(spec));
    nlohmann::json lti = spec;
    lti["system"]["type"] = "lti";
    LtiCertificate c = lti_certificate(parse_lti_problem(lti));
    ASSERT_TRUE(c.skew) << name;
    EXPECT_EQ(c.problem.reduction.M, identity_matrix(direct.problem.n)) << name;
    EXPECT_EQ(c.skew->beta_max.lower, direct.beta_max.lower) << name;
    EXPECT_EQ(c.skew->M, direct.M) << name;
  }
}

// Exact jets: U^(j) of the original closed loop at x equals that of the chain at z = M x, and
// moving x inside ker M (the stable directions) changes nothing.
TEST(LtiCertificate, ControlDerivativesDependOnlyOnTheCertifiedCoordinates) {
  std::mt19937 rng(9);
  nlohmann::json base = load_spec_file(source_path("examples/triple_integrator.json"));
  Hidden h = hide(chain_with_hurwitz_block().A, chain_with_hurwitz_block().b, random_invertible(rng, 5));
  LtiCertificate c = lti_certificate(parse_lti_problem(lti_spec(h, base)));
  const LtiReduction& R = c.problem.reduction;
  JetEvaluator<Rational> full(lti_closed_loop(c), 2), reduced(chain_closed_loop(c.chain->feedback, 2), 2);
  auto ker = kernel_basis(R.M, 5);
  ASSERT_EQ(ker.size(), 2u);
  for (int t = 0; t < 20; ++t) {
    std::vector<Rational> x(5);
    for (auto& xi : x) xi = random_rational(rng, 40, 7);
    auto Ux = full.derivatives(x);
    EXPECT_EQ(Ux, reduced.derivatives(multiply(R.M, x)));
    std::vector<Rational> y = x;
    for (int i = 0; i < 5; ++i) y[i] += q(13) * ker[0][i] - q(7, 3) * ker[1][i];
    EXPECT_EQ(full.derivatives(y), Ux);
  }
}

// Interval jets of the original loop (x' = A x + b nu(x), nu in original coordinates) at random
// states, near and far: the certified bounds at beta_max contain them.
TEST(LtiCertificate, HiddenOscillatorBoundsContainIntervalJetsOfTheOriginalLoop) {
  std::mt19937 rng(21);
  Hidden o = hide(oscillator_with_hurwitz_block().A, oscillator_with_hurwitz_block().b, random_invertible(rng, 3));
  nlohmann::json base = {{"p", 2}, {"R", {"2", "2", "3"}}, {"alpha", "3/4"}};
  LtiCertificate c = lti_certificate(parse_lti_problem(lti_spec(o, base)));
  ASSERT_TRUE(c.skew);
  const Rational beta = c.skew->beta_used;
  JetEvaluator<Interval> jet(lti_closed_loop(c), 2);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 200; ++t) {
    double scale = std::pow(10.0, t % 7 - 2);
    std::vector<double> xd;
    for (int i = 0; i < 3; ++i) xd.push_back(u(rng) * scale);
    std::vector<Interval> x(xd.begin(), xd.end());
    auto D = jet.derivatives(x);
    for (int j = 0; j <= 2; ++j) {
      double hi = std::max(std::fabs(D[j].lo()), std::fabs(D[j].hi()));
      EXPECT_LE(hi, skew_bound(*c.skew, j, beta).get_d() * (1 + 1e-12)) << "order " << j << " at x = " << pbound::testing::text_of(xd);
      EXPECT_LE(skew_bound(*c.skew, j, beta), c.skew->problem.R[j]);
    }
  }
}

// Case 2 beyond a single oscillator: a simple zero with two frequencies, and the critical factor
// s^4 + 3 s^2 + 1 (irreducible over Q: its frequencies are irrational) in companion form behind
// a change of coordinates. The reduction stays rational, the certificate is found, and interval
// jets of the original loop stay below it.
TEST(LtiCertificate, SimpleZeroAndIrrationalFrequenciesReduceExactlyAndCertify) {
  std::mt19937 rng(17);
  std::vector<Hidden> systems = {
      hide(mat({{0, 0, 0, 0, 0}, {0, 0, 1, 0, 0}, {0, -1, 0, 0, 0}, {0, 0, 0, 0, 2}, {0, 0, 0, -2, 0}}), vec({1, 1, 0, 0, 1}),
           random_invertible(rng, 5)),
      hide(mat({{0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}, {-1, 0, -3, 0}}), vec({0, 0, 0, 1}), random_invertible(rng, 4)),
  };
  for (const Hidden& h : systems) {
    LtiCertificate c = lti_certificate(parse_lti_problem(lti_spec(h, {{"p", 1}, {"R", {"1", "1"}}, {"alpha", "1/2"}})));
    ASSERT_TRUE(c.skew);
    const LtiReduction& R = c.problem.reduction;
    EXPECT_EQ(multiply(R.M, h.A), multiply(R.F, R.M));
    EXPECT_EQ(multiply(R.M, h.b), R.g);
    JetEvaluator<Interval> jet(lti_closed_loop(c), 1);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int t = 0; t < 100; ++t) {
      double scale = std::pow(10.0, t % 5 - 1);
      std::vector<double> xd;
      for (std::size_t i = 0; i < h.b.size(); ++i) xd.push_back(u(rng) * scale);
      std::vector<Interval> x(xd.begin(), xd.end());
      auto D = jet.derivatives(x);
      for (int j = 0; j <= 1; ++j)
        EXPECT_LE(std::max(std::fabs(D[j].lo()), std::fabs(D[j].hi())),
                  skew_bound(*c.skew, j, c.skew->beta_used).get_d() * (1 + 1e-12))
            << "order " << j << " at x = " << pbound::testing::text_of(xd);
    }
  }
}

// metric_scale c replaces Q by c Q (still invariant and > 0): with c = 2/15 the rotated
// oscillator's form is the paper's frame P^-T P^-1 exactly, and the bounds still contain the jets.
TEST(LtiCertificate, MetricScaleRescalesTheInvariantFormAndStaysSound) {
  nlohmann::json spec = load_spec_file(source_path("examples/lti_oscillator_rotated.json"));
  spec["metric_scale"] = "2/15";
  LtiCertificate c = lti_certificate(parse_lti_problem(spec));
  ASSERT_TRUE(c.skew);
  RationalMatrix Pinv = inverse(mat({{1, 2}, {-1, 3}}));
  EXPECT_EQ(c.problem.reduction.Q, multiply(transpose(Pinv), Pinv));
  JetEvaluator<Interval> jet(lti_closed_loop(c), 1);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 100; ++t) {
    double scale = std::pow(10.0, t % 6 - 2);
    const std::vector<double> xd = {u(rng) * scale, u(rng) * scale};
    auto D = jet.derivatives(std::vector<Interval>(xd.begin(), xd.end()));
    EXPECT_LE(std::max(std::fabs(D[1].lo()), std::fabs(D[1].hi())), skew_bound(*c.skew, 1, c.skew->beta_used).get_d() * (1 + 1e-12))
        << "at x = " << pbound::testing::text_of(xd);
  }
  spec["metric_scale"] = "0";
  EXPECT_THROW(parse_lti_problem(spec), InputError);
}

TEST(LtiCli, CertifiedBetaMaxOfHiddenOscillatorIsConfirmedByMeasure) {
  Hidden o = oscillator_with_hurwitz_block();
  std::mt19937 rng(2);
  Hidden h = hide(o.A, o.b, random_invertible(rng, 3));
  std::string path = write_spec_file("lti_osc_hurwitz", lti_spec(h, {{"p", 1}, {"R", {"2", "2"}}, {"alpha", "1/2"}}).dump());
  for (const std::string& spec : {source_path("examples/lti_oscillator_rotated.json"), path}) {
    auto cert = run_pbound("certify " + spec + " --json", 60);
    ASSERT_EQ(cert.exit_code, 0) << cert.out;
    auto cj = nlohmann::json::parse(cert.out);
    EXPECT_EQ(cj["case"], "skew_symmetric");
    EXPECT_EQ(cj["status"], "CERTIFIED");
    auto r = run_pbound("measure " + spec + " --json --max-evals 3000", 120);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(cj.contains("beta_max")) << cert.out;
    EXPECT_EQ(j["beta"], cj["beta_max"]);  // measured at the certified beta_max
    for (const auto& d : j["derivatives"]) {
      double found = d["sup_found"].get<double>();
      EXPECT_GT(found, 0);
      EXPECT_LE(found, 2.0) << spec;  // R_1
      EXPECT_LE(Rational(found), parse_rational(d["certified"].get<std::string>())) << spec;
      EXPECT_EQ(d["witness"].size(), h.b.size() == 3 && spec == path ? 3u : 2u);
    }
  }
}

TEST(LtiCli, ShippedExampleReproducesTheTripleIntegratorLambdaMin) {
  auto a = run_pbound("certify " + source_path("examples/lti_double_integrator_rotated.json") + " --json", 60);
  auto b = run_pbound("certify " + source_path("examples/triple_integrator.json") + " --json", 60);
  ASSERT_EQ(a.exit_code, 0) << a.out;
  ASSERT_EQ(b.exit_code, 0) << b.out;
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["case"], "integrator_chain");
  ASSERT_TRUE(jb.contains("lambda_min")) << b.out;
  EXPECT_EQ(ja["lambda_min"], jb["lambda_min"]);
  EXPECT_EQ(ja["status"], jb["status"]);
}

TEST(LtiCli, SystemsOutsideThePaperExitWithCodeTwoAndTheirReason) {
  struct Case {
    const char* name;
    const char* system;
    const char* reason;
  };
  const Case cases[] = {
      {"rhp", R"("A": [["0", "1"], ["2", "0"]], "b": ["0", "1"])", "positive real part"},
      {"rhp_pair", R"("A": [["1", "1"], ["-1", "1"]], "b": ["0", "1"])", "positive real part"},
      // (s^2 + 1)^2 in companion form (controllable)
      {"repeated_pair", R"("A": [["0","1","0","0"],["0","0","1","0"],["0","0","0","1"],["-1","0","-2","0"]], "b": ["0","0","0","1"])",
       "repeated pair of imaginary eigenvalues"},
      // s^2 (s^2 + 1) in companion form
      {"mixed", R"("A": [["0","1","0","0"],["0","0","1","0"],["0","0","0","1"],["0","0","-1","0"]], "b": ["0","0","0","1"])",
       "eigenvalue 0 with multiplicity 2 together with nonzero imaginary"},
      {"uncontrollable", R"("A": [["0", "0"], ["0", "0"]], "b": ["1", "0"])", "not controllable"},
      {"uncontrollable_oscillator", R"("A": [["0", "1", "0"], ["-1", "0", "0"], ["0", "0", "-1"]], "b": ["0", "0", "1"])",
       "not controllable"},
      {"hurwitz", R"("A": [["-1", "1"], ["0", "-2"]], "b": ["0", "1"])", "Hurwitz"},
  };
  for (const auto& c : cases) {
    std::string spec = std::string(R"({"system": {"type": "lti", )") + c.system + R"(}, "p": 1, "R": ["1", "1"], "alpha": "1/2"})";
    auto r = run_pbound("certify " + write_spec_file(std::string("lti_") + c.name, spec), 30);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.out;
    EXPECT_NE(r.out.find(c.reason), std::string::npos) << c.name << ": " << r.out;
    EXPECT_EQ(pbound::testing::line_count(r.out), 1) << c.name << ": " << r.out;
  }
  // The shipped rejected examples (tests/data/): same exit code and reason.
  for (const auto& [file, reason] : {std::pair<std::string, std::string>{"tests/data/lti_rejected_unstable.json", "positive real part"},
                                     {"tests/data/lti_rejected_repeated_pair.json", "repeated pair"}}) {
    auto r = run_pbound("certify " + source_path(file), 30);
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.out;
    EXPECT_NE(r.out.find(reason), std::string::npos) << file << ": " << r.out;
  }
  // The case decides which keys apply.
  auto wrong = run_pbound("certify " + write_spec_file("lti_wrong_keys", R"({"system": {"type": "lti", "A": [["0", "5"], ["-5", "0"]], "b": ["0", "1"]}, "p": 1, "R": ["2", "2"], "alpha": "1/2", "lambda": "2"})"), 30);
  EXPECT_EQ(wrong.exit_code, 2) << wrong.out;
  EXPECT_NE(wrong.out.find("lambda: does not apply"), std::string::npos) << wrong.out;
}

// The checker decides "stable factor Hurwitz" by determinants, the producer by the Routh array:
// the two agree on random polynomials with known roots (real, complex pairs, on and right of
// the axis) and on random integer polynomials.
TEST(HurwitzCheck, TheCheckersDeterminantsAgreeWithTheProducersRouthArray) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> root(-6, 6), deg(1, 7), coef(-9, 9);
  const pbound::QPoly s = pbound::QPoly::monomial(pbound::Rational(1), 1);
  int stable = 0;
  for (int trial = 0; trial < 400; ++trial) {
    pbound::QPoly p = pbound::QPoly::constant(pbound::Rational(1 + trial % 3));
    if (trial % 2 == 0) {  // from roots: (s - r) or (s^2 - 2 a s + a^2 + b^2)
      for (int k = deg(rng); k > 0; --k) {
        const pbound::Rational a = pbound::testing::q(root(rng) - 3, 2), b = pbound::testing::q(root(rng), 3);  // mostly Re < 0
        p = k % 2 ? p * (s - pbound::QPoly::constant(a)) : p * (s * s - s * (2 * a) + pbound::QPoly::constant(a * a + b * b));
      }
    } else {
      std::vector<pbound::Rational> c;
      for (int k = deg(rng); k >= 0; --k) c.push_back(pbound::Rational(coef(rng)));
      if (c.back() == 0) c.back() = 1;
      p = pbound::QPoly(c);
    }
    const bool routh = pbound::is_hurwitz(p);
    EXPECT_EQ(pbound::check::hurwitz(p), routh) << p.to_string("s");
    stable += routh;
  }
  EXPECT_GT(stable, 40);
  EXPECT_LT(stable, 360);
}
