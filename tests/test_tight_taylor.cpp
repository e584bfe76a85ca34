// Second-order Taylor models (interval/taylor_model.h) and the structure the tight chain search
// uses (optimize/tight_chain.h): the model stands for the function at every point of its box
// (exact rational evaluation), its remainder shrinks like the cube of the box width, the chain
// models contain F_j in exact rationals on boxes in one piece per level, the pieces are chosen
// by the box's interior (kinks of F_p on a face are not joined in), boxes are split at
// breakpoints first, and the odd symmetry halves the search without changing the bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>

#include "certify/chain_certificate.h"
#include "interval/taylor_model.h"
#include "optimize/branch_and_bound.h"
#include "optimize/tight_certify.h"
#include "optimize/tight_chain.h"
#include "catalog/examples.h"
#include "input/spec.h"
#include "test_support.h"

namespace pbound {
namespace {
using namespace pbound::testing;

// P(t) + remainder of a model at the point t (interval arithmetic on its coefficients).
Interval model_at(const TaylorModel2& m, const std::vector<double>& t) {
  Interval s = m.c + m.rem;
  for (int i = 0; i < m.dim; ++i) s += m.a[i] * Interval(t[i]);
  for (int j = 0; j < m.dim; ++j)
    for (int i = 0; i <= j; ++i) s += m.b[TaylorModel2::quad(i, j)] * Interval(t[i]) * Interval(t[j]);
  return s;
}

TEST(TaylorModel, StandsForThePolynomialAtEveryPointOfItsBox) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), centre(-2, 2), half(0.01, 1);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> c = {centre(rng), centre(rng), centre(rng)}, h = {half(rng), half(rng), half(rng)};
    std::vector<TaylorModel2> x;
    for (int i = 0; i < 3; ++i) x.push_back(TaylorModel2::variable(c[i], h[i], i, 3));
    // A product of degree 7 with constants, sums and a division by a constant.
    TaylorModel2 f = ((x[0] * x[1] + TaylorModel2(1.5)) * x[2] - x[1] * x[1] * x[1]) * (x[0] - x[2] * x[0]) / TaylorModel2(3.0);
    f = f * (x[1] + TaylorModel2(0.25)) - x[0];
    const Interval range = f.range();
    for (int k = 0; k < 20; ++k) {
      // t a dyadic double in [-1, 1], so w = c + h t is computed exactly in rationals.
      std::vector<double> t = {std::ldexp(std::round(std::ldexp(u(rng), 20)), -20), std::ldexp(std::round(std::ldexp(u(rng), 20)), -20),
                               std::ldexp(std::round(std::ldexp(u(rng), 20)), -20)};
      std::vector<Rational> w(3);
      for (int i = 0; i < 3; ++i) w[i] = Rational(c[i]) + Rational(h[i]) * Rational(t[i]);
      Rational exact = ((w[0] * w[1] + Rational(3, 2)) * w[2] - w[1] * w[1] * w[1]) * (w[0] - w[2] * w[0]) / 3;
      exact = exact * (w[1] + Rational(1, 4)) - w[0];
      EXPECT_TRUE(model_at(f, t).contains(exact)) << "trial " << trial;
      EXPECT_TRUE(range.contains(exact)) << "trial " << trial;
    }
  }
}

ChainCertificate hermite_chain(int n, int p, int smoothness) {
  nlohmann::json spec = {{"system", {{"type", "integrator_chain"}, {"n", n}}},
                         {"p", p},
                         {"R", std::vector<std::string>(p + 1, "1")},
                         {"saturation", {{"type", "hermite"}, {"p", smoothness}, {"sigma_max", "2"}, {"L", "1"}, {"S", "2"}, {"alpha", "1"}}}};
  return chain_certificate(parse_chain_problem(spec));
}

const ChainCertificate& paper_certificate() {
  static const ChainCertificate cert = [] {
    ChainProblem pr = paper_triple_integrator();
    pr.lambda = Rational(13, 2);
    return chain_certificate(pr);
  }();
  return cert;
}

// A random box inside one piece per level: each coordinate in a random cell between consecutive
// breakpoints of the objective's domain, with a face on a breakpoint now and then.
void random_single_piece_box(std::mt19937& rng, const ChainTightObjective& obj, std::vector<double>& lo, std::vector<double>& hi) {
  std::uniform_real_distribution<double> u(0, 1);
  const int n = obj.dim();
  const auto breaks = obj.breakpoints();
  lo.resize(n);
  hi.resize(n);
  for (int i = 0; i < n; ++i) {
    std::vector<double> ends = {obj.lower()[i]};
    for (double b : breaks[i])
      if (obj.lower()[i] < b && b < obj.upper()[i]) ends.push_back(b);
    ends.push_back(obj.upper()[i]);
    const std::size_t cell = std::min(ends.size() - 2, static_cast<std::size_t>(u(rng) * (ends.size() - 1)));
    const double a = ends[cell], b = ends[cell + 1], w = (b - a) * std::ldexp(1.0, -static_cast<int>(4 * u(rng)));
    const double start = u(rng) < 0.3 ? a : a + std::floor(u(rng) * 64) / 64 * (b - a - w);
    lo[i] = start;
    hi[i] = std::min(b, start + w);
  }
}

TEST(TightTaylor, ChainModelsContainExactValuesOnBoxesInOnePiecePerLevel) {
  struct Case {
    const ChainCertificate* cert;
    int order;
  };
  static const ChainCertificate c3 = hermite_chain(4, 3, 3);  // C^3 saturations: F_3 has kinks at breakpoints
  std::vector<Case> cases = {{&paper_certificate(), 1}, {&paper_certificate(), 2}, {&c3, 1}, {&c3, 3}};
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  for (const Case& cs : cases) {
    ChainTightObjective obj(cs.cert->feedback, saturation_ends(*cs.cert), cs.cert->problem.p, cs.order);
    auto ev = obj.evaluator();
    const int n = obj.dim();
    for (int trial = 0; trial < 25; ++trial) {
      std::vector<double> lo, hi;
      random_single_piece_box(rng, obj, lo, hi);
      std::optional<TaylorModel2> m = obj.taylor_model(lo, hi);
      ASSERT_TRUE(m.has_value());
      Interval range = m->range(), e = ev->enclose(lo, hi);
      for (int k = 0; k < 6; ++k) {
        std::vector<double> v(n);
        for (int i = 0; i < n; ++i) v[i] = k == 0 ? lo[i] : k == 1 ? hi[i] : lo[i] + std::ldexp(std::round(std::ldexp(u(rng), 16)), -16) * (hi[i] - lo[i]);
        Rational exact = obj.exact(v).rational();
        EXPECT_TRUE(range.contains(exact)) << "order " << cs.order << " trial " << trial << " box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi) << " point " << pbound::testing::text_of(v);
        EXPECT_TRUE(e.contains(exact)) << "order " << cs.order << " trial " << trial << " box " << pbound::testing::text_of(lo) << " to " << pbound::testing::text_of(hi) << " point " << pbound::testing::text_of(v);
      }
    }
  }
}

TEST(TightTaylor, AModelAcrossABreakpointIsRefused) {
  ChainTightObjective obj(paper_certificate().feedback, saturation_ends(paper_certificate()), 2, 2);
  EXPECT_FALSE(obj.taylor_model({0.5, 0.1, 0.1}, {1.5, 0.2, 0.2}).has_value());  // w_1 crosses 1
  EXPECT_FALSE(obj.taylor_model({-0.5, 0.1, 0.1}, {0.5, 0.2, 0.2}).has_value());  // and 0 (a piece ends there)
  EXPECT_TRUE(obj.taylor_model({1, 0.1, 0.1}, {1.5, 0.2, 0.2}).has_value());  // a face on it is fine
}

// Second order: the model's remainder (its pointwise error bound) shrinks like h^3, where a
// first-order model's would shrink like h^2: three halvings divide it by more than 200
// (h^3: 512, h^2: 64). Around a point where every level is nonlinear.
TEST(TightTaylor, TheRemainderShrinksLikeTheCubeOfTheWidth) {
  for (int order = 1; order <= 2; ++order) {
    ChainTightObjective obj(paper_certificate().feedback, saturation_ends(paper_certificate()), 2, order);
    std::vector<double> c = {1.3, 1.2, 1.4};
    auto rem = [&](double h) {
      std::vector<double> lo(3), hi(3);
      for (int i = 0; i < 3; ++i) lo[i] = c[i] - h, hi[i] = c[i] + h;
      TaylorModel2 m = *obj.taylor_model(lo, hi);
      return m.rem.hi() - m.rem.lo();
    };
    const double r1 = rem(0.04), r8 = rem(0.005);
    EXPECT_GT(r1, 0);
    EXPECT_LT(r8, r1 / 200) << "order " << order << ": " << r1 << " -> " << r8;
  }
}

// With C^p saturations F_p has a kink where sigma^(p+1) jumps. A box with a face on the
// breakpoint takes the piece of its interior only, so its enclosure is narrower than that of
// the same box reaching a hair across the breakpoint (which joins both pieces); both contain the
// exact values, at points on the face included (checked above and here).
TEST(TightTaylor, AFaceOnABreakpointUsesTheInteriorsPieceOnly) {
  static const ChainCertificate c3 = hermite_chain(3, 3, 3);
  ChainTightObjective obj(c3.feedback, saturation_ends(c3), 3, 3);
  auto ev = obj.evaluator();
  std::vector<double> lo = {1, 1.25, -1.5}, hi = {1.0625, 1.3125, -1.4375};
  Interval aligned = ev->enclose(lo, hi);
  std::vector<double> across = lo;
  across[0] = std::nextafter(1.0, 0.0);
  Interval straddling = ev->enclose(across, hi);
  EXPECT_LT(aligned.hi() - aligned.lo(), straddling.hi() - straddling.lo());
  for (double a : {1.0, 1.03125, 1.0625}) {
    std::vector<double> v = {a, 1.28125, -1.46875};
    EXPECT_TRUE(aligned.contains(obj.exact(v).rational()));
  }
}

TEST(TightBranchAndBound, BoxesAcrossABreakpointAreSplitAtOneFirst) {
  // S = 3: breakpoints at 0, +-1, +-3 on the ChainBox [-3, 3]^n, where bisection alone would
  // cut at 0, +-1.5, ... and leave boxes across +-1.
  nlohmann::json spec = {{"system", {{"type", "integrator_chain"}, {"n", 3}}},
                         {"p", 1},
                         {"R", {"1", "1"}},
                         {"saturation", {{"type", "hermite"}, {"p", 2}, {"sigma_max", "2"}, {"L", "1"}, {"S", "3"}, {"alpha", "1"}}}};
  ChainCertificate cert = chain_certificate(parse_chain_problem(spec));
  ChainTightObjective obj(cert.feedback, saturation_ends(cert), 1, 1);
  BnbOptions o;
  o.max_boxes = 3000;
  o.keep_cover = true;
  BnbResult r = maximize_abs(obj, o);
  const std::vector<double> breaks = {-1, 0, 1};
  int splits = 0, at_breakpoints = 0;
  std::function<void(long, std::vector<double>, std::vector<double>)> walk = [&](long node, std::vector<double> lo, std::vector<double> hi) {
    const BnbNode& nd = r.tree[node];
    if (nd.dim < 0) return;
    bool across = false;
    for (int i = 0; i < 3; ++i)
      for (double b : breaks) across = across || (lo[i] < b && b < hi[i]);
    ++splits;
    if (across) {
      EXPECT_TRUE(std::find(breaks.begin(), breaks.end(), nd.at) != breaks.end()) << "node " << node << " split at " << nd.at;
      ++at_breakpoints;
    }
    std::vector<double> mid_hi = hi, mid_lo = lo;
    mid_hi[nd.dim] = nd.at;
    mid_lo[nd.dim] = nd.at;
    walk(nd.left, lo, mid_hi);
    walk(nd.left + 1, mid_lo, hi);
  };
  walk(0, r.root_lo, r.root_hi);
  EXPECT_GT(splits, 100);
  EXPECT_GT(at_breakpoints, 5);
}

// |F_j(-w)| = |F_j(w)|: the search over the half w_n >= 0 (a mirror leaf at the root) gives a
// bound that holds on the other half too, checked at the mirrored points of random leaves.
TEST(TightBranchAndBound, TheMirrorHalfIsBoundedByTheSearchedHalf) {
  ChainTightObjective obj(paper_certificate().feedback, saturation_ends(paper_certificate()), 2, 2);
  BnbOptions o;
  o.max_boxes = 2000;
  o.keep_cover = true;
  BnbResult r = maximize_abs(obj, o);
  ASSERT_GE(r.tree.size(), 3u);
  EXPECT_EQ(r.tree[0].dim, 2);
  EXPECT_EQ(r.tree[0].at, 0.0);
  EXPECT_TRUE(r.tree[1].mirror);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t k = 0; k < r.leaves.size(); k += 7) {
    const BnbLeaf& L = r.leaves[k];
    EXPECT_GE(L.lo[2], 0);
    std::vector<double> v(3), minus(3);
    for (int i = 0; i < 3; ++i) v[i] = L.lo[i] + std::ldexp(std::round(std::ldexp(u(rng), 10)), -10) * (L.hi[i] - L.lo[i]), minus[i] = -v[i];
    EXPECT_EQ(obj.exact(minus).rational(), -obj.exact(v).rational());
    EXPECT_LE(abs_q(obj.exact(minus).rational()), r.upper);
  }
}

}  // namespace
}  // namespace pbound
