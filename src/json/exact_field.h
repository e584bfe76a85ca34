#pragma once
// The naming rule of every --json output (docs/output-format.md): an exact value is written
// under its key as a string "p/q" (exact_string: "13/2", "-3", never a rounded decimal) and,
// beside it under key + "_float", as a JSON number:
//   "lambda": "13/2", "lambda_float": 6.5
// The float is the double nearest to the value, or, for a bound, the double on the bound's safe
// side (Rounding::Up for an upper bound, Down for a lower bound), so that it is a valid bound
// too. A value beyond the doubles' range has the float null. Lists, matrices and intervals
// follow the rule entry by entry ("R": ["2", "20"], "R_float": [2, 20]; an interval is [lo, hi]
// with lo rounded down and hi up).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exact/enclosure.h"
#include "exact/linear_algebra.h"

namespace pbound {

inline const char* const kFloatSuffix = "_float";

void put_exact(nlohmann::json& object, const std::string& key, const Rational& value, Rounding dir = Rounding::Nearest);
void put_exact(nlohmann::json& object, const std::string& key, const std::vector<Rational>& values,
               Rounding dir = Rounding::Nearest);
void put_exact(nlohmann::json& object, const std::string& key, const RationalMatrix& values, Rounding dir = Rounding::Nearest);
void put_exact(nlohmann::json& object, const std::string& key, const QInterval& interval);

}  // namespace pbound
