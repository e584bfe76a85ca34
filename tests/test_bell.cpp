// Exact identities of partial Bell polynomials and Faa di Bruno's formula.
#include <gtest/gtest.h>

#include <random>

#include "exact/bell.h"
#include "exact/poly.h"

using namespace pbound;

namespace {
Integer stirling2(int k, int a) {  // S(k, a) by its own recurrence S(k,a) = a S(k-1,a) + S(k-1,a-1)
  std::vector<std::vector<Integer>> S(k + 1, std::vector<Integer>(k + 1, 0));
  S[0][0] = 1;
  for (int i = 1; i <= k; ++i)
    for (int j = 1; j <= i; ++j) S[i][j] = j * S[i - 1][j] + S[i - 1][j - 1];
  return S[k][a];
}
Integer factorial(int k) {
  Integer f = 1;
  for (int i = 2; i <= k; ++i) f *= i;
  return f;
}
Rational q(long a, long b) {
  Rational r(a, b);
  r.canonicalize();
  return r;
}
Integer binom(int n, int k) {
  Integer r;
  mpz_bin_uiui(r.get_mpz_t(), n, k);
  return r;
}
}  // namespace

TEST(PartialBell, AllOnesGiveStirlingNumbersOfTheSecondKind) {
  const int K = 12;
  std::vector<Rational> ones(K, Rational(1));
  auto B = partial_bell_table(ones, K);
  for (int k = 1; k <= K; ++k)
    for (int a = 1; a <= k; ++a) EXPECT_EQ(B[k][a], Rational(stirling2(k, a))) << "k=" << k << " a=" << a;
}

TEST(PartialBell, FactorialArgumentsGiveLahNumbers) {
  const int K = 12;
  std::vector<Rational> f;
  for (int i = 1; i <= K; ++i) f.emplace_back(factorial(i));
  auto B = partial_bell_table(f, K);
  for (int k = 1; k <= K; ++k)
    for (int a = 1; a <= k; ++a) {
      // L(k, a) = C(k-1, a-1) k! / a!
      Rational lah(binom(k - 1, a - 1) * factorial(k), factorial(a));
      lah.canonicalize();
      EXPECT_EQ(B[k][a], lah) << "k=" << k << " a=" << a;
    }
}

TEST(PartialBell, DependsOnlyOnTheFirstKMinusAPlusOneArguments) {
  std::vector<Rational> x = {Rational(3, 2), Rational(-1, 3), Rational(5), Rational(7, 11), Rational(2)};
  for (int k = 1; k <= 5; ++k)
    for (int a = 1; a <= k; ++a) {
      std::vector<Rational> y = x;
      for (int i = k - a + 1; i < 5; ++i) y[i] = Rational(1000 + i);
      EXPECT_EQ(partial_bell(k, a, x), partial_bell(k, a, y)) << "k=" << k << " a=" << a;
    }
}

TEST(PartialBell, IsHomogeneousOfDegreeA) {  // paper, Remark 2
  std::vector<Rational> x = {Rational(2, 3), Rational(5, 7), Rational(-3), Rational(1, 9), Rational(4), Rational(1, 2)};
  Rational t(3, 5);
  std::vector<Rational> tx;
  for (auto& v : x) tx.push_back(t * v);
  for (int k = 1; k <= 6; ++k)
    for (int a = 1; a <= k; ++a) {
      Rational ta = 1;
      for (int i = 0; i < a; ++i) ta *= t;
      EXPECT_EQ(partial_bell(k, a, tx), ta * partial_bell(k, a, x));
    }
}

// Faa di Bruno (Lemma 1) against direct differentiation of a composition of polynomials.
TEST(FaaDiBruno, MatchesDirectDifferentiationOfRandomPolynomialCompositions) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coef(-9, 9), den(1, 5);
  auto random_poly = [&](int d) {
    std::vector<Rational> c;
    for (int i = 0; i <= d; ++i) c.push_back(q(coef(rng), den(rng)));
    return QPoly(c);
  };
  auto compose = [](const QPoly& rho, const QPoly& phi) {
    QPoly r;
    for (int k = rho.degree(); k >= 0; --k) r = r * phi + QPoly::constant(rho.coefficient(k));
    return r;
  };
  for (int trial = 0; trial < 20; ++trial) {
    QPoly rho = random_poly(4), phi = random_poly(3);
    Rational t = q(coef(rng), den(rng));
    QPoly h = compose(rho, phi);
    for (int k = 1; k <= 7; ++k) {
      std::vector<Rational> dphi;
      for (int i = 1; i <= k; ++i) dphi.push_back(phi.derivative(i)(t));
      auto B = partial_bell_table(dphi, k);
      Rational sum = 0;
      for (int a = 1; a <= k; ++a) sum += rho.derivative(a)(phi(t)) * B[k][a];
      EXPECT_EQ(sum, h.derivative(k)(t)) << "trial " << trial << " k=" << k << " rho=" << rho.to_string()
                                         << " phi=" << phi.to_string() << " t=" << t;
    }
  }
}

TEST(PartialBell, PolynomialArgumentsAgreeWithPointwiseEvaluation) {
  std::vector<QPoly> xs = {QPoly({Rational(1), Rational(2)}), QPoly({Rational(0), Rational(1, 3), Rational(1)}),
                           QPoly({Rational(5, 2)}), QPoly({Rational(-1), Rational(0), Rational(0), Rational(2)})};
  auto B = partial_bell_table(xs, 4);
  for (Rational s : {Rational(0), Rational(1, 2), Rational(-3, 7), Rational(2)}) {
    std::vector<Rational> xv;
    for (auto& p : xs) xv.push_back(p(s));
    auto Bv = partial_bell_table(xv, 4);
    for (int k = 0; k <= 4; ++k)
      for (int a = 0; a <= k; ++a) EXPECT_EQ(B[k][a](s), Bv[k][a]) << "k=" << k << " a=" << a << " s=" << s;
  }
}
