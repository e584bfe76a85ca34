#include "cli/export_c.h"

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>

#include "cli/design_file.h"
#include "cli/simulation_text.h"
#include "exact/input_error.h"
#include "numeric/tape.h"
#include "optimize/measure_run.h"
#include "input/spec_json.h"
#include "exact/rational_convert.h"

namespace pbound {

std::string spec_hash(const nlohmann::json& spec) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : with_literals_as_strings(spec).dump()) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

std::string c_identifier_from_path(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string(), out;
  for (char ch : stem) out += std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' ? ch : '_';
  while (!out.empty() && out[0] == '_') out.erase(0, 1);
  if (out.empty()) return "controller";
  if (std::isdigit(static_cast<unsigned char>(out[0]))) out = "c_" + out;
  return out.substr(0, 63);
}

void check_c_identifier(const std::string& name) {
  bool ok = !name.empty() && name.size() <= 63 && std::isalpha(static_cast<unsigned char>(name[0]));
  for (char ch : name) ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
  if (!ok)
    throw InputError("--name", "'" + echo_input(name) + "' is not a C identifier (a letter, then letters, digits or _; at most 63)");
}

namespace {
std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

// %.17g reads back as the same double; ".0" keeps an integral value a floating literal.
std::string double_literal(double d) {
  std::string s = fmt::format("{:.17g}", d);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// C source for one recorded tape, in the header's scalar type.
class CWriter {
 public:
  CWriter(const Tape& tape, const std::string& name, bool single) : tape_(tape), name_(name), single_(single) {}

  const char* type() const { return single_ ? "float" : "double"; }

  // The nearest double (%.17g reads back as that double) or float (%.9g), as a C literal.
  std::string literal(const Rational& q) const {
    double d = nearest_double(q);
    if (single_) d = static_cast<float>(d);
    std::string s = single_ ? fmt::format("{:.9g}", d) : double_literal(d);
    if (single_ && s.find_first_of(".eEn") == std::string::npos) s += ".0";
    if (single_) s += "f";
    return d < 0 ? "(" + s + ")" : s;
  }

  std::string operand(int id) const {
    const Tape::Node& n = tape_.nodes()[id];
    switch (n.op) {
      case Tape::Op::Constant: return literal(n.value);
      case Tape::Op::Input: return fmt::format("x[{}]", n.index);
      case Tape::Op::Coefficient: return fmt::format("{}_sat{}_c[p{}][{}]", name_, n.index, n.a, n.power);
      default: return fmt::format("t{}", id);
    }
  }

  // One statement per operation, operands first.
  std::string statements() const {
    std::string s;
    const std::string fn = single_ ? "f" : "";
    for (int id : tape_.live_nodes()) {
      const Tape::Node& n = tape_.nodes()[id];
      const std::string a = n.a >= 0 ? operand(n.a) : "", b = n.b >= 0 ? operand(n.b) : "";
      std::string e;
      switch (n.op) {
        case Tape::Op::Constant:
        case Tape::Op::Input:
        case Tape::Op::Coefficient: continue;
        case Tape::Op::Add: e = a + " + " + b; break;
        case Tape::Op::Sub: e = a + " - " + b; break;
        case Tape::Op::Mul: e = a + " * " + b; break;
        case Tape::Op::Div: e = a + " / " + b; break;
        case Tape::Op::Neg: e = "-" + a; break;
        case Tape::Op::PowNeg:
          if (n.value == Rational(1, 2)) e = literal(1) + " / sqrt" + fn + "(" + a + ")";
          else if (n.value == 1) e = literal(1) + " / " + a;
          else if (n.value == Rational(3, 2)) e = literal(1) + " / (" + a + " * sqrt" + fn + "(" + a + "))";
          else e = "pow" + fn + "(" + a + ", " + literal(Rational(-n.value)) + ")";
          break;
        case Tape::Op::Piece:
          s += fmt::format("  const int p{} = {}_sat{}_piece({});\n", id, name_, n.index, a);
          continue;
      }
      s += fmt::format("  const {} t{} = {};\n", type(), id, e);
    }
    return s;
  }

  // The piece selector and coefficient table of every saturation the tape uses.
  std::string saturation_tables() const {
    std::string s;
    const auto& sats = tape_.saturations();
    for (std::size_t k = 0; k < sats.size(); ++k) {
      const TapeSaturation& sat = sats[k];
      s += fmt::format("/* saturation {}: {} pieces on the real line (r < 0 by oddness), coefficients of r^0..r^{} */\n", k,
                       sat.pieces.size(), sat.degree);
      s += fmt::format("static const {} {}_sat{}_c[{}][{}] = {{\n", type(), name_, k, sat.pieces.size(), sat.degree + 1);
      for (const auto& pc : sat.pieces) {
        s += "  {";
        for (int i = 0; i <= sat.degree; ++i)
          s += (i ? ", " : "") + literal(i < static_cast<int>(pc.coefficients.size()) ? pc.coefficients[i] : Rational(0));
        s += "},\n";
      }
      s += "};\n";
      // The engine's rule: the leftmost piece whose upper end is >= r; at a breakpoint both
      // pieces agree to order p. A NaN argument takes the piece holding 0 (a NaN result).
      s += fmt::format("static inline int {}_sat{}_piece({} r) {{\n  if (r != r) return {};\n", name_, k, type(),
                       sat.piece_holding_zero());
      for (std::size_t i = 0; i + 1 < sat.pieces.size(); ++i)
        s += fmt::format("  if (r <= {}) return {};\n", literal(sat.pieces[i].hi), i);
      s += fmt::format("  return {};\n}}\n\n", sat.pieces.size() - 1);
    }
    return s;
  }

 private:
  const Tape& tape_;
  std::string name_;
  bool single_;
};

std::string holds_word(const OrderBound& o) {
  if (o.status == TightStatus::Violated) return "VIOLATED (a witness exceeds R_j)";
  return o.holds ? "yes" : "not proven";
}

std::string summary(const CertifiedLoop& c, const nlohmann::json& spec, const CExportOptions& o) {
  std::string s = "/* Controller generated by pbound export --lang c --name " + o.name + (o.derivatives ? " --derivatives" : "") +
                  (o.type == "float" ? " --type float" : "") + ".\n *\n";
  if (spec.contains("name") && spec["name"].is_string()) s += " * spec:        " + spec["name"].get<std::string>() + "\n";
  s += " * spec hash:   " + spec_hash(spec) + "\n";
  s += " * system:      " + c.system_type + ", n = " + std::to_string(c.loop.n) + (c.lti ? " (the plant's own states)" : "") +
       ", p = " + std::to_string(c.loop.p) + "\n";
  s += " * " + certificate_line(c) + "\n";
  if (c.chain) {
    s += " * lambda:      " + c.gain_value + (c.chain->problem.lambda ? " (given)" : " (rational upper approximation of lambda_min)") + "\n";
    if (!c.chain->lambda_min.is_one)
      s += " * lambda_min:  ~ " + readable_decimal(c.chain->lambda_min.upper, 15, Rounding::Up) + " (the recursion's smallest)\n";
  } else {
    s += " * beta:        " + c.gain_value + (c.skew->problem.beta ? " (given)" : " (rational lower approximation of beta_max)") + "\n";
    s += " * beta_max:    ~ " + readable_decimal(c.skew->beta_max.lower, 15, Rounding::Down) + " (the hemisphere certificate's largest)\n";
  }
  s += " * feedback:    " + c.loop.description + "\n *\n";
  s += " * order  signal   R_j (spec)      certified bound on sup_t |U^(j)(t)|  source        holds\n";
  for (std::size_t j = 0; j < c.orders.size(); ++j)
    s += fmt::format(" * {:>5}  {:<7}  {:<14}  {:<36} {:<13} {}\n", j, signal_name(static_cast<int>(j)), exact_string(c.R[j]),
                     decimal_up(c.orders[j].upper, 12), c.orders[j].source, holds_word(c.orders[j]));
  if (!c.all_hold())
    s += " *\n * WARNING: at this gain the certificate does not prove every bound R_j (see the table);\n"
         " * export a certified gain (pbound tune -o DESIGN, then export DESIGN), or try --tight.\n";
  if (!o.units.x.empty() || !o.units.u.empty()) {
    std::string xs;
    for (std::size_t i = 0; i < o.units.x.size(); ++i) xs += (i ? ", " : "") + o.units.x[i];
    s += " *\n * units:       " + (xs.empty() ? std::string() : "x = (" + xs + ")") +
         (o.units.u.empty() ? "" : (xs.empty() ? "u in " : ", u in ") + o.units.u) + (o.units.t.empty() ? "" : ", t in " + o.units.t) +
         "; R_j and the bounds are in the units of U^(j)\n";
  }
  const std::string T = o.type;
  s += " *\n * u = " + o.name + "_feedback(x): x[0.." + std::to_string(c.loop.n - 1) + "] in the spec's coordinates" +
       (c.lti ? " (the plant's states;\n * the feedback reads them through the exact reduction, nu(x) = nu_c(M x))" : "") + ".\n";
  if (o.derivatives)
    s += " * " + o.name + "_derivatives(x, d): d[j] = U^(j), j = 0.." + std::to_string(c.loop.p) +
         ", the j-th time derivative of u along the closed\n * loop at the state x (for logging on the board).\n";
  s += " * Generated from the engine's jets (numeric/tape.h): the constants are the " + T +
       "s nearest to the exact\n * coefficients; the arithmetic is IEEE " + T + ", so the values match the exact law to about " +
       (T == "float" ? "1e-6" : "1e-15") + "\n * relative (more where terms cancel), not exactly: the certified bounds are for the exact law.\n */\n";
  return s;
}

std::string macros(const CertifiedLoop& c, const std::string& M, const CWriter& w) {
  std::string s = fmt::format("#define {}_N {}\n#define {}_P {}\n", M, c.loop.n, M, c.loop.p);
  s += fmt::format("#define {}_{} {} /* {} */\n", M, upper(c.gain_name), w.literal(c.gain), c.gain_value);
  for (std::size_t j = 0; j < c.R.size(); ++j) s += fmt::format("#define {}_R{} {}\n", M, j, w.literal(c.R[j]));
  for (std::size_t j = 0; j < c.orders.size(); ++j)  // rounded up: still a bound
    s += fmt::format("#define {}_BOUND{} {} /* {} */\n", M, j, double_literal(rounded_double(c.orders[j].upper, Rounding::Up)),
                     holds_word(c.orders[j]));
  s += fmt::format("#define {}_CERTIFICATE \"{}\"\n#define {}_CERTIFIED {}\n\n", M, c.certificate, M, c.all_hold() ? 1 : 0);
  return s;
}
}  // namespace

std::string controller_header_c(const CertifiedLoop& c, const nlohmann::json& spec, const CExportOptions& o) {
  if (!c.certified())
    throw InputError("system.type", "'" + c.system_type + "' has no certificate; export writes certified feedbacks only");
  check_c_identifier(o.name);
  if (o.type != "double" && o.type != "float") throw InputError("--type", "must be double or float, got '" + echo_input(o.type) + "'");
  const bool single = o.type == "float";
  const std::string M = upper(o.name);
  Tape u = record_derivatives(c.loop, 0);
  CWriter wu(u, o.name, single);
  std::string h = summary(c, spec, o);
  h += "#ifndef " + M + "_H\n#define " + M + "_H\n\n#include <math.h>\n\n" + macros(c, M, wu) + wu.saturation_tables();
  h += fmt::format("static inline {0} {1}_feedback(const {0} x[{2}_N]) {{\n", wu.type(), o.name, M) + wu.statements() +
       "  return " + wu.operand(u.outputs.at(0)) + ";\n}\n";
  if (o.derivatives) {
    Tape d = record_derivatives(c.loop, c.loop.p);
    if (d.saturations().size() != u.saturations().size()) throw std::logic_error("export: the two tapes use different saturations");
    CWriter wd(d, o.name, single);
    h += fmt::format("\nstatic inline void {1}_derivatives(const {0} x[{2}_N], {0} d[{2}_P + 1]) {{\n", wd.type(), o.name, M) +
         wd.statements();
    for (std::size_t j = 0; j < d.outputs.size(); ++j) h += fmt::format("  d[{}] = {};\n", j, wd.operand(d.outputs[j]));
    h += "}\n";
  }
  return h + "\n#endif /* " + M + "_H */\n";
}

}  // namespace pbound
