#include "exact/isolation_budget.h"

#include <cmath>
#include <cstdint>

#include "exact/budget_error.h"
#include "exact/poly_producer.h"

namespace pbound {

namespace {
using Residues = std::vector<std::uint64_t>;  // coefficient k of x^k, modulo a prime below 2^31

void trim(Residues& a) {
  while (!a.empty() && a.back() == 0) a.pop_back();
}

std::uint64_t inverse_mod(std::uint64_t a, std::uint64_t m) {  // a^(m-2) mod m, m prime
  std::uint64_t r = 1, e = m - 2;
  for (a %= m; e; e >>= 1, a = a * a % m)
    if (e & 1) r = r * a % m;
  return r;
}

// Degree of gcd(a, b) over GF(m); a and b nonzero.
int gcd_degree_mod(Residues a, Residues b, std::uint64_t m) {
  trim(a);
  trim(b);
  while (!b.empty()) {
    // a <- a mod b
    std::uint64_t inv = inverse_mod(b.back(), m);
    while (a.size() >= b.size()) {
      std::uint64_t f = a.back() * inv % m;
      std::size_t shift = a.size() - b.size();
      for (std::size_t k = 0; k < b.size(); ++k) a[shift + k] = (a[shift + k] + (m - f) * b[k]) % m;
      trim(a);
      if (a.empty()) break;
    }
    std::swap(a, b);
  }
  return static_cast<int>(a.size()) - 1;
}

// True when P is proved square-free: gcd(P, P') = 1 modulo a prime not dividing lc(P) (a
// repeated factor Q^2 of P would survive modulo such a prime with its full degree). False
// means "perhaps not" (a repeated root, or three unlucky primes).
bool proved_square_free(const std::vector<Integer>& c) {
  const std::uint64_t primes[] = {2147483647u, 2147483629u, 2147483587u};
  const std::size_t d = c.size() - 1;
  int tried = 0;
  for (std::uint64_t m : primes) {
    if (mpz_fdiv_ui(c.back().get_mpz_t(), m) == 0) continue;
    Residues a(c.size()), da(d);
    for (std::size_t k = 0; k <= d; ++k) a[k] = mpz_fdiv_ui(c[k].get_mpz_t(), m);
    for (std::size_t k = 1; k <= d; ++k) da[k - 1] = a[k] * (k % m) % m;
    if (gcd_degree_mod(a, da, m) == 0) return true;
    if (++tried == 3) break;
  }
  return false;
}
}  // namespace

std::optional<std::string> isolation_over_budget(const std::vector<Integer>& c) {
  if (c.size() <= 2) return std::nullopt;  // constants and linear polynomials are trivial
  const double d = static_cast<double>(c.size() - 1);
  std::size_t tau = 0;
  for (const auto& x : c) tau = std::max(tau, mpz_sizeinbase(x.get_mpz_t(), 2));
  const double cost = d * d * static_cast<double>(tau);
  auto describe = [&]() {
    return "a polynomial of degree " + std::to_string(c.size() - 1) + " with " + std::to_string(tau) + "-bit coefficients";
  };
  if (cost > kSquareFreeIsolationBudget)
    return "exact root isolation of " + describe() + " exceeds the budget degree^2 x bits <= " +
           std::to_string(static_cast<long long>(kSquareFreeIsolationBudget)) +
           " (the spec's numbers or orders are too large)";
  if (proved_square_free(c)) return std::nullopt;
  const std::size_t mignotte = mpz_sizeinbase(c.back().get_mpz_t(), 2) + (c.size() - 1) + tau +
                               static_cast<std::size_t>(std::ceil(std::log2(d + 1))) + 1;
  if (mignotte > kRepeatedRootBitBudget)
    return "exact root isolation of " + describe() + " and a repeated root needs a gcd of up to " +
           std::to_string(mignotte) + " bits, above the budget of " + std::to_string(kRepeatedRootBitBudget) +
           " (CGAL's modular gcd would not terminate; the spec's numbers are too large)";
  return std::nullopt;
}

std::optional<std::string> isolation_over_budget(const QPoly& p) {
  if (p.degree() <= 1) return std::nullopt;
  return isolation_over_budget(integer_multiple(p));
}

void require_isolation_budget(const std::vector<Integer>& coefficients) {
  if (auto why = isolation_over_budget(coefficients)) throw BudgetExceeded(*why);
}

}  // namespace pbound
