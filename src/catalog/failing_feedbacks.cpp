#include "catalog/failing_feedbacks.h"

#include "input/units.h"

namespace pbound {

namespace {
Rational positive(const json& spec, const std::string& key) {
  Rational v = parse_exact(require(spec, key, ""), key);
  if (v <= 0) throw InputError(key, "must be > 0, got " + exact_string(v));
  return v;
}

int order(const json& spec) { return parse_int(require(spec, "p", ""), "p", 1, 8); }

// `count` saturations from one object (shared) or a list of `count` objects, each in S(p).
std::vector<Saturation> saturations(const json& spec, std::size_t count, int p) {
  const json& v = require(spec, "saturation", "");
  std::vector<Saturation> out;
  if (v.is_array()) {
    if (v.size() != count)
      throw InputError("saturation", "must be one object or a list of " + std::to_string(count) + ", got " +
                                         std::to_string(v.size()));
    for (std::size_t i = 0; i < count; ++i) out.push_back(parse_saturation(v[i], "saturation[" + std::to_string(i) + "]"));
  } else {
    out.assign(count, parse_saturation(v, "saturation"));
  }
  for (std::size_t i = 0; i < count; ++i)
    check_membership(out[i], p, v.is_array() ? "saturation[" + std::to_string(i) + "]" : "saturation");
  return out;
}

void check_system(const json& spec, const std::set<std::string>& top) {
  reject_unknown_keys(spec, top, "");
  reject_unknown_keys(require(spec, "system", ""), {"type"}, "system");
  parse_units(spec, 2);
}
}  // namespace

ClosedLoop parse_ssy_double_integrator(const json& spec) {
  check_system(spec, {"system", "p", "a", "b", "c", "d", "saturation", "name", "comment", "simulation", "units"});
  ClosedLoop c;
  c.n = 2;
  c.p = order(spec);
  Rational a = positive(spec, "a"), b = positive(spec, "b"), cc = positive(spec, "c"), d = positive(spec, "d");
  std::vector<Saturation> s = saturations(spec, 2, c.p);
  c.A = {{Rational(0), Rational(1)}, {Rational(0), Rational(0)}};
  c.b = {Rational(0), Rational(1)};
  c.law = SaturationSumLaw{{Rational(-a), Rational(-cc)}, {{Rational(0), b}, {d, d}}, s};
  c.description = "nu(x) = -" + exact_string(a) + " sigma1(" + exact_string(b) + " x2) - " + exact_string(cc) +
                  " sigma2(" + exact_string(d) + " (x1 + x2))  [SSY, paper Remark 1]";
  return c;
}

ClosedLoop parse_oscillator_saturated(const json& spec) {
  check_system(spec, {"system", "p", "omega", "saturation", "name", "comment", "simulation", "units"});
  ClosedLoop c;
  c.n = 2;
  c.p = order(spec);
  Rational omega(1);
  if (spec.contains("omega")) omega = positive(spec, "omega");
  std::vector<Saturation> s = saturations(spec, 1, c.p);
  c.A = {{Rational(0), omega}, {Rational(-omega), Rational(0)}};
  c.b = {Rational(0), Rational(1)};
  c.law = SaturationSumLaw{{Rational(-1)}, {{Rational(0), Rational(1)}}, s};
  c.description = "nu(x) = -sigma(x2) on x1' = " + exact_string(omega) + " x2, x2' = -" + exact_string(omega) +
                  " x1 + u  [paper, Section 2.3]";
  return c;
}

}  // namespace pbound
