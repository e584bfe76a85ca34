#pragma once
// Exact D-th roots of nonnegative rationals, or rational upper bounds of them.
#include <optional>

#include "exact/rational.h"

namespace pbound {

// r^(1/D) when it is rational (r >= 0, D >= 1), else nullopt.
std::optional<Rational> exact_root(const Rational& r, int D);

// A rational v >= r^(1/D) with v - r^(1/D) <= 2^-bits r^(1/D); exactly r^(1/D) when rational
// (then *is_exact, when given, is set to true).
Rational root_upper(const Rational& r, int D, int bits = 64, bool* is_exact = nullptr);

}  // namespace pbound
