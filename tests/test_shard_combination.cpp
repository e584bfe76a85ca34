// Shards at the default gap: every slab K of N = 2..5 certifies (a middle slab's witness lies
// in the slab), each log passes the checker, the N logs combine, and the combined bracket
// agrees with the single run's (each lower bound below the other's upper bound). The box
// budget (6 000 boxes per order) keeps the test short; the slabs reach it before the gap only on
// the hardest order, and the brackets must agree all the same.
#include <gtest/gtest.h>

#include "certify/chain_certificate.h"
#include "certify/skew_certificate.h"
#include "check/checker.h"
#include "check/tight_cover.h"
#include "optimize/tight_certify.h"
#include "proof/emit/tight_facts.h"
#include "catalog/examples.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;

TightRequest default_gap(std::optional<Shard> shard) {
  TightRequest req;
  req.bnb.keep_cover = true;
  req.bnb.max_boxes = 6000;
  req.shard = shard;
  return req;
}

// Runs `log_of` whole and in N shards for N = 2..5 and compares the brackets order by order.
void expect_shards_combine(const std::function<std::vector<Fact>(std::optional<Shard>)>& log_of, const std::string& what) {
  check::CheckResult single = check::check_log(log_of(std::nullopt));
  ASSERT_TRUE(single.ok) << what << ": " << single.failure->what;
  for (int N = 2; N <= 5; ++N) {
    std::vector<std::vector<Fact>> logs;
    for (int K = 1; K <= N; ++K) {
      logs.push_back(log_of(Shard{K, N}));
      check::CheckResult r = check::check_log(logs.back());
      ASSERT_TRUE(r.ok) << what << " shard " << K << "/" << N << ": " << r.failure->id << ": " << r.failure->what;
    }
    std::vector<check::CombinedBound> combined = check::combine_tight_shards(logs);
    ASSERT_EQ(combined.size(), single.claims["orders"].size()) << what;
    for (std::size_t i = 0; i < combined.size(); ++i) {
      const auto& o = single.claims["orders"][i];
      const Rational up = parse_rational(o["upper"].get<std::string>()), lo = parse_rational(o["lower"].get<std::string>());
      const check::CombinedBound& b = combined[i];
      EXPECT_EQ(b.order, o["order"].get<int>());
      EXPECT_LE(b.lower, b.upper) << what << " N = " << N;
      EXPECT_LE(b.lower, up) << what << " N = " << N << " order " << b.order;
      EXPECT_LE(lo, b.upper) << what << " N = " << N << " order " << b.order;
      EXPECT_EQ(b.status, o["status"].get<std::string>()) << what << " N = " << N << " order " << b.order;
    }
  }
}

TEST(ShardCombination, EverySlabOfTheTripleIntegratorCertifiesAndTheSlabsCombine) {
  ChainProblem pr = paper_triple_integrator();
  const ChainCertificate c = chain_certificate(pr);  // at the spec's lambda = 13/2
  expect_shards_combine(
      [&](std::optional<Shard> s) {
        TightRequest req = default_gap(s);
        return tight_chain_log(c, c.feedback, req, tight_chain_orders(c, c.feedback, req)).facts();
      },
      "triple integrator");
}

TEST(ShardCombination, EverySlabOfTheOscillatorCertifiesAndTheSlabsCombine) {
  SkewProblem pr = paper_harmonic_oscillator();
  pr.beta = Rational(7, 20);
  const SkewCertificate c = skew_certificate(pr);
  expect_shards_combine(
      [&](std::optional<Shard> s) {
        TightRequest req = default_gap(s);
        return tight_skew_log(c, *pr.beta, req, tight_skew_orders(c, *pr.beta, req)).facts();
      },
      "oscillator");
}

}  // namespace
}  // namespace pbound
