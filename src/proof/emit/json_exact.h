#pragma once
// Exact values as proof-log JSON: rationals as "p/q" strings, polynomials as coefficient lists
// (constant first), intervals as [lo, hi]. The checker reads the same forms (check/read_exact.h).
#include <nlohmann/json.hpp>
#include <vector>

#include "exact/mpoly.h"
#include "exact/real_roots.h"

namespace pbound {

nlohmann::json rational_json(const Rational& q);
nlohmann::json rationals_json(const std::vector<Rational>& v);
nlohmann::json poly_json(const QPoly& p);
nlohmann::json interval_json(const Rational& lo, const Rational& hi);
// [{exponents, beta_coefficients}] of a polynomial in (w, tau) with coefficients in Q[beta].
nlohmann::json mpoly_json(const MPoly& P);

}  // namespace pbound
