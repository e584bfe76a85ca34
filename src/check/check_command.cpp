#include "check/check_command.h"

#include <filesystem>
#include <fstream>

#include "check/checker.h"
#include "check/read_exact.h"
#include "check/tight_cover.h"
#include "exact/feedback_text.h"
#include "exact/input_error.h"
#include "proof/format/proof_log.h"

namespace pbound::check {

namespace {
// A proof log is a regular file below kMaxLogBytes (checked before reading: a folder, a device
// such as /dev/zero or a FIFO is refused, not read until a budget stops it).
constexpr std::uintmax_t kMaxLogBytes = std::uintmax_t(2) << 30;

// A JSON object with a "system" key is a spec: say so, and how a log is written.
bool looks_like_spec(const std::string& path) {
  std::ifstream in(path);
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    return j.is_object() && j.contains("system");
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<Fact> read_log_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, "no such file");
  if (fs::is_directory(st)) throw InputError(path, "is a folder, not a proof log");
  if (!fs::is_regular_file(st)) throw InputError(path, "is not a regular file (a device or a pipe), not a proof log");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "cannot read the proof log");
  if (size > kMaxLogBytes) throw InputError(path, "is " + std::to_string(size >> 20) + " MiB, above the 2048 MiB a proof log may have");
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot read the proof log");
  std::vector<Fact> facts;
  try {
    facts = read_proof_log(in);
  } catch (const std::invalid_argument& e) {
    if (size <= (4u << 20) && looks_like_spec(path))
      throw InputError(path, "is a spec, not a proof log (write one with: pbound certify " + path + " --proof-log LOG.jsonl)");
    throw InputError(path, std::string("not a proof log: ") + e.what());
  }
  if (facts.empty()) throw InputError(path, "not a proof log: it holds no fact");
  return facts;
}

nlohmann::json result_json(const std::string& path, const check::CheckResult& r) {
  nlohmann::json j = {{"file", path}, {"status", r.ok ? "OK" : "FAILED"}, {"facts", r.facts}};
  if (r.ok) j["claims"] = r.claims;
  if (r.failure)
    j["failure"] = {{"index", r.failure->index}, {"id", r.failure->id}, {"rule", r.failure->rule}, {"what", r.failure->what}};
  return j;
}

// The claims are the checker's own JSON: exact strings it wrote itself.
Rational exact(const nlohmann::json& v) { return rational_of(v, "a claim"); }
std::vector<Rational> rationals_of(const nlohmann::json& v) { return check::rationals_of(v, v.size(), "a claim"); }
std::vector<std::vector<Rational>> matrix_of(const nlohmann::json& v) {
  std::vector<std::vector<Rational>> out;
  for (const auto& row : v) out.push_back(rationals_of(row));
  return out;
}

// The controller of an LTI log as the checker confirmed it (claims "feedback"), written out.
std::string feedback_text(const nlohmann::json& fb) {
  if (fb.at("case") == "integrator_chain") return nested_saturation_text(matrix_of(fb.at("k")), rationals_of(fb.at("a")));
  return skew_feedback_text(exact(fb.at("beta")), rationals_of(fb.at("form")), matrix_of(fb.at("M")),
                            rationals_of(fb.at("D")), exact(fb.at("alpha")));
}

// The gain the verdicts are at: exactly when it is short, else marked approximate (no rounding
// direction keeps "k of p hold" true at the rounded gain); --json gives it exactly.
std::string gain_text(const nlohmann::json& c) {
  auto gain = [&](const nlohmann::json& g) {
    const std::string e = g.get<std::string>();
    return e.size() <= 24 ? "= " + echo_input(e) : "~ " + decimal_string(exact(g), 15);
  };
  if (c.contains("lambda")) return "at lambda " + gain(c["lambda"]);
  if (c.contains("beta")) return "at beta " + gain(c["beta"]);
  return "";
}

std::string claims_summary(const nlohmann::json& c) {
  std::string s;
  const std::string gain = gain_text(c);
  if (c.contains("orders")) {  // a tight log: "at lambda = 13/2: order 1 CERTIFIED, sup <= ...; order 2 ..."
    s = gain.empty() || c["orders"].empty() ? gain : gain + ": ";
    bool first = true;
    for (const auto& o : c["orders"]) {
      s += (first ? "" : "; ") + std::string("order ") + std::to_string(o["order"].get<int>()) + " " + o["status"].get<std::string>() +
           ", sup <= " + decimal_string(exact(o["upper"]), 8, Rounding::Up);
      first = false;
    }
    if (c.contains("shard"))
      s += "; shard " + std::to_string(c["shard"].value("k", 0)) + " of " + std::to_string(c["shard"].value("n", 0)) +
           ": these bounds hold on its slab only, give all the shards' logs for the whole domain";
    if (c.contains("reduced_from")) s += "; of the lti system, through its checked reduction";
    return s;
  }
  if (c.contains("lambda_min_upper"))
    s = "lambda_min <= " + decimal_string(exact(c["lambda_min_upper"]), 15, Rounding::Up) + ", ";
  if (c.contains("beta_max_lower"))
    s = "beta_max >= " + decimal_string(exact(c["beta_max_lower"]), 15, Rounding::Down) + ", ";
  int holds = 0;
  for (const auto& v : c["verdicts"]) holds += v["holds"].get<bool>();
  s += std::to_string(holds) + " of " + std::to_string(c["verdicts"].size()) + " orders hold";
  return gain.empty() ? s : s + " " + gain;
}

std::string claims_text(const nlohmann::json& c) {
  const std::string controller = c.contains("feedback") ? "; the controller, checked: " + feedback_text(c["feedback"]) : "";
  return claims_summary(c) + controller;
}

}  // namespace

int run_check_command(const CheckOptions& o, std::ostream& out) {
  if (o.paths.empty()) throw InputError("logs", "give one or more proof logs");
  std::vector<std::vector<Fact>> logs;
  for (const auto& p : o.paths) logs.push_back(read_log_file(p));  // every file readable, or exit 2 before any verdict
  nlohmann::json all = nlohmann::json::array();
  int code = 0;
  for (std::size_t k = 0; k < logs.size(); ++k) {
    check::CheckResult r = check::check_log(logs[k], o.threads);
    if (!r.ok) code = 1;
    if (o.json) {
      all.push_back(result_json(o.paths[k], r));
    } else if (r.ok) {  // the path escaped as below
      out << echo_input(o.paths[k], 4096) << ": OK: " << r.facts << " facts re-derived, verdicts confirmed (" << claims_text(r.claims) << ")\n";
    } else {
      // The path and the log's own text (ids, rules, values in the message) with control
      // characters escaped: a file name or a forged id cannot write a line of its own, an "OK".
      const auto& f = *r.failure;
      out << echo_input(o.paths[k], 4096) << ": FAILED at fact " << f.index << " (" << echo_input(f.id, 200)
          << (f.rule.empty() ? "" : ", rule " + echo_input(f.rule, 200)) << "): " << echo_input(f.what, 4000) << "\n";
    }
  }
  // Any set of logs of which one is a shard: together they must be the shards of one problem,
  // tiling its domain; the bound is their max. Logs that each cover their whole domain are
  // certificates on their own, checked one by one.
  nlohmann::json combined;
  bool a_shard = false;
  for (const auto& l : logs)
    for (const auto& f : l) a_shard = a_shard || ((f.rule == "tight.domain" || f.rule == "tight.skew.domain") && f.data.contains("shard"));
  if (code == 0 && logs.size() > 1 && a_shard) {
    try {
      for (const auto& b : check::combine_tight_shards(logs)) {
        combined.push_back({{"order", b.order}, {"upper", exact_string(b.upper)}, {"lower", exact_string(b.lower)}, {"status", b.status}});
        if (!o.json)
          out << "combined: order " << b.order << ": " << b.status << ", " << decimal_string(b.lower, 10, Rounding::Down)
                    << " <= sup |U^(" << b.order << ")| <= " << decimal_string(b.upper, 10, Rounding::Up) << "\n";
      }
    } catch (const std::exception& m) {  // a Mismatch, or damaged data the combination cannot read
      code = 1;
      combined = {{"error", m.what()}};
      if (!o.json) out << "FAILED: the shards do not combine: " << m.what() << "\n";
    }
  }
  if (o.json) {
    nlohmann::json j = all.size() == 1 ? all[0] : nlohmann::json{{"status", code == 0 ? "OK" : "FAILED"}, {"logs", all}};
    if (!combined.is_null()) j["combined"] = combined;
    out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  }
  return code;
}

}  // namespace pbound::check
