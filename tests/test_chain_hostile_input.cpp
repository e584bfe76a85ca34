// Edge cases of the integrator-chain certificate (Theorem 1) found by an adversarial review:
// overflowing JSON literals, near-tied roots of two orders, and specs whose exact expansion
// would run for minutes. Each test is named after the property it checks.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "certify/chain_certificate.h"
#include "catalog/examples.h"
#include "test_support.h"

using namespace pbound;
using pbound::testing::q;
using pbound::testing::RunResult;
using pbound::testing::line_count;
using pbound::testing::run_pbound;
using pbound::testing::write_spec_file;

// spec.cpp load_spec_file catches json::parse_error only; nlohmann reports a numeric literal
// that overflows (1e400, or an integer literal with hundreds of digits) as
// json::out_of_range (406), which main turns into "internal error" with exit code 1.
TEST(ChainEdgeCases, JsonNumberLiteralOverflowIsBadInputWithExitCodeTwo) {
  const std::string head = R"({"system": {"type": "integrator_chain", "n": 3}, "p": 2, "R": [)";
  const std::string tail = R"(, "20", "18"], "saturation": {"type": "paper_quartic"}})";
  for (const std::string& lit : {std::string("1e400"), std::string(400, '9')}) {
    std::string spec = write_spec_file("overflow", head + lit + tail);
    RunResult r = run_pbound("certify " + spec, 30);
    EXPECT_EQ(r.exit_code, 2) << "literal " << lit.substr(0, 12) << "...: " << r.out.substr(0, 300);
    EXPECT_EQ(line_count(r.out), 1) << r.out.substr(0, 300);
  }
}

// chain_certificate.cpp (smallest lambda): the binding order is chosen by comparing the
// 15-digit upper roundings `up`, not the exact roots. When two orders' roots are closer than
// that rounding, the order processed first keeps `binding_order` and `exact` although another
// order's root is larger: the "exact" lambda_min reported (root of a polynomial in an isolating
// interval) is then below the true smallest certified lambda, and order 2 fails there.
TEST(ChainEdgeCases, ExactLambdaMinIsolatesTheLargestRootNotAnEarlierOrdersRoot) {
  ChainProblem pr = paper_triple_integrator();
  pr.lambda = std::nullopt;
  pr.R[1] = q(1, 10);       // order 1 binds, at lambda_1 ~ 75
  pr.R[2] = q(1000000000);  // order 2 far from binding
  ChainCertificate c1 = chain_certificate(pr);
  ASSERT_EQ(c1.lambda_min.binding_order, 1);
  const Rational lambda1_hi = c1.lambda_min.exact.hi, up1 = c1.lambda_min.upper;
  ASSERT_LT(lambda1_hi, up1);
  // Make order 2 bind exactly at lambda_2, strictly between lambda_1 and its 15-digit rounding.
  Rational lambda2 = (lambda1_hi + up1) / 2;
  pr.R[2] = c1.bounds.P[1](1 / lambda2);
  ChainCertificate c2 = chain_certificate(pr);
  const LambdaMin& lm = c2.lambda_min;
  // The smallest lambda with every P_j(1/lambda) <= R_j is lambda2 (order 2 fails below it).
  EXPECT_GT(c2.bounds.P[1](1 / lambda1_hi), pr.R[2]);
  EXPECT_EQ(lm.binding_order, 2);
  EXPECT_LE(lm.exact.lo, lambda2);
  EXPECT_GE(lm.exact.hi, lambda2) << "reported exact lambda_min in [" << lm.exact.lo.get_d() << ", "
                                  << lm.exact.hi.get_d() << "] but order 2 needs lambda >= " << lambda2.get_d();
}

// spec.cpp caps n p^2 at 3000 so that no accepted problem "appears to hang" (about a minute at
// the cap for the paper's quartic), but the cost also grows with the saturation: an accepted
// n = 11, p = 16 problem with a hermite S(30) transition over [1, 2] runs 286 s and 700 MB
// (n = 6: ~60 s, n = 2: ~4 s here). An accepted spec must finish or be refused quickly.
TEST(ChainEdgeCases, AcceptedChainSpecFinishesOrIsRefusedInReasonableTime) {
  std::string R = "[";
  for (int j = 0; j <= 16; ++j) R += std::string(j ? ", " : "") + "\"1\"";
  R += "]";
  std::string spec = write_spec_file("h30n11", R"({"system": {"type": "integrator_chain", "n": 11}, "p": 16, "R": )" + R +
                                              R"(, "saturation": {"type": "hermite", "p": 30, "sigma_max": "2",)"
                                              R"( "L": "1", "S": "2", "alpha": "1"}})");
  pbound::testing::expect_checked_answer_or_refusal(spec, "n = 11, p = 16, hermite S(30)", 120, 0);
}
