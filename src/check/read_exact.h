#pragma once
// Reading exact values back from proof-log JSON (the forms of proof/emit/json_exact.h). Every
// reader throws check::Mismatch naming the field when the value is missing or malformed, so a
// damaged log fails at the fact that carries the damage.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "check/checker.h"
#include "check/sturm.h"
#include "exact/mpoly.h"

namespace pbound::check {

const nlohmann::json& field(const nlohmann::json& obj, const std::string& key);
Rational rational(const nlohmann::json& obj, const std::string& key);
Rational rational_value(const nlohmann::json& v, const std::string& what);
std::vector<Rational> rationals(const nlohmann::json& obj, const std::string& key);
QPoly poly(const nlohmann::json& obj, const std::string& key);
int integer(const nlohmann::json& obj, const std::string& key);
bool boolean(const nlohmann::json& obj, const std::string& key);
// [lo, hi] with lo <= hi.
void interval(const nlohmann::json& obj, const std::string& key, Rational& lo, Rational& hi);
// An MPoly over Q[beta] in nvars variables from [{exponents, beta_coefficients}].
MPoly mpoly(const nlohmann::json& obj, const std::string& key, int nvars);

// Equality checks that say what differs.
void expect_equal(const Rational& claimed, const Rational& derived, const std::string& what);
void expect_equal(const QPoly& claimed, const QPoly& derived, const std::string& what);
void expect(bool ok, const std::string& what);

}  // namespace pbound::check
