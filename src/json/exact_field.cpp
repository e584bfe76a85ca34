#include "json/exact_field.h"
#include "exact/rational_convert.h"

#include <cmath>

namespace pbound {

using nlohmann::json;

namespace {
// A JSON number, or null where the double is not finite (JSON has no infinity).
json float_json(const Rational& q, Rounding dir) {
  const double d = rounded_double(q, dir);
  return std::isfinite(d) ? json(d) : json(nullptr);
}
}  // namespace

void put_exact(json& object, const std::string& key, const Rational& value, Rounding dir) {
  object[key] = exact_string(value);
  object[key + kFloatSuffix] = float_json(value, dir);
}

void put_exact(json& object, const std::string& key, const std::vector<Rational>& values, Rounding dir) {
  json exact = json::array(), floats = json::array();
  for (const Rational& v : values) {
    exact.push_back(exact_string(v));
    floats.push_back(float_json(v, dir));
  }
  object[key] = exact;
  object[key + kFloatSuffix] = floats;
}

void put_exact(json& object, const std::string& key, const RationalMatrix& values, Rounding dir) {
  json exact = json::array(), floats = json::array();
  for (const auto& row : values) {
    json tmp;
    put_exact(tmp, "row", row, dir);
    exact.push_back(tmp["row"]);
    floats.push_back(tmp[std::string("row") + kFloatSuffix]);
  }
  object[key] = exact;
  object[key + kFloatSuffix] = floats;
}

void put_exact(json& object, const std::string& key, const QInterval& interval) {
  object[key] = json::array({exact_string(interval.lo), exact_string(interval.hi)});
  object[key + kFloatSuffix] = json::array({float_json(interval.lo, Rounding::Down), float_json(interval.hi, Rounding::Up)});
}

}  // namespace pbound
