#pragma once
// Reading the exact data of a fact: the checker's one reader of exact numbers. A rational is a
// JSON string "p" or "p/q" in lowest terms (the grammar is in exact_data.cpp and
// docs/proof-format.md); anything else is a Mismatch naming `what` (the checker never guesses a
// value).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exact/rational.h"

namespace pbound::check {

constexpr std::size_t kMaxExactNumberChars = 1 << 20;
Rational rational_of(const nlohmann::json& v, const std::string& what);
// A list of exactly `size` rationals.
std::vector<Rational> rationals_of(const nlohmann::json& v, std::size_t size, const std::string& what);

}  // namespace pbound::check
