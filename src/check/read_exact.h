#pragma once
// Reading exact values back from proof-log JSON (the forms of proof/emit/json_exact.h). Every
// reader throws check::Mismatch naming the field when the value is missing or malformed, so a
// damaged log fails at the fact that carries the damage (the checker never guesses a value).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "check/checker.h"
#include "check/sturm.h"
#include "exact/mpoly.h"

namespace pbound::check {

// A rational is a JSON string in the format's grammar (proof/format/exact_number.h: "p" or
// "p/q" in lowest terms); anything else is a Mismatch naming `what`.
Rational rational_of(const nlohmann::json& v, const std::string& what);
// An integer of the format: a JSON integer in -10^6..10^6 (no float, no string, no larger value
// that a narrowing conversion would wrap).
int integer_of(const nlohmann::json& v, const std::string& what);
// A list of exactly `size` rationals.
std::vector<Rational> rationals_of(const nlohmann::json& v, std::size_t size, const std::string& what);
// The field `key` of obj: a list of `rows` lists of `cols` rationals each.
std::vector<std::vector<Rational>> matrix(const nlohmann::json& obj, const std::string& key, std::size_t rows, std::size_t cols);

// The same, read from the field `key` of an object.
const nlohmann::json& field(const nlohmann::json& obj, const std::string& key);
Rational rational(const nlohmann::json& obj, const std::string& key);
std::vector<Rational> rationals(const nlohmann::json& obj, const std::string& key);
QPoly poly(const nlohmann::json& obj, const std::string& key);
int integer(const nlohmann::json& obj, const std::string& key);
// integer(obj, key) in lo..hi.
int integer_in(const nlohmann::json& obj, const std::string& key, int lo, int hi);
bool boolean(const nlohmann::json& obj, const std::string& key);
// obj is an object whose keys are all among `keys` (a structured value carries only the keys
// its rule reads; each reader requires its own). Mismatch naming `what` otherwise.
void expect_keys(const nlohmann::json& obj, std::initializer_list<const char*> keys, const std::string& what);
// [lo, hi] with lo <= hi.
void interval(const nlohmann::json& obj, const std::string& key, Rational& lo, Rational& hi);
// An MPoly over Q[beta] in nvars variables from [{exponents, beta_coefficients}].
MPoly mpoly(const nlohmann::json& obj, const std::string& key, int nvars);

// Equality checks that say what differs.
void expect_equal(const Rational& claimed, const Rational& derived, const std::string& what);
void expect_equal(const QPoly& claimed, const QPoly& derived, const std::string& what);
void expect(bool ok, const std::string& what);

}  // namespace pbound::check
