// pbound check PROOF.jsonl... [--json]: re-derive every fact of proof logs with the independent
// checker (src/check/). Exit 0: every log OK; 1: a fact fails; 2: a file is unreadable or malformed.
#include <fstream>
#include <iostream>
#include <memory>

#include "check/checker.h"
#include "cli/commands.h"
#include "exact/input_error.h"
#include "proof/format/proof_log.h"

namespace pbound {

namespace {
struct CheckOptions {
  std::vector<std::string> paths;
  bool json = false;
};

std::vector<Fact> read_log_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot read the proof log");
  try {
    return read_proof_log(in);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, std::string("not a proof log: ") + e.what());
  }
}

nlohmann::json result_json(const std::string& path, const check::CheckResult& r) {
  nlohmann::json j = {{"file", path}, {"status", r.ok ? "OK" : "FAILED"}, {"facts", r.facts}};
  if (r.ok) j["claims"] = r.claims;
  if (r.failure)
    j["failure"] = {{"index", r.failure->index}, {"id", r.failure->id}, {"rule", r.failure->rule}, {"what", r.failure->what}};
  return j;
}

std::string claims_text(const nlohmann::json& c) {
  std::string s;
  if (c.contains("lambda_min_upper"))
    s = "lambda_min <= " + c["lambda_min_upper"].get<std::string>() + ", ";
  if (c.contains("beta_max_lower")) s = "beta_max >= " + c["beta_max_lower"].get<std::string>() + ", ";
  int holds = 0, total = 0;
  for (const auto& v : c["verdicts"]) {
    ++total;
    holds += v["holds"].get<bool>();
  }
  return s + std::to_string(holds) + " of " + std::to_string(total) + " orders hold";
}

int run_check(const CheckOptions& o) {
  std::vector<std::vector<Fact>> logs;
  for (const auto& p : o.paths) logs.push_back(read_log_file(p));  // every file readable, or exit 2 before any verdict
  nlohmann::json all = nlohmann::json::array();
  int code = 0;
  for (std::size_t k = 0; k < logs.size(); ++k) {
    check::CheckResult r = check::check_log(logs[k]);
    if (!r.ok) code = 1;
    if (o.json) {
      all.push_back(result_json(o.paths[k], r));
    } else if (r.ok) {
      std::cout << o.paths[k] << ": OK: " << r.facts << " facts re-derived, verdicts confirmed (" << claims_text(r.claims) << ")\n";
    } else {
      const auto& f = *r.failure;
      std::cout << o.paths[k] << ": FAILED at fact " << f.index << " (" << f.id << (f.rule.empty() ? "" : ", rule " + f.rule)
                << "): " << f.what << "\n";
    }
  }
  if (o.json) std::cout << (all.size() == 1 ? all[0] : nlohmann::json{{"status", code == 0 ? "OK" : "FAILED"}, {"logs", all}}).dump(2) << "\n";
  return code;
}
}  // namespace

void register_check(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand("check", "Re-derive every fact of proof logs with the independent checker");
  cmd->add_option("logs", o->paths, "proof logs (JSON lines) written by certify --proof-log")->required();
  cmd->add_flag("--json", o->json, "print the result as JSON");
  cmd->callback([&run, o] { run = [o] { return run_check(*o); }; });
}

}  // namespace pbound
