#include "spec/spec.h"

#include "spec/design_spec.h"
#include "spec/units.h"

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

// Rejects a key given twice in one object (nlohmann::json would keep the last one silently:
// a second "system" turned a chain spec into a skew spec). Keeps the keys of every open object.
class DuplicateKeyCheck {
 public:
  bool operator()(json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: open_.push_back({true, child_path(), {}}); break;
      case json::parse_event_t::array_start: open_.push_back({false, child_path(), {}}); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end: open_.pop_back(); break;
      case json::parse_event_t::key: {
        last_key_ = parsed.get<std::string>();
        Frame& top = open_.back();
        if (!top.keys.insert(last_key_).second)
          throw InputError(top.path.empty() ? "spec" : top.path,
                           "duplicate key \"" + echo_input(last_key_) + "\" (a key may appear only once in an object)");
        break;
      }
      case json::parse_event_t::value: break;
    }
    return true;
  }

 private:
  struct Frame {
    bool is_object;
    std::string path;  // as in error messages: "saturation.pieces[]"
    std::set<std::string> keys;
  };
  std::string child_path() const {
    if (open_.empty()) return "";
    const Frame& top = open_.back();
    if (!top.is_object) return top.path + "[]";
    return top.path.empty() ? last_key_ : top.path + "." + last_key_;
  }
  std::vector<Frame> open_;
  std::string last_key_;
};
}  // namespace

json load_spec_file(const std::string& path) {
  std::string text = read_spec_text(path);
  const std::string shown = echo_input(path);
  try {
    DuplicateKeyCheck dup;
    json j = json::parse(text, [&dup](int, json::parse_event_t e, json& parsed) { return dup(e, parsed); });
    if (!j.is_object()) throw InputError("spec", "the top level of '" + shown + "' must be a JSON object");
    return j;
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    throw InputError("spec", "malformed JSON in '" + shown + "': " + echo_input(what.substr(what.find(']') + 2), 200));
  } catch (const json::exception& e) {  // e.g. a number literal that overflows a double
    std::string what = e.what();
    throw InputError("spec", "unreadable JSON in '" + shown + "': " + echo_input(what.substr(what.find(']') + 2), 200) +
                                 " (write exact numbers as strings)");
  }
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
  return t.get<std::string>();
}

Rational parse_exact(const json& v, const std::string& field) {
  if (v.is_number_integer()) return Rational(Integer(v.dump(), 10));
  if (v.is_number_float())
    throw InputError(field, "write the number as a string (\"" + v.dump() + "\") so that it stays exact");
  if (!v.is_string()) throw InputError(field, "must be an exact number given as a string, got " + std::string(v.type_name()));
  Rational q;
  try {
    q = parse_rational(v.get<std::string>());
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
  if (!v.is_number_integer()) throw InputError(field, "must be an integer");
  if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
    throw InputError(field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v.dump());
  long long x = v.get<long long>();
  if (x < lo || x > hi)
    throw InputError(field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(x));
  return static_cast<int>(x);
}

void reject_unknown_keys(const json& obj, const std::set<std::string>& allowed, const std::string& field) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!allowed.count(it.key()))
      throw InputError(field.empty() ? it.key() : field + "." + it.key(), "unknown field");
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
  throw InputError(field + ".type", "unknown saturation type '" + echo_input(type) + "' (paper_quartic, piecewise, hermite)");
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
