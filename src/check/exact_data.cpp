#include "check/exact_data.h"

#include "check/checker.h"

namespace pbound::check {

Rational rational_of(const nlohmann::json& v, const std::string& what) {
  if (!v.is_string()) throw Mismatch(what + ": not a rational string");
  try {
    return parse_rational(v.get<std::string>());
  } catch (const std::exception&) {
    throw Mismatch(what + ": '" + v.get<std::string>() + "' is not a rational");
  }
}

std::vector<Rational> rationals_of(const nlohmann::json& v, std::size_t size, const std::string& what) {
  if (!v.is_array() || v.size() != size) throw Mismatch(what + ": expected a list of " + std::to_string(size));
  std::vector<Rational> out;
  for (const auto& x : v) out.push_back(rational_of(x, what));
  return out;
}

}  // namespace pbound::check
