#pragma once
// The cost of exact real root isolation, decided before CGAL is called.
//
// CGAL's root isolation first takes the square-free part, gcd(P, P'), by a modular algorithm
// that combines at most 2000 primes of 26 bits (CGAL/primes.h): when the gcd's coefficients
// need more than about 52 000 bits it never terminates and prints "primes in the array
// exhausted" forever. A repeated root with a huge coefficient (a hermite transition with
// L = 1e-297 has (r - L)^30 as a factor) does exactly that. For a square-free P the gcd is 1
// and is found from the first primes, but the isolation itself costs about d^2 tau bit
// operations (measured: d = 60, tau = 2e5 bits: 1.2 s; d = 1000, tau = 5e4: 25 s).
//
// So P (as its primitive integer multiple, degree d, largest coefficient tau bits) is within
// budget when
//   - P is square-free (proved by a gcd modulo a prime that does not divide the leading
//     coefficient) and d^2 tau <= kSquareFreeIsolationBudget, or
//   - P may have a repeated root and the Mignotte bound on the coefficients of any factor,
//     bits(lc) + d + tau + log2(d + 1) + 1, stays below kRepeatedRootBitBudget (which leaves
//     a margin under CGAL's 52 000 bits), and d^2 tau is within the square-free budget.
#include <optional>
#include <string>
#include <vector>

#include "exact/poly.h"

namespace pbound {

constexpr double kSquareFreeIsolationBudget = 2e9;   // d^2 tau, about 2 s of isolation here
constexpr std::size_t kRepeatedRootBitBudget = 45000;  // bits, below CGAL's 2000 x 26

// nullopt when isolating the roots of P is within budget; otherwise one line saying why not.
// Precondition: the coefficients are integers, not all zero (the leading one nonzero).
std::optional<std::string> isolation_over_budget(const std::vector<Integer>& coefficients);
std::optional<std::string> isolation_over_budget(const QPoly& p);

// Throws BudgetExceeded with that line.
void require_isolation_budget(const std::vector<Integer>& coefficients);

}  // namespace pbound
