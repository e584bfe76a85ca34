// Differential test of the checker's tight claims: random chain and skew specs, genuine tight
// logs accepted by the checker, and every claimed bound compared with an evaluation written
// apart from the checker (the producer's Taylor jets, numeric/jets.h: exact rationals for
// chains, outward-rounded intervals for skew systems) at the witness and at random states.
// A checker that accepted an unsound bound, or a witness value it miscomputed, fails here.
#include <gtest/gtest.h>

#include <random>

#include "certify/chain_certificate.h"
#include "certify/skew_certificate.h"
#include "check/checker.h"
#include "interval/interval.h"
#include "numeric/jets.h"
#include "optimize/tight_certify.h"
#include "proof/emit/tight_facts.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;
using nlohmann::json;

TightRequest coarse_request() {
  TightRequest req;
  req.bnb.gap = 0.1;
  req.bnb.max_boxes = 4000;
  req.bnb.keep_cover = true;
  req.bnb.threads = 1;
  req.seed_evals = 300;
  return req;
}

Rational claim(const json& q) { return parse_rational(q.get<std::string>()); }

// A state of random magnitude: most coordinates O(1) to O(10^3), some far (the saturated region).
std::vector<Rational> random_state(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> scale(0, 4), num(-1000, 1000);
  std::vector<Rational> x(n);
  for (auto& xi : x) {
    int s = scale(rng);
    Rational m = 1;
    for (int k = 0; k < s; ++k) m *= 10;
    xi = q(num(rng), 100) * m / 10;
  }
  return x;
}

TEST(CheckerDifferential, RandomChainLogsClaimBoundsThatExactJetsNeverExceed) {
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> pick(0, 2);
  const Rational sigma_max[] = {q(3, 2), q(2), q(3)}, L[] = {q(1, 2), q(1), q(1)}, alpha[] = {q(1), q(1), q(2)};
  const Rational lambdas[] = {q(3, 2), q(13, 2), q(20)};
  int orders_checked = 0;
  for (int trial = 0; trial < 6; ++trial) {
    ChainProblem pr;
    pr.n = 2 + trial % 2;
    pr.p = 1 + (trial / 2) % 2;
    std::vector<SaturationParams> params;
    for (int tries = 0; static_cast<int>(pr.sigma.size()) < pr.n; ++tries) {  // random hermite saturations, those in S(p)
      ASSERT_LT(tries, 200) << "no random saturation is in S(p)";
      int k = pick(rng);
      Saturation s = hermite_saturation(pr.p, sigma_max[k], L[k], L[k] * q(3 + pick(rng), 2), alpha[k], "sigma");
      try {
        params.push_back(check_membership(s, pr.p, "sigma").params);
        pr.sigma.push_back(s);
      } catch (const MembershipFailure&) {
      }
    }
    for (int j = 0; j <= pr.p; ++j) pr.R.push_back(q(1 + pick(rng)));
    pr.mu_max = default_mu_max(params);
    pr.lambda = lambdas[pick(rng)];
    ChainCertificate c = chain_certificate(pr);
    TightRequest req = coarse_request();
    std::vector<TightOrder> orders = tight_chain_orders(c, c.feedback, req);
    check::CheckResult r = check::check_log(tight_chain_log(c, c.feedback, req, orders).facts());
    ASSERT_TRUE(r.ok) << "trial " << trial << ": " << r.failure->id << ": " << r.failure->what;
    EXPECT_EQ(claim(r.claims["amplitude"]), pr.R[0]);
    JetEvaluator<Rational> jets(chain_closed_loop(c.feedback, pr.p), pr.p);
    for (const auto& o : r.claims["orders"]) {
      const int j = o["order"];
      const Rational upper = claim(o["upper"]), lower = claim(o["lower"]);
      const TightOrder& t = orders[static_cast<std::size_t>(j - 1)];
      // The witness: the checker's exact value is the producer's jets' value there.
      EXPECT_EQ(abs_q(jets.derivatives(t.witness_state)[static_cast<std::size_t>(j)]), lower) << "trial " << trial << " order " << j;
      for (int s = 0; s < 300; ++s) {
        std::vector<Rational> x = random_state(rng, pr.n);
        if (s % 3 == 0)  // near the witness, where the sup is nearly attained
          for (int i = 0; i < pr.n; ++i) x[static_cast<std::size_t>(i)] = t.witness_state[i] + q(pick(rng) - 1, 1000);
        std::vector<Rational> D = jets.derivatives(x);
        ASSERT_LE(abs_q(D[static_cast<std::size_t>(j)]), upper) << "trial " << trial << " order " << j << " state " << pbound::testing::text_of(x);
        ASSERT_LE(abs_q(D[0]), pr.R[0]) << "trial " << trial << " state " << pbound::testing::text_of(x);
      }
      ++orders_checked;
    }
  }
  EXPECT_GE(orders_checked, 8);
}

TEST(CheckerDifferential, RandomSkewLogsClaimBoundsThatIntervalJetsNeverExceed) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> small(1, 5), sign(0, 1);
  int orders_checked = 0;
  for (int trial = 0; trial < 5; ++trial) {
    SkewProblem pr;
    pr.n = 2 + trial % 2;
    pr.p = 1 + trial % 2;
    pr.A.assign(pr.n, std::vector<Rational>(pr.n, Rational(0)));
    for (int i = 0; i < pr.n; ++i)
      for (int k = i + 1; k < pr.n; ++k) {
        pr.A[i][k] = q(small(rng));
        pr.A[k][i] = -pr.A[i][k];
      }
    for (int i = 0; i < pr.n; ++i) pr.b.push_back(q(sign(rng) ? small(rng) : 0, 2));
    pr.b.back() = 1;
    if (rank(kalman_matrix(pr.A, pr.b)) < pr.n) pr.b[0] = q(1, 3);  // make it controllable
    if (rank(kalman_matrix(pr.A, pr.b)) < pr.n) continue;
    pr.alpha = trial % 3 == 0 ? q(1) : q(1, 2);
    for (int j = 0; j <= pr.p; ++j) pr.R.push_back(q(small(rng)));
    pr.beta = q(small(rng), 10);
    SkewCertificate c = skew_certificate(pr);
    TightRequest req = coarse_request();
    std::vector<TightOrder> orders = tight_skew_orders(c, *pr.beta, req);
    check::CheckResult r = check::check_log(tight_skew_log(c, *pr.beta, req, orders).facts());
    ASSERT_TRUE(r.ok) << "trial " << trial << ": " << r.failure->id << ": " << r.failure->what;
    JetEvaluator<Interval> jets(skew_closed_loop(pr, *pr.beta), pr.p);
    auto enclose = [&](const std::vector<Rational>& x) {
      std::vector<Interval> xi;
      for (const auto& v : x) xi.push_back(Interval::enclose(v));
      return jets.derivatives(xi);
    };
    for (const auto& o : r.claims["orders"]) {
      const int j = o["order"];
      const Rational upper = claim(o["upper"]);
      const double up = nearest_double(upper) * (1 + 1e-12);
      if (o.contains("witness_state")) {  // the checker's exact witness value lies in the jets' enclosure
        std::vector<Rational> x;
        for (const auto& v : o["witness_state"]) x.push_back(claim(v));
        Interval e = enclose(x)[static_cast<std::size_t>(j)];
        const double lower = nearest_double(claim(o["lower"]));
        EXPECT_LE(abs(e).lo(), lower * (1 + 1e-12) + 1e-300) << "trial " << trial << " order " << j;
        EXPECT_GE(abs(e).hi(), lower * (1 - 1e-12)) << "trial " << trial << " order " << j;
      }
      for (int s = 0; s < 300; ++s) {
        const auto x = random_state(rng, pr.n);
        Interval e = enclose(x)[static_cast<std::size_t>(j)];
        ASSERT_LE(abs(e).lo(), up) << "trial " << trial << " order " << j << " state " << pbound::testing::text_of(x);
      }
      ++orders_checked;
    }
  }
  EXPECT_GE(orders_checked, 8);
}

}  // namespace
}  // namespace pbound
