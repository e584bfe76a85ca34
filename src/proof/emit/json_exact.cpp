#include "proof/emit/json_exact.h"

namespace pbound {

nlohmann::json rational_json(const Rational& q) { return exact_string(q); }

nlohmann::json rationals_json(const std::vector<Rational>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& q : v) a.push_back(exact_string(q));
  return a;
}

nlohmann::json poly_json(const QPoly& p) { return p.exact_coefficients(); }

nlohmann::json interval_json(const Rational& lo, const Rational& hi) { return nlohmann::json::array({exact_string(lo), exact_string(hi)}); }

nlohmann::json mpoly_json(const MPoly& P) {
  nlohmann::json terms = nlohmann::json::array();
  for (const auto& [e, c] : P.terms()) terms.push_back({{"exponents", e}, {"beta_coefficients", c.exact_coefficients()}});
  return terms;
}

}  // namespace pbound
