#pragma once
// Reading the exact data of a fact: a rational is a JSON string in the format's grammar
// (proof/format/exact_number.h: "p" or "p/q" in lowest terms); anything else is a Mismatch
// naming `what` (the checker never guesses a value).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exact/rational.h"

namespace pbound::check {

Rational rational_of(const nlohmann::json& v, const std::string& what);
// An integer of the format: a JSON integer in -10^6..10^6 (no float, no string, no larger value
// that a narrowing conversion would wrap).
int integer_of(const nlohmann::json& v, const std::string& what);
// A list of exactly `size` rationals.
std::vector<Rational> rationals_of(const nlohmann::json& v, std::size_t size, const std::string& what);

}  // namespace pbound::check
