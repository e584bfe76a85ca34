#pragma once
// Plants written in other coordinates: x = P xi hides (Ab, bb) as (P Ab P^-1, P bb), and the
// lti spec that states it. Shared by the tests of the LTI reduction and of its tuning.
#include <nlohmann/json.hpp>
#include <random>

#include "exact/linear_algebra.h"
#include "exact/rational.h"
#include "test_support.h"
#include "exact/matrix_algebra.h"

namespace pbound::testing::lti {

inline RationalMatrix mat(std::initializer_list<std::initializer_list<long>> rows) {
  RationalMatrix M;
  for (auto r : rows) {
    std::vector<Rational> row;
    for (long x : r) row.push_back(q(x));
    M.push_back(row);
  }
  return M;
}
inline std::vector<Rational> vec(std::initializer_list<long> v) {
  std::vector<Rational> out;
  for (long x : v) out.push_back(q(x));
  return out;
}

// A random invertible integer matrix with entries in [-3, 3].
inline RationalMatrix random_invertible(std::mt19937& rng, int n) {
  std::uniform_int_distribution<long> d(-3, 3);
  for (;;) {
    RationalMatrix P(static_cast<std::size_t>(n), std::vector<Rational>(static_cast<std::size_t>(n)));
    for (auto& row : P)
      for (auto& x : row) x = q(d(rng));
    if (rank(P) == n) return P;
  }
}

struct Hidden {
  RationalMatrix A;
  std::vector<Rational> b;
};
// x = P xi: A = P Ab P^-1, b = P bb.
inline Hidden hide(const RationalMatrix& Ab, const std::vector<Rational>& bb, const RationalMatrix& P) {
  return {multiply(multiply(P, Ab), inverse(P)), multiply(P, bb)};
}

inline nlohmann::json rat_json(const std::vector<Rational>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : v) a.push_back(exact_string(x));
  return a;
}
// An lti spec: the given (A, b) and the other keys of `base` (a chain or skew example).
inline nlohmann::json lti_spec(const Hidden& h, nlohmann::json base) {
  nlohmann::json A = nlohmann::json::array();
  for (const auto& row : h.A) A.push_back(rat_json(row));
  base["system"] = {{"type", "lti"}, {"A", A}, {"b", rat_json(h.b)}};
  return base;
}

}  // namespace pbound::testing::lti
