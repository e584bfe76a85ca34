#include "input/design_spec.h"

namespace pbound {

namespace {
const json& field_of(const json& obj, const std::string& key, const std::string& path) { return require(obj, key, path); }

std::string string_field(const json& obj, const std::string& key, const std::string& path) {
  const json& v = field_of(obj, key, path);
  if (!v.is_string()) throw InputError(path + "." + key, "must be a string");
  return v.get<std::string>();
}

// The informational floats beside exact values ("upper_float") are accepted and not read.
std::set<std::string> with_floats(std::set<std::string> keys, const std::vector<std::string>& exact) {
  for (const auto& k : exact) keys.insert(k + "_float");
  return keys;
}

DesignOrder parse_order(const json& v, const std::string& path, int p) {
  if (!v.is_object()) throw InputError(path, "must be an object {order, upper, source, status}");
  reject_unknown_keys(v, with_floats({"order", "R", "upper", "lower", "source", "status"}, {"R", "upper", "lower"}), path);
  DesignOrder o;
  o.order = parse_int(field_of(v, "order", path), path + ".order", 0, p);
  o.upper = parse_exact(field_of(v, "upper", path), path + ".upper");
  if (v.contains("lower")) o.lower = parse_exact(v["lower"], path + ".lower");
  o.source = string_field(v, "source", path);
  o.status = string_field(v, "status", path);
  if (o.status != "CERTIFIED" && o.status != "UNDECIDED" && o.status != "VIOLATED")
    throw InputError(path + ".status", "must be CERTIFIED, UNDECIDED or VIOLATED");
  return o;
}
}  // namespace

std::optional<DesignRecord> parse_design(const json& spec) {
  if (!spec.contains("design")) return std::nullopt;
  const json& d = spec["design"];
  const std::string path = "design";
  if (!d.is_object()) throw InputError(path, "must be an object (written by pbound tune -o or certify -o)");
  reject_unknown_keys(d, with_floats({"written_by", "certificate", "lambda", "beta", "orders", "tight", "proof_log", "refuted",
                                      "decay_rate"},
                                     {"lambda", "beta"}),
                      path);
  DesignRecord r;
  if (d.contains("written_by")) r.written_by = string_field(d, "written_by", path);
  r.certificate = string_field(d, "certificate", path);
  if (r.certificate != "recursion" && r.certificate != "hemisphere" && r.certificate != "tight")
    throw InputError("design.certificate", "must be recursion, hemisphere or tight, got '" + echo_input(r.certificate) + "'");
  if (d.contains("lambda") == d.contains("beta")) throw InputError(path, "needs exactly one gain, lambda or beta");
  r.gain_name = d.contains("lambda") ? "lambda" : "beta";
  r.gain = parse_exact(d[r.gain_name], "design." + r.gain_name);
  if (!spec.contains(r.gain_name) || parse_exact(spec[r.gain_name], r.gain_name) != r.gain)
    throw InputError("design." + r.gain_name, "is " + exact_string(r.gain) + " but the spec's " + r.gain_name +
                                                  " is not: the design's certificate is for another gain (restore " +
                                                  r.gain_name + " or remove the design block)");
  int p = spec.contains("p") ? parse_int(spec["p"], "p", 0, 64) : 64;
  if (d.contains("orders")) {
    const json& os = d["orders"];
    if (!os.is_array()) throw InputError("design.orders", "must be a list");
    for (std::size_t i = 0; i < os.size(); ++i) r.orders.push_back(parse_order(os[i], "design.orders[" + std::to_string(i) + "]", p));
  }
  if (d.contains("tight")) {
    const json& t = d["tight"];
    if (!t.is_object()) throw InputError("design.tight", "must be an object {gap, max_boxes}");
    reject_unknown_keys(t, {"gap", "max_boxes"}, "design.tight");
    if (t.contains("gap")) {
      Rational g = parse_exact(t["gap"], "design.tight.gap");
      if (!(g > 0 && g < 1)) throw InputError("design.tight.gap", "must be in (0, 1)");
      r.gap = g.get_d();
    }
    if (t.contains("max_boxes")) {
      if (!t["max_boxes"].is_number_integer() || t["max_boxes"].get<long long>() <= 0)
        throw InputError("design.tight.max_boxes", "must be a positive integer");
      r.max_boxes = static_cast<long>(t["max_boxes"].get<long long>());
    }
  }
  if (d.contains("proof_log")) {
    const json& l = d["proof_log"];
    if (!l.is_object()) throw InputError("design.proof_log", "must be an object {path, sha256}");
    reject_unknown_keys(l, {"path", "sha256"}, "design.proof_log");
    r.proof_log_path = string_field(l, "path", "design.proof_log");
    r.proof_log_sha256 = string_field(l, "sha256", "design.proof_log");
    if (r.proof_log_path.empty()) throw InputError("design.proof_log.path", "must not be empty");
    if (r.proof_log_sha256.size() != 64 || r.proof_log_sha256.find_first_not_of("0123456789abcdef") != std::string::npos)
      throw InputError("design.proof_log.sha256", "must be 64 lowercase hexadecimal digits");
  }
  if (d.contains("refuted") && !d["refuted"].is_null()) {
    const json& f = d["refuted"];
    if (!f.is_object()) throw InputError("design.refuted", "must be an object {" + r.gain_name + ", order, lower} or null");
    reject_unknown_keys(f, with_floats({r.gain_name, "order", "lower"}, {r.gain_name, "lower"}), "design.refuted");
    parse_exact(field_of(f, r.gain_name, "design.refuted"), "design.refuted." + r.gain_name);
    parse_int(field_of(f, "order", "design.refuted"), "design.refuted.order", 0, p);
    parse_exact(field_of(f, "lower", "design.refuted"), "design.refuted.lower");
  }
  if (d.contains("decay_rate")) parse_exact(d["decay_rate"], "design.decay_rate");  // informational
  return r;
}

}  // namespace pbound
