// Soundness of the checker's leaf enclosures for tight chain logs, in the style of Arb's tests:
// random exact rational boxes and points, and the enclosure must contain the exact value.
//   - the dyadic Taylor models (check/dyadic_taylor.h) stand pointwise for random polynomial
//     expressions built from them, and their range contains every exact value;
//   - the checker's exact jets (check/chain_series.h) agree with an independent evaluation of
//     U^(j) in the original coordinates (a power series in time of the state, sigma extended
//     by oddness here, not by the checker);
//   - the checker's leaf enclosures (the mean-value forms, the second-order Taylor model on
//     single-piece boxes, and their intersection in check::enclose_leaf) contain U^(j) at
//     random rational points of random boxes: faces on breakpoints, degenerate coordinates,
//     non-dyadic ends and breakpoints, n = 2..5 and 8, hermite saturations of class C^p and C^(p+1);
//   - forged mirror leaves are rejected at their bound fact.
// Every failure prints the inputs that produced it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

#include "certify/chain_certificate.h"
#include "check/chain_jets.h"
#include "check/chain_leaf.h"
#include "check/checker.h"
#include "check/dyadic_taylor.h"
#include "optimize/tight_certify.h"
#include "proof/emit/tight_facts.h"
#include "input/spec.h"
#include "forge.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;
using check::DInterval;
using check::Dir;
using check::DTaylor;
using check::Dyadic;

std::string str(const std::vector<Rational>& v) {
  std::ostringstream s;
  s << "(";
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << exact_string(v[i]);
  s << ")";
  return s.str();
}
std::string str(const DInterval& d) { return "[" + exact_string(d.lo.exact()) + ", " + exact_string(d.hi.exact()) + "]"; }
bool holds(const DInterval& d, const Rational& v) { return d.lo.exact() <= v && v <= d.hi.exact(); }

// ----- Dyadic Taylor models against exact polynomials -----

// A model together with the exact function it stands for (a polynomial in the box's x).
struct Modelled {
  DTaylor model;
  std::function<Rational(const std::vector<Rational>& x)> exact;
};

struct ModelBox {
  int n = 0;
  std::vector<Dyadic> center, half;
};

Rational random_q(std::mt19937& rng, long num, long den) { return random_rational(rng, num, den); }

// A dyadic interval holding q, sometimes widened to a random non-degenerate one around it (the
// function then takes the exact value q, any point of the interval would do).
DInterval holding(std::mt19937& rng, const Rational& value) {
  if (rng() % 3 != 0) return DInterval::from(value);
  Rational w = abs_q(random_q(rng, 1000, 1000000));
  return {Dyadic::from(value - w, Dir::Down), Dyadic::from(value + w * static_cast<long>(rng() % 3), Dir::Up)};
}

Modelled random_leaf(std::mt19937& rng, const ModelBox& b) {
  const int i = static_cast<int>(rng() % static_cast<unsigned>(b.n));
  const Rational c = b.center[i].exact();
  switch (rng() % 3) {
    case 0:
      return {DTaylor::variable(b.center[i], b.half[i], i, b.n), [i](const std::vector<Rational>& x) { return x[i]; }};
    case 1: {
      const Rational q = random_q(rng, 40, 7);
      return {DTaylor::constant(holding(rng, q)), [q](const std::vector<Rational>&) { return q; }};
    }
    default: {  // sum_m q_m (x_i - c)^m, degree up to 7
      const int deg = static_cast<int>(rng() % 8);
      std::vector<Rational> qs;
      std::vector<DInterval> qd;
      for (int m = 0; m <= deg; ++m) {
        qs.push_back(random_q(rng, 30, 11));
        qd.push_back(holding(rng, qs.back()));
      }
      return {DTaylor::univariate(i, b.n, DInterval::point(b.half[i]), qd, deg), [i, c, qs](const std::vector<Rational>& x) {
                Rational s = 0;
                for (std::size_t m = qs.size(); m-- > 0;) s = s * (x[i] - c) + qs[m];
                return s;
              }};
    }
  }
}

Modelled random_expression(std::mt19937& rng, const ModelBox& b, int depth) {
  if (depth == 0 || rng() % 4 == 0) return random_leaf(rng, b);
  Modelled x = random_expression(rng, b, depth - 1);
  const unsigned op = rng() % 4;
  if (op == 3) return {-x.model, [f = x.exact](const std::vector<Rational>& v) { return Rational(-f(v)); }};
  Modelled y = random_expression(rng, b, depth - 1);
  if (op == 0) return {x.model + y.model, [f = x.exact, g = y.exact](const std::vector<Rational>& v) { return Rational(f(v) + g(v)); }};
  if (op == 1) return {x.model - y.model, [f = x.exact, g = y.exact](const std::vector<Rational>& v) { return Rational(f(v) - g(v)); }};
  return {x.model * y.model, [f = x.exact, g = y.exact](const std::vector<Rational>& v) { return Rational(f(v) * g(v)); }};
}

// The model's polynomial with its interval coefficients and its remainder, at the point t,
// in exact rationals: [lo, hi] holds every value the model allows at t.
std::pair<Rational, Rational> pointwise(const DTaylor& m, const std::vector<Rational>& t) {
  Rational lo = m.c.lo.exact() + m.rem.lo.exact(), hi = m.c.hi.exact() + m.rem.hi.exact();
  auto add = [&](const DInterval& coef, const Rational& mono) {
    Rational a = coef.lo.exact() * mono, b = coef.hi.exact() * mono;
    lo += std::min(a, b);
    hi += std::max(a, b);
  };
  for (int i = 0; i < m.dim; ++i) add(m.a[i], t[i]);
  for (int j = 0; j < m.dim; ++j)
    for (int i = 0; i <= j; ++i) add(m.b[DTaylor::quad(i, j)], t[i] * t[j]);
  return {lo, hi};
}

TEST(TightLeafSoundness, DyadicTaylorModelsHoldRandomPolynomialExpressionsPointwiseAndInTheirRange) {
  std::mt19937 rng(1515);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    ModelBox b;
    b.n = 1 + static_cast<int>(rng() % DTaylor::kMaxDim);
    for (int i = 0; i < b.n; ++i) {
      b.center.push_back(Dyadic::from(random_q(rng, 50, 13), Dir::Down));
      // half: 0 (a degenerate coordinate), tiny, or up to ~4
      const unsigned kind = rng() % 5;
      b.half.push_back(kind == 0 ? Dyadic{} : Dyadic::from(abs_q(random_q(rng, 40, kind == 1 ? 1000000 : 10)), Dir::Up));
    }
    const Modelled e = random_expression(rng, b, 1 + static_cast<int>(rng() % 4));
    const DInterval R = check::range(e.model);
    for (int k = 0; k < 12; ++k) {
      std::vector<Rational> t(b.n), x(b.n);
      for (int i = 0; i < b.n; ++i) {
        t[i] = k == 0 ? Rational(-1) : k == 1 ? Rational(1) : k < 4 ? Rational(rng() % 2 ? 1 : -1) : random_q(rng, 1000003, 1000003);
        if (abs_q(t[i]) > 1) t[i] = 1 / t[i];
        x[i] = b.center[i].exact() + b.half[i].exact() * t[i];
      }
      const Rational v = e.exact(x);
      const auto [lo, hi] = pointwise(e.model, t);
      std::ostringstream in;
      in << "trial " << trial << " n " << b.n << " t " << str(t) << " x " << str(x) << " value " << exact_string(v) << " model range "
         << str(R) << " pointwise [" << exact_string(lo) << ", " << exact_string(hi) << "]";
      ASSERT_TRUE(lo <= v && v <= hi) << in.str();
      ASSERT_TRUE(holds(R, v)) << in.str();
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4800);
}

// The range of one coordinate's quadratic a t + q t^2 at its vertex and ends, with q near 0 and
// |a| near 2 |q| (the vertex at the box's face), against the exact extremes.
TEST(TightLeafSoundness, DyadicTaylorRangeContainsTheExactExtremesOfAQuadraticNearItsVertex) {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 2000; ++trial) {
    const Rational qq = random_q(rng, 1000, 997) * q(1, 1 + static_cast<long>(rng() % 1000000));
    Rational a = 2 * qq * (1 + random_q(rng, 5, 1000)) * (rng() % 2 ? 1 : -1);
    if (rng() % 4 == 0) a = 0;
    const Dyadic half = Dyadic::from(Rational(1), Dir::Down);
    const DTaylor m = DTaylor::univariate(0, 1, DInterval::point(half), {DInterval::from(0), DInterval::from(a), DInterval::from(qq)}, 2);
    const DInterval R = check::range(m);
    std::vector<Rational> cand = {a + qq, qq - a};
    if (qq != 0) {
      const Rational tv = -a / (2 * qq);
      if (abs_q(tv) <= 1) cand.push_back(a * tv + qq * tv * tv);
    }
    for (const Rational& v : cand)
      ASSERT_TRUE(holds(R, v)) << "a " << exact_string(a) << " q " << exact_string(qq) << " value " << exact_string(v) << " range " << str(R);
  }
}

// ----- Chains -----

struct TestChain {
  std::string name;
  check::CheckChain c;
  std::vector<Rational> breakpoints;  // per the union of all levels: the ends of the pieces on the line
};

check::CheckChain chain_of(const ChainCertificate& cert) {
  return check::chain_from_spec(tight_chain_facts(cert, cert.feedback, TightRequest{}, {}).front().data);
}

// A spec with the same hermite saturation at every level, at the smallest lambda.
std::string hermite_spec(int n, int p, int hp, const std::string& smax, const std::string& L, const std::string& S) {
  std::string R;
  for (int j = 0; j <= p; ++j) R += std::string(j ? ", " : "") + "\"1\"";
  return R"({"system": {"type": "integrator_chain", "n": )" + std::to_string(n) + R"(}, "p": )" + std::to_string(p) + R"(, "R": [)" + R +
         R"(], "saturation": {"type": "hermite", "p": )" + std::to_string(hp) + R"(, "sigma_max": ")" + smax + R"(", "L": ")" + L +
         R"(", "S": ")" + S + R"(", "alpha": "1"}})";
}

const std::vector<TestChain>& chains() {
  static const std::vector<TestChain> all = [] {
    std::vector<TestChain> out;
    auto add = [&](const std::string& name, const ChainProblem& pr) {
      TestChain t{name, chain_of(chain_certificate(pr)), {}};
      for (const auto& level : t.c.sigma)
        for (const auto& pc : level)
          if (!pc.from_inf) t.breakpoints.push_back(pc.from);
      out.push_back(t);
    };
    add("triple_integrator", parse_chain_problem(load_spec_file(source_path("examples/triple_integrator.json"))));
    add("piecewise_chain", parse_chain_problem(load_spec_file(source_path("examples/piecewise_chain.json"))));
    struct H {
      int n, p, hp;
      const char *smax, *L, *S;
    };
    for (const H& h : {H{2, 1, 1, "2", "1", "2"}, H{2, 3, 3, "2", "1", "2"}, H{3, 2, 3, "2", "1", "2"}, H{4, 3, 3, "2", "1", "2"},
                       H{5, 2, 2, "2", "1", "2"}, H{5, 3, 4, "2", "1", "2"}, H{3, 3, 3, "2/3", "1/3", "5/7"},
                       H{4, 2, 2, "5/3", "7/9", "13/7"}, H{8, 1, 2, "2", "1", "2"}}) {
      const std::string name = "hermite n=" + std::to_string(h.n) + " p=" + std::to_string(h.p) + " C^" + std::to_string(h.hp) +
                               " (" + h.smax + ", " + h.L + ", " + h.S + ")";
      add(name, parse_chain_problem(nlohmann::json::parse(hermite_spec(h.n, h.p, h.hp, h.smax, h.L, h.S))));
    }
    return out;
  }();
  return all;
}

// sigma on the line from the pieces on r >= 0 (sigma(-r) = -sigma(r)), composed with a power
// series g in time (truncated to g's length): Horner's rule on series.
using Series = std::vector<Rational>;
Series times(const Series& a, const Series& b) {
  Series o(a.size(), Rational(0));
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t m = 0; m <= k; ++m) o[k] += a[m] * b[k - m];
  return o;
}
Series saturate(const std::vector<check::CheckPiece>& pos, Series g) {
  const bool negative = g[0] < 0;
  if (negative)
    for (auto& v : g) v = -v;
  const check::CheckPiece* piece = nullptr;
  for (const auto& pc : pos)
    if (pc.from <= g[0] && (pc.to_inf || g[0] <= pc.to)) piece = &pc;  // at a breakpoint: the right one (the checker takes the left)
  if (!piece) throw std::logic_error("no piece holds the argument");
  Series s(g.size(), Rational(0));
  for (std::size_t k = piece->c.size(); k-- > 0;) {
    s = times(s, g);
    s[0] += piece->c[k];
  }
  if (negative)
    for (auto& v : s) v = -v;
  return s;
}

// U^(j) at the state of saturation arguments w, in the original coordinates x' = shift(x) + e_n u:
// u(x) = -a_n sigma_n(k_n x + a_{n-1} sigma_{n-1}(... + a_1 sigma_1(k_1 x))), x(tau) a power series.
Rational independent_jet(const check::CheckChain& c, int j, const std::vector<Rational>& w) {
  const int n = c.n;
  std::vector<Rational> r(n), x(n, Rational(0));
  for (int i = 0; i < n; ++i) r[i] = w[i] - (i ? c.a[i - 1] * saturate(c.sigma_pos[i - 1], {w[i - 1]})[0] : Rational(0));
  for (int i = 0; i < n; ++i)
    for (int t = 0; t < n; ++t) x[i] += c.Kinv[i][t] * r[t];
  for (int i = 0; i < n; ++i) {  // K x = r, so that the state is the one of w
    Rational s = 0;
    for (int t = 0; t < n; ++t) s += c.k[i][t] * x[t];
    if (s != r[i]) throw std::logic_error("K^-1 is not the inverse of K: row " + std::to_string(i) + " K x = " + exact_string(s) + ", r = " + exact_string(r[i]) + " w " + str(w) + " x " + str(x));
  }
  std::vector<Series> X(n, Series(j + 1, Rational(0)));
  for (int i = 0; i < n; ++i) X[i][0] = x[i];
  Series u;
  for (int k = 0; k <= j; ++k) {
    Series inner(j + 1, Rational(0));
    for (int i = 0; i < n; ++i) {
      Series arg = inner;
      for (int t = 0; t < n; ++t)
        for (int m = 0; m <= j; ++m) arg[m] += c.k[i][t] * X[t][m];
      Series s = saturate(c.sigma_pos[i], arg);
      for (int m = 0; m <= j; ++m) inner[m] = c.a[i] * s[m];
    }
    u = inner;
    for (auto& v : u) v = -v;
    if (k == j) break;
    for (int i = 0; i + 1 < n; ++i) X[i][k + 1] = X[i + 1][k] / (k + 1);
    X[n - 1][k + 1] = u[k] / (k + 1);
  }
  Rational fact = 1;
  for (int t = 2; t <= j; ++t) fact *= t;
  return fact * u[j];
}

// A random rational of [lo, hi] with a large non-dyadic denominator, or an end.
Rational point_in(std::mt19937& rng, const Rational& lo, const Rational& hi) {
  const unsigned kind = rng() % 6;
  if (kind == 0) return lo;
  if (kind == 1) return hi;
  const long den = 999983;
  return lo + (hi - lo) * q(static_cast<long>(rng() % (den + 1)), den);
}

// One coordinate's range in a cell [a, b] between consecutive breakpoints of its level (or
// across several cells when `single` is false): a face on a breakpoint now and then, a
// degenerate coordinate (sometimes exactly at a breakpoint), ends with non-dyadic denominators.
void random_coordinate(std::mt19937& rng, const std::vector<check::CheckPiece>& line, bool single, Rational& lo, Rational& hi) {
  std::vector<Rational> ends;
  for (const auto& pc : line)
    if (!pc.from_inf) ends.push_back(pc.from);
  ends.insert(ends.begin(), Rational(ends.front() - 1));
  ends.push_back(Rational(ends.back() + 1));
  std::size_t cell = rng() % (ends.size() - 1);
  const std::size_t last = single ? cell + 1 : std::min(ends.size() - 1, cell + 1 + rng() % 3);
  const Rational a = ends[cell], b = ends[last];
  const unsigned kind = rng() % 7;
  if (kind == 0) {  // degenerate
    lo = hi = rng() % 2 ? a : point_in(rng, a, b);
    return;
  }
  const Rational scale = q(1, 1 + static_cast<long>(rng() % 3) * static_cast<long>(rng() % 1000));
  const Rational width = (b - a) * scale * q(static_cast<long>(1 + rng() % 997), 997);
  if (kind == 1) lo = a, hi = a + width;       // the lower face on a breakpoint
  else if (kind == 2) hi = b, lo = b - width;  // the upper face on a breakpoint
  else if (kind == 3) lo = a, hi = b;          // the whole cell
  else {
    lo = a + (b - a - width) * q(static_cast<long>(rng() % 1000), 999);
    hi = lo + width;
  }
}

struct LeafCase {
  std::vector<Rational> lo, hi;
  int j = 0;
};

std::string describe(const TestChain& t, const LeafCase& L) {
  return t.name + " order " + std::to_string(L.j) + " box lo " + str(L.lo) + " hi " + str(L.hi);
}

TEST(TightLeafSoundness, TheCheckersExactJetsAgreeWithAnIndependentSeriesInTheOriginalCoordinates) {
  std::mt19937 rng(404);
  int compared = 0;
  for (const TestChain& t : chains())
    for (int trial = 0; trial < 12; ++trial) {
      std::vector<Rational> w(t.c.n);
      for (int i = 0; i < t.c.n; ++i) {
        Rational lo, hi;
        random_coordinate(rng, t.c.sigma[i], true, lo, hi);
        w[i] = point_in(rng, lo, hi);
      }
      for (int j = 0; j <= t.c.p; ++j) {
        std::vector<Rational> x;
        const Rational mine = check::exact_chain(t.c, j, w, x), other = independent_jet(t.c, j, w);
        ASSERT_EQ(mine, other) << t.name << " order " << j << " w " << str(w);
        ++compared;
      }
    }
  EXPECT_GT(compared, 200);
}

// Every enclosure the checker may accept a leaf by contains U^(j) at the box's points.
void expect_encloses(const TestChain& t, const LeafCase& L, std::mt19937& rng, int points, int& checked) {
  const check::CheckChain& c = t.c;
  const DInterval first = check::enclose_chain(c, L.j, L.lo, L.hi);
  const auto pieces = check::single_pieces(c, L.lo, L.hi);
  std::optional<DInterval> taylor;
  if (pieces) taylor = check::enclose_chain_taylor(c, L.j, L.lo, L.hi, *pieces);
  // A claim no enclosure fits in: enclose_leaf then intersects both forms where it can.
  const DInterval leaf = check::enclose_leaf(c, L.j, L.lo, L.hi, Rational(0), Rational(0));
  for (int k = 0; k < points; ++k) {
    std::vector<Rational> w(c.n);
    for (int i = 0; i < c.n; ++i) w[i] = k == 0 ? L.lo[i] : k == 1 ? L.hi[i] : point_in(rng, L.lo[i], L.hi[i]);
    const Rational v = independent_jet(c, L.j, w);
    std::ostringstream in;
    in << describe(t, L) << " w " << str(w) << " U^(j) " << exact_string(v) << " first-order " << str(first) << " leaf " << str(leaf);
    if (taylor) in << " taylor " << str(*taylor) << " pieces";
    if (pieces)
      for (int p : *pieces) in << " " << p;
    ASSERT_TRUE(holds(first, v)) << in.str();
    if (taylor) {
      ASSERT_TRUE(holds(*taylor, v)) << in.str();
    }
    ASSERT_TRUE(holds(leaf, v)) << in.str();
    ++checked;
  }
}

TEST(TightLeafSoundness, TheSecondOrderModelContainsUjOnRandomSinglePieceBoxes) {
  std::mt19937 rng(2026);
  int checked = 0, boxes = 0;
  for (const TestChain& t : chains())
    for (int trial = 0; trial < 14; ++trial) {
      LeafCase L;
      L.lo.resize(t.c.n);
      L.hi.resize(t.c.n);
      for (int i = 0; i < t.c.n; ++i) random_coordinate(rng, t.c.sigma[i], true, L.lo[i], L.hi[i]);
      ASSERT_TRUE(check::single_pieces(t.c, L.lo, L.hi).has_value()) << describe(t, L);
      for (L.j = 0; L.j <= t.c.p; ++L.j) {
        expect_encloses(t, L, rng, 6, checked);
        ++boxes;
      }
    }
  EXPECT_GT(boxes, 300);
  EXPECT_EQ(checked, 6 * boxes);
}

TEST(TightLeafSoundness, TheMeanValueFormsContainUjOnRandomBoxesAcrossBreakpoints) {
  std::mt19937 rng(31);
  int checked = 0;
  for (const TestChain& t : chains())
    for (int trial = 0; trial < 6; ++trial) {
      LeafCase L;
      L.lo.resize(t.c.n);
      L.hi.resize(t.c.n);
      for (int i = 0; i < t.c.n; ++i) random_coordinate(rng, t.c.sigma[i], false, L.lo[i], L.hi[i]);
      for (L.j = 0; L.j <= t.c.p; ++L.j) expect_encloses(t, L, rng, 6, checked);
    }
  EXPECT_GT(checked, 300);
}

// Tiny boxes around a breakpoint of every level at once (the model's box, rounded outward,
// reaches past the breakpoint; the leaf box does not): the model of the one piece still holds.
TEST(TightLeafSoundness, TheSecondOrderModelHoldsOnTinyBoxesWithAFaceOnEveryLevelsBreakpoint) {
  std::mt19937 rng(5);
  int checked = 0;
  for (const TestChain& t : chains()) {
    const check::CheckChain& c = t.c;
    for (int trial = 0; trial < 6; ++trial) {
      LeafCase L;
      for (int i = 0; i < c.n; ++i) {
        std::vector<Rational> b;
        for (const auto& pc : c.sigma[i])
          if (!pc.from_inf) b.push_back(pc.from);
        const Rational at = b[rng() % b.size()], eps = q(1, 3 * (1 + static_cast<long>(rng() % 100000)));
        const bool below = rng() % 2;
        L.lo.push_back(below ? at - eps : at);
        L.hi.push_back(below ? at : at + eps);
      }
      ASSERT_TRUE(check::single_pieces(c, L.lo, L.hi).has_value()) << describe(t, L);
      for (L.j = 0; L.j <= c.p; ++L.j) expect_encloses(t, L, rng, 5, checked);
    }
  }
  EXPECT_GT(checked, 200);
}

// The leaf rule accepts a claim when the mean-value forms fit in it, or, on a single-piece box,
// their intersection with the Taylor model's range does; check::enclose_leaf tries the Taylor
// model first, and must accept exactly those claims: claims at, just inside and just outside
// each enclosure's ends.
TEST(TightLeafSoundness, EncloseLeafAcceptsExactlyTheClaimsTheMeanValueFormsOrTheirIntersectionWithTheTaylorModelFit) {
  std::mt19937 rng(77);
  int claims = 0, taylor_alone = 0, intersection_only = 0, rejected = 0;
  auto fits = [](const DInterval& e, const Rational& lo, const Rational& hi) { return lo <= e.lo.exact() && e.hi.exact() <= hi; };
  for (const TestChain& t : chains())
    for (int trial = 0; trial < 8; ++trial) {
      LeafCase L;
      L.lo.resize(t.c.n);
      L.hi.resize(t.c.n);
      for (int i = 0; i < t.c.n; ++i) random_coordinate(rng, t.c.sigma[i], trial % 4 != 0, L.lo[i], L.hi[i]);
      for (L.j = 0; L.j <= t.c.p; ++L.j) {
        const DInterval mv = check::enclose_chain(t.c, L.j, L.lo, L.hi);
        const auto pieces = check::single_pieces(t.c, L.lo, L.hi);
        std::vector<DInterval> ends = {mv};
        std::optional<DInterval> both;
        if (pieces) {
          const DInterval tm = check::enclose_chain_taylor(t.c, L.j, L.lo, L.hi, *pieces);
          DInterval cut;
          ASSERT_TRUE(check::intersect(mv, tm, cut)) << describe(t, L);
          both = cut;
          ends.push_back(tm);
          ends.push_back(cut);
        }
        for (const DInterval& e : ends)
          for (int lo_step = -1; lo_step <= 1; ++lo_step)
            for (int hi_step = -1; hi_step <= 1; ++hi_step) {
              const Rational width = e.hi.exact() - e.lo.exact(), nudge = width == 0 ? q(1, 1 << 20) : width / 1024;
              const Rational lo = e.lo.exact() + lo_step * nudge, hi = e.hi.exact() + hi_step * nudge;
              if (lo > hi) continue;
              const bool expected = fits(mv, lo, hi) || (both && fits(*both, lo, hi));
              const bool accepted = fits(check::enclose_leaf(t.c, L.j, L.lo, L.hi, lo, hi), lo, hi);
              ASSERT_EQ(accepted, expected) << describe(t, L) << " claim [" << exact_string(lo) << ", " << exact_string(hi) << "]";
              ++claims;
              if (!expected) ++rejected;
              if (expected && !fits(mv, lo, hi)) {
                const DInterval tm = ends[1];
                ++(fits(tm, lo, hi) ? taylor_alone : intersection_only);
              }
            }
      }
    }
  EXPECT_GT(claims, 2000);
  EXPECT_GT(taylor_alone, 50);       // accepted by the Taylor model alone, where the mean-value forms do not fit
  EXPECT_GT(intersection_only, 10);  // accepted only by the intersection
  EXPECT_GT(rejected, 500);
}

// The checker's interval product: its ends are the exact least and greatest products of the
// operands' ends, rounded down and up to the 62-bit dyadic grid, whatever the signs (points,
// zeros, intervals across 0); and a rational's dyadic enclosure holds it within one unit.
TEST(TightLeafSoundness, TheIntervalProductIsTheOutwardRoundingOfTheExactExtremeProductsOfItsEnds) {
  std::mt19937 rng(62);
  auto random_rational = [&]() -> Rational {
    const unsigned kind = rng() % 6;
    if (kind == 0) return 0;
    const long num = static_cast<long>(rng() % 2000001) - 1000000, den = 1 + static_cast<long>(rng() % 999999);
    Rational v = q(num, den);
    if (kind == 1) v *= q(1, 1L << 40);
    if (kind == 2) v *= q(1L << 40);
    return v;
  };
  auto random_interval = [&]() {
    Rational a = random_rational(), b = rng() % 5 == 0 ? a : random_rational();
    if (a > b) std::swap(a, b);
    return DInterval{Dyadic::from(a, Dir::Down), Dyadic::from(b, Dir::Up)};
  };
  int signs[3][3] = {};
  for (int trial = 0; trial < 20000; ++trial) {
    const Rational v = random_rational();
    const Dyadic down = Dyadic::from(v, Dir::Down), up = Dyadic::from(v, Dir::Up);
    ASSERT_TRUE(down.exact() <= v && v <= up.exact()) << exact_string(v);
    if (v != 0) {
      Rational ulp = 1;
      if (down.e >= 0) mpq_mul_2exp(ulp.get_mpq_t(), ulp.get_mpq_t(), static_cast<mp_bitcnt_t>(down.e));
      else mpq_div_2exp(ulp.get_mpq_t(), ulp.get_mpq_t(), static_cast<mp_bitcnt_t>(-down.e));
      ASSERT_LE(up.exact() - down.exact(), ulp) << exact_string(v);
    }
    const DInterval A = random_interval(), B = random_interval(), P = A * B;
    const Rational ends[4] = {A.lo.exact() * B.lo.exact(), A.lo.exact() * B.hi.exact(), A.hi.exact() * B.lo.exact(),
                              A.hi.exact() * B.hi.exact()};
    const Rational lo = *std::min_element(ends, ends + 4), hi = *std::max_element(ends, ends + 4);
    ASSERT_EQ(P.lo.exact(), Dyadic::from(lo, Dir::Down).exact()) << str(A) << " * " << str(B) << " = " << str(P);
    ASSERT_EQ(P.hi.exact(), Dyadic::from(hi, Dir::Up).exact()) << str(A) << " * " << str(B) << " = " << str(P);
    auto sign_class = [](const DInterval& x) { return x.lo.m >= 0 ? 0 : x.hi.m <= 0 ? 1 : 2; };
    ++signs[sign_class(A)][sign_class(B)];
  }
  for (const auto& row : signs)
    for (int count : row) EXPECT_GT(count, 100);  // every pair of sign cases was met
}

// ----- Mirror leaves -----

std::vector<Fact> coarse_log(std::optional<Shard> shard = std::nullopt) {
  static const ChainCertificate cert = [] {
    ChainProblem pr = parse_chain_problem(load_spec_file(source_path("examples/triple_integrator.json")));
    pr.lambda = q(13, 2);
    return chain_certificate(pr);
  }();
  TightRequest req;
  req.bnb.gap = 0.5;
  req.bnb.max_boxes = 600;
  req.bnb.keep_cover = true;
  req.bnb.threads = 1;
  req.seed_evals = 200;
  req.shard = shard;
  return tight_chain_log(cert, cert.feedback, req, tight_chain_orders(cert, cert.feedback, req)).facts();
}

std::string failing_fact(std::vector<Fact> log) {
  restate(log);
  check::CheckResult r = check::check_log(log);
  return r.ok ? std::string() : r.failure->id + ": " + r.failure->what;
}

Fact& first_bound(std::vector<Fact>& log) {
  for (Fact& f : log)
    if (f.rule == "tight.bound") return f;
  throw std::logic_error("no bound fact");
}

TEST(TightLeafSoundness, ACoarseLogWithAMirrorLeafPasses) {
  std::vector<Fact> log = coarse_log();
  ASSERT_EQ(first_bound(log).data["tree"][1], "M");
  EXPECT_EQ(failing_fact(log), "");
}

// The same searched half behind a root split along another coordinate: its leaves' boxes are
// not that tree's, so the bound fails.
TEST(TightLeafSoundness, AMirrorLeafWithTheRootSplitAlongAnotherCoordinateIsRejected) {
  std::vector<Fact> log = coarse_log();
  Fact& b = first_bound(log);
  const int k = b.data["tree"][0][0];
  for (int other = 0; other < 3; ++other) {
    if (other == k) continue;
    std::vector<Fact> forged = log;
    first_bound(forged).data["tree"][0][0] = other;
    const std::string f = failing_fact(forged);
    EXPECT_EQ(f.substr(0, b.id.size()), b.id) << "split along " << other << ": " << f;
  }
}

// The searched half's leaves mirrored into the lower half (the tree's order swapped: "M" as the
// upper child): the mirror rule is for the lower child only.
TEST(TightLeafSoundness, AMirrorLeafAsTheUpperChildIsRejected) {
  std::vector<Fact> log = coarse_log();
  Fact& b = first_bound(log);
  nlohmann::json tree = b.data["tree"], moved = nlohmann::json::array();
  moved.push_back(tree[0]);
  for (std::size_t i = 2; i < tree.size(); ++i) moved.push_back(tree[i]);
  moved.push_back("M");
  b.data["tree"] = moved;
  const std::string f = failing_fact(log);
  EXPECT_EQ(f.substr(0, b.id.size()), b.id) << f;
}

// A mirror leaf whose root box is a shard's slab that is not symmetric about 0.
TEST(TightLeafSoundness, AMirrorLeafOnAShardSlabNotSymmetricAboutZeroIsRejected) {
  std::vector<Fact> log = coarse_log(Shard{1, 2});
  Fact& b = first_bound(log);
  ASSERT_EQ(failing_fact(log), "");
  nlohmann::json tree = b.data["tree"];
  int k = 0;
  for (const Fact& f : log)
    if (f.rule == "tight.domain") {
      for (int i = 0; i < 3; ++i)
        if (parse_rational(f.data["lo"][i].get<std::string>()) < 0 && parse_rational(f.data["hi"][i].get<std::string>()) > 0) k = i;
    }
  nlohmann::json forged = nlohmann::json::array({nlohmann::json::array({k, "0"}), "M"});
  for (const auto& node : tree) forged.push_back(node);
  b.data["tree"] = forged;
  const std::string f = failing_fact(log);
  EXPECT_EQ(f.substr(0, b.id.size()), b.id) << f;
  EXPECT_NE(f.find("not symmetric"), std::string::npos) << f;
}

// A mirror leaf whose searched half claims smaller enclosures than its leaves (the upper half
// replayed with a forged bound) is rejected at the bound: upper is the max over the leaves.
TEST(TightLeafSoundness, AMirrorLogWhoseUpperIsBelowItsLeavesIsRejected) {
  std::vector<Fact> log = coarse_log();
  Fact& b = first_bound(log);
  b.data["upper"] = exact_string(parse_rational(b.data["upper"].get<std::string>()) / 2);
  const std::string f = failing_fact(log);
  EXPECT_EQ(f.substr(0, b.id.size()), b.id) << f;
}

}  // namespace
}  // namespace pbound
