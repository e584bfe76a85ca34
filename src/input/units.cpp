#include "input/units.h"

namespace pbound {

namespace {
constexpr std::size_t kMaxUnitLength = 24;

std::string unit_text(const json& v, const std::string& field) {
  if (!v.is_string()) throw InputError(field, "must be a string such as \"m/s\"");
  std::string s = v.get<std::string>();
  if (s.empty() || s.size() > kMaxUnitLength)
    throw InputError(field, "must have 1 to " + std::to_string(kMaxUnitLength) + " characters, got " + std::to_string(s.size()));
  for (char ch : s) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    std::string(" ./*^()%_-").find(ch) != std::string::npos;
    if (!ok)
      throw InputError(field, "'" + echo_input(s) + "' has the character '" + echo_input(std::string(1, ch)) +
                                  "': a unit uses letters, digits, space and . / * ^ ( ) % _ - only");
  }
  return s;
}

// "s" -> "s^j"; a compound unit is parenthesized: "(min)" stays itself, "ms/2" -> "(ms/2)^j".
std::string power(const std::string& t, int j) {
  if (j == 1) return t;
  const bool simple = t.find_first_of(" ./*^()") == std::string::npos;
  return (simple ? t : "(" + t + ")") + "^" + std::to_string(j);
}
}  // namespace

std::string Units::state(int i) const {
  if (i < 0 || i >= static_cast<int>(x.size())) return "";
  return "[" + x[i] + "]";
}

std::string Units::signal(int j) const {
  if (u.empty()) return "";
  if (j == 0) return "[" + u + "]";
  if (t.empty()) return "";
  const bool simple = u.find_first_of(" /*") == std::string::npos;
  return "[" + (simple ? u : "(" + u + ")") + "/" + power(t, j) + "]";
}

Units parse_units(const json& spec, int n) {
  Units out;
  if (!spec.contains("units")) return out;
  const json& v = spec["units"];
  if (!v.is_object()) throw InputError("units", "must be an object {\"x\": [...], \"u\": \"...\", \"t\": \"...\"}");
  reject_unknown_keys(v, {"x", "u", "t"}, "units");
  if (v.contains("x")) {
    const json& xs = v["x"];
    if (!xs.is_array() || static_cast<int>(xs.size()) != n)
      throw InputError("units.x", "must be a list of n = " + std::to_string(n) + " units, one per state");
    for (std::size_t i = 0; i < xs.size(); ++i) out.x.push_back(unit_text(xs[i], "units.x[" + std::to_string(i) + "]"));
  }
  if (v.contains("u")) out.u = unit_text(v["u"], "units.u");
  if (v.contains("t")) out.t = unit_text(v["t"], "units.t");
  return out;
}

}  // namespace pbound
