#pragma once
// Reading the exact data of a fact: rationals are JSON strings "p/q"; anything else is a
// Mismatch naming `what` (the checker never guesses a value).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exact/rational.h"

namespace pbound::check {

Rational rational_of(const nlohmann::json& v, const std::string& what);
// A list of exactly `size` rationals.
std::vector<Rational> rationals_of(const nlohmann::json& v, std::size_t size, const std::string& what);

}  // namespace pbound::check
