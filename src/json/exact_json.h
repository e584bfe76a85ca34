#pragma once
// Exact rationals as JSON: each number a "p/q" string (exact_string), vectors as lists,
// matrices as lists of rows. One rendering for reports and proof-log data.
#include <nlohmann/json.hpp>
#include <vector>

#include "exact/linear_algebra.h"

namespace pbound {

inline nlohmann::json exact_json(const std::vector<Rational>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : v) a.push_back(exact_string(x));
  return a;
}

inline nlohmann::json exact_json(const RationalMatrix& M) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& row : M) a.push_back(exact_json(row));
  return a;
}

}  // namespace pbound
