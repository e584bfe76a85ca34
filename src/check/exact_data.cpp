#include "check/exact_data.h"

#include "check/checker.h"
#include "proof/format/exact_number.h"

namespace pbound::check {

Rational rational_of(const nlohmann::json& v, const std::string& what) {
  if (!v.is_string()) throw Mismatch(what + ": not an exact number (a string \"p\" or \"p/q\")");
  try {
    return read_exact_number(v.get_ref<const std::string&>());
  } catch (const std::invalid_argument& e) {
    throw Mismatch(what + ": " + e.what());
  }
}

int integer_of(const nlohmann::json& v, const std::string& what) {
  if (!v.is_number_integer()) throw Mismatch(what + " is not an integer");
  const bool in_range = v.is_number_unsigned() ? v.get<unsigned long long>() <= 1000000ull
                                                : v.get<long long>() >= -1000000 && v.get<long long>() <= 1000000;
  if (!in_range) throw Mismatch(what + " is out of range");
  return static_cast<int>(v.get<long long>());
}

std::vector<Rational> rationals_of(const nlohmann::json& v, std::size_t size, const std::string& what) {
  if (!v.is_array() || v.size() != size) throw Mismatch(what + ": expected a list of " + std::to_string(size));
  std::vector<Rational> out;
  for (const auto& x : v) out.push_back(rational_of(x, what));
  return out;
}

}  // namespace pbound::check
