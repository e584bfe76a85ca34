#include "input/spec.h"

#include "input/design_spec.h"
#include "input/nearest_name.h"
#include "input/spec_json.h"
#include "input/units.h"
#include "exact/rational_convert.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace pbound {

namespace {
// Reads at most kMaxSpecBytes + 1 bytes, so that a huge file (or /dev/zero) is refused before
// it is parsed: parsing a 45 MB spec took 654 MB.
std::string read_spec_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("spec", "cannot read file '" + echo_input(path) + "'");
  std::string text(kMaxSpecBytes + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputError("spec", "cannot read file '" + echo_input(path) + "'");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxSpecBytes)
    throw InputError("spec", "'" + echo_input(path) + "' is larger than " + std::to_string(kMaxSpecBytes / 1024) +
                                 " KiB, the limit for a spec file");
  return text;
}

}  // namespace

json load_spec_file(const std::string& path) {
  const std::string shown = echo_input(path);
  json j = parse_spec_json(read_spec_text(path), shown);
  if (!j.is_object()) throw InputError("spec", "the top level of '" + shown + "' must be a JSON object");
  return j;
}

const json& require(const json& obj, const std::string& key, const std::string& field) {
  if (!obj.is_object()) throw InputError(field, "must be a JSON object");
  auto it = obj.find(key);
  if (it == obj.end()) throw InputError(field.empty() ? key : field + "." + key, "is missing");
  return *it;
}

std::string system_type(const json& spec) {
  const json& sys = require(spec, "system", "");
  const json& t = require(sys, "type", "system");
  if (!t.is_string()) throw InputError("system.type", "must be a string");
  const std::string type = t.get<std::string>();
  const std::vector<std::string> known = {"integrator_chain", "skew_symmetric", "lti", "ssy_double_integrator",
                                          "oscillator_saturated"};
  if (std::find(known.begin(), known.end(), type) == known.end())
    throw InputError("system.type", "unknown system type '" + echo_input(type) + "'" + did_you_mean(type, known) +
                                        " (integrator_chain, skew_symmetric, lti, ssy_double_integrator, oscillator_saturated)");
  return type;
}

Rational parse_exact(const json& v, const std::string& field) {
  if (v.is_number_integer()) return Rational(Integer(v.dump(), 10));
  if (v.is_number_float())  // only a json built in code has one: load_spec_file keeps the literal
    throw InputError(field, "is a floating-point value without its decimal text; give the number as written (\"" +
                                v.dump() + "\")");
  if (!v.is_string() && !is_number_literal(v))
    throw InputError(field, "must be an exact number (a JSON number or a string such as \"1/12\"), got " +
                                std::string(v.type_name()));
  Rational q;
  try {
    q = parse_rational(v.is_string() ? v.get<std::string>() : number_literal(v));
  } catch (const std::invalid_argument& e) {
    throw InputError(field, e.what());
  }
  // Inputs of this size are typos or attacks; the exact algorithms' cost grows with them.
  if (mpz_sizeinbase(q.get_num_mpz_t(), 2) > kMaxInputBits || mpz_sizeinbase(q.get_den_mpz_t(), 2) > kMaxInputBits)
    throw InputError(field, "is too large: numerator and denominator must stay below 2^" + std::to_string(kMaxInputBits) +
                                " (about 300 digits)");
  return q;
}

std::vector<Rational> parse_exact_list(const json& v, const std::string& field) {
  if (!v.is_array()) throw InputError(field, "must be a list of exact numbers");
  std::vector<Rational> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(parse_exact(v[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

int parse_int(const json& v, const std::string& field, int lo, int hi) {
  const std::string range = "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got ";
  // A literal such as 2.0 or 2e0 is the integer 2, as in JSON Schema's "integer".
  if (is_number_literal(v)) {
    Rational x = parse_exact(v, field);
    if (x.get_den() != 1) throw InputError(field, "must be an integer, got " + echo_input(number_literal(v), 40));
    if (x < lo || x > hi) throw InputError(field, range + echo_input(number_literal(v), 40));
    return static_cast<int>(x.get_num().get_si());
  }
  if (!v.is_number_integer()) throw InputError(field, "must be an integer");
  if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
    throw InputError(field, range + v.dump());
  long long x = v.get<long long>();
  if (x < lo || x > hi) throw InputError(field, range + std::to_string(x));
  return static_cast<int>(x);
}

void reject_unknown_keys(const json& obj, const std::set<std::string>& allowed, const std::string& field) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!allowed.count(it.key()))
      throw InputError(field.empty() ? it.key() : field + "." + it.key(),
                       "unknown field" + did_you_mean(it.key(), {allowed.begin(), allowed.end()}));
}

Saturation parse_saturation(const json& v, const std::string& field) {
  if (!v.is_object()) throw InputError(field, "must be an object with a \"type\"");
  const json& t = require(v, "type", field);
  if (!t.is_string()) throw InputError(field + ".type", "must be a string");
  std::string type = t.get<std::string>();
  if (type == "paper_quartic") {
    reject_unknown_keys(v, {"type"}, field);
    return paper_quartic();
  }
  if (type == "hermite") {
    reject_unknown_keys(v, {"type", "p", "sigma_max", "L", "S", "alpha"}, field);
    int p = parse_int(require(v, "p", field), field + ".p", 0, 30);
    return hermite_saturation(p, parse_exact(require(v, "sigma_max", field), field + ".sigma_max"),
                              parse_exact(require(v, "L", field), field + ".L"),
                              parse_exact(require(v, "S", field), field + ".S"),
                              parse_exact(require(v, "alpha", field), field + ".alpha"), field);
  }
  if (type == "piecewise") {
    reject_unknown_keys(v, {"type", "pieces"}, field);
    const json& pcs = require(v, "pieces", field);
    if (!pcs.is_array() || pcs.empty()) throw InputError(field + ".pieces", "must be a non-empty list");
    std::vector<SaturationPiece> pieces;
    for (std::size_t i = 0; i < pcs.size(); ++i) {
      std::string f = field + ".pieces[" + std::to_string(i) + "]";
      const json& pc = pcs[i];
      if (!pc.is_object()) throw InputError(f, "must be an object {from, to, coefficients}");
      reject_unknown_keys(pc, {"from", "to", "coefficients"}, f);
      SaturationPiece piece;
      piece.from = parse_exact(require(pc, "from", f), f + ".from");
      const json& to = require(pc, "to", f);
      if (to.is_string() && (to.get<std::string>() == "inf" || to.get<std::string>() == "infinity"))
        piece.to = std::nullopt;
      else
        piece.to = parse_exact(to, f + ".to");
      auto coeffs = parse_exact_list(require(pc, "coefficients", f), f + ".coefficients");
      if (coeffs.empty()) throw InputError(f + ".coefficients", "must not be empty");
      if (coeffs.size() > 64) throw InputError(f + ".coefficients", "degree above 63 is not supported");
      piece.poly = QPoly(coeffs);
      pieces.push_back(piece);
    }
    return Saturation(pieces, "piecewise (" + std::to_string(pieces.size()) + " pieces)");
  }
  throw InputError(field + ".type", "unknown saturation type '" + echo_input(type) + "'" +
                                       did_you_mean(type, {"paper_quartic", "piecewise", "hermite"}) +
                                       " (paper_quartic, piecewise, hermite)");
}

std::vector<Rational> parse_bounds(const json& spec, int p) {
  std::vector<Rational> R = parse_exact_list(require(spec, "R", ""), "R");
  if (static_cast<int>(R.size()) != p + 1)
    throw InputError("R", "needs p + 1 = " + std::to_string(p + 1) + " entries (R_0..R_p), got " + std::to_string(R.size()));
  for (std::size_t j = 0; j < R.size(); ++j)
    if (R[j] <= 0) throw InputError("R[" + std::to_string(j) + "]", "must be positive");
  return R;
}

ChainProblem parse_chain_problem(const json& spec) {
  reject_unknown_keys(spec, {"system", "p", "R", "saturation", "mu_max", "lambda", "against_min_R", "name", "comment", "simulation", "units", "design"}, "");
  const json& sys = require(spec, "system", "");
  reject_unknown_keys(sys, {"type", "n"}, "system");
  ChainProblem pr;
  pr.n = parse_int(require(sys, "n", "system"), "system.n", 1, 64);
  parse_units(spec, pr.n);
  parse_design(spec);
  pr.p = parse_int(require(spec, "p", ""), "p", 0, 16);
  pr.R = parse_bounds(spec, pr.p);
  const json& sat = require(spec, "saturation", "");
  if (sat.is_array()) {
    if (static_cast<int>(sat.size()) != pr.n)
      throw InputError("saturation", "a list needs n = " + std::to_string(pr.n) + " entries (sigma_1..sigma_n), got " + std::to_string(sat.size()));
    for (std::size_t i = 0; i < sat.size(); ++i) pr.sigma.push_back(parse_saturation(sat[i], "saturation[" + std::to_string(i) + "]"));
  } else {
    Saturation s = parse_saturation(sat, "saturation");
    pr.sigma.assign(static_cast<std::size_t>(pr.n), s);
  }
  // Membership decides the saturation parameters that mu_max is checked against (here, to name
  // the spec's field in errors; chain_certificate checks again and logs every check). One
  // saturation object shared by all levels is checked once.
  // The cost of deciding each saturation exactly is checked first (a refusal names the field).
  auto decide = [&](const Saturation& s, const std::string& field) {
    check_saturation_cost(s, pr.p, field);
    return check_membership(s, pr.p, field).params;
  };
  std::vector<SaturationParams> params;
  if (sat.is_array()) {
    for (int i = 0; i < pr.n; ++i) params.push_back(decide(pr.sigma[i], "saturation[" + std::to_string(i) + "]"));
  } else {
    params.assign(static_cast<std::size_t>(pr.n), decide(pr.sigma[0], "saturation"));
  }
  if (spec.contains("mu_max")) {
    pr.mu_max = parse_exact_list(spec["mu_max"], "mu_max");
    check_mu_constraints(pr.mu_max, params);
  } else {
    pr.mu_max = default_mu_max(params);
    pr.mu_max_defaulted = true;
  }
  if (spec.contains("lambda")) {
    pr.lambda = parse_exact(spec["lambda"], "lambda");
    if (*pr.lambda < 1) throw InputError("lambda", "must be >= 1 (Theorem 1's construction), got " + exact_string(*pr.lambda));
  }
  if (spec.contains("against_min_R")) {
    if (!spec["against_min_R"].is_boolean()) throw InputError("against_min_R", "must be true or false");
    pr.against_min_R = spec["against_min_R"].get<bool>();
  }
  return pr;
}

}  // namespace pbound
