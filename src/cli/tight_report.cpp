#include "cli/tight_report.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <fmt/format.h>
#include <iostream>

#include "cli/chain_report.h"
#include "cli/skew_report.h"
#include "spec/spec.h"
#include "cli/output_files.h"
#include "cli/run_budget.h"
#include "exact/exact_field.h"
#include "exact/input_error.h"
#include "optimize/shard.h"
#include "proof/build/tight_facts.h"

namespace pbound {

void add_tight_options(CLI::App* cmd, TightCliOptions& o, bool with_shard) {
  CLI::Option* tight =
      cmd->add_flag("--tight", o.tight, "tight bounds by interval branch-and-bound (proven upper, witnessed lower)");
  cmd->add_option("--gap", o.gap, "relative gap target between proven upper and witnessed lower (default 0.01)")
      ->needs(tight);
  cmd->add_option("--max-boxes", o.max_boxes, "boxes evaluated per order at most (default 4e6)")->needs(tight);
  o.time_limit_option =
      cmd->add_option("--time-limit", o.time_limit, "seconds per order at most (verdict then machine-dependent)")
          ->needs(tight);
  cmd->add_option("--threads", o.threads, "worker threads (default: all cores; the verdict does not depend on it)")
      ->needs(tight);
  if (with_shard)
    cmd->add_option("--shard", o.shard, "K/N: certify the K-th of N disjoint slabs of the domain")->needs(tight);
  cmd->add_flag("--quiet", o.quiet, "no progress lines on stderr")->needs(tight);
}

namespace {
// Long searches stop this much before the process's time limit, to write what they found.
std::optional<std::chrono::steady_clock::time_point> search_deadline() {
  const auto end = run_deadline();
  if (!end) return std::nullopt;
  const auto left = *end - std::chrono::steady_clock::now();
  const auto reserve = std::max<std::chrono::steady_clock::duration>(std::chrono::seconds(1), left / 10);
  return *end - reserve;
}

void print_progress(const std::string& what, const BnbProgress& p) {
  std::cerr << fmt::format("tight: {}: {} boxes, upper {:.8g}, lower {:.8g}, gap {:.3g}%, {:.0f} s\n", what, p.boxes, p.upper,
                           p.lower, p.upper > 0 ? 100 * (p.upper - p.lower) / p.upper : 0.0, p.seconds);
}
}  // namespace

TightRequest tight_request(const TightCliOptions& o) {
  if (!(o.gap > 0 && o.gap < 1)) throw InputError("--gap", "must be in (0, 1), got " + fmt::format("{}", o.gap));
  if (o.max_boxes <= 0) throw InputError("--max-boxes", "must be positive, got " + std::to_string(o.max_boxes));
  const bool timed = o.time_limit_option && o.time_limit_option->count() > 0;
  if (timed && !(o.time_limit > 0 && std::isfinite(o.time_limit)))
    throw InputError("--time-limit", "must be a positive finite number of seconds");
  if (o.threads < 0 || o.threads > 256) throw InputError("--threads", "must be in [0, 256] (0: all cores)");
  TightRequest r;
  r.bnb.gap = o.gap;
  r.bnb.max_boxes = o.max_boxes;
  r.bnb.time_limit = timed ? o.time_limit : 0;
  r.bnb.threads = o.threads;
  r.bnb.deadline = search_deadline();
  if (!o.quiet) r.progress = print_progress;
  if (!o.shard.empty()) r.shard = parse_shard(o.shard);
  return r;
}

void write_proof_log(const std::string& path, const ProofLog& log) {
  write_files_atomically({{path, log.jsonl(), "--proof-log"}, {markdown_path_for(path), log.markdown(), "--proof-log"}});
}

namespace {

std::string exact_list(const std::vector<Rational>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + decimal_string(v[i], 8);
  return "(" + s + ")";
}

// The exact value in decimals: a rational to 10 digits; an algebraic number (skew systems with
// q > 1) as a rational enclosure rounded outward.
std::string value_text(const ExactValue& v) {
  if (v.is_rational()) return decimal_string(v.rational(), 10);
  QInterval e = v.enclosure(64);
  return "in [" + decimal_string(e.lo, 12, Rounding::Down) + ", " + decimal_string(e.hi, 12, Rounding::Up) + "]";
}
}  // namespace

nlohmann::json tight_order_json(const TightOrder& t) {
  nlohmann::json j;
  j["order"] = t.order;
  j["status"] = status_name(t.status);
  put_exact(j, "upper", t.bnb.upper, Rounding::Up);
  put_exact(j, "lower", t.bnb.lower, Rounding::Down);
  put_exact(j, "witness", t.witness_state);
  if (t.witness_state.empty()) j["witness_at_infinity"] = true;
  if (!t.witness_point.empty()) put_exact(j, "witness_hemisphere", t.witness_point);
  if (!t.bnb.witness_value.is_rational()) {  // q > 1: U^(j) at the witness is Q(tau), tau algebraic
    const ExactValue& v = t.bnb.witness_value;
    put_exact(j, "witness_value_enclosure", v.enclosure(64));
    nlohmann::json tau = {{"root_of", v.root().poly.to_string("t")}};
    put_exact(tau, "isolating_interval", QInterval{v.root().lo, v.root().hi});
    j["witness_tau"] = tau;
  }
  j["gap"] = relative_gap(t.bnb.upper, t.bnb.lower);
  j["boxes"] = t.bnb.boxes;
  j["seconds"] = t.bnb.seconds;
  j["gap_reached"] = t.bnb.gap_reached;
  j["budget_hit"] = t.bnb.budget_hit;
  j["time_limit_hit"] = t.bnb.time_hit;
  return j;
}

void print_tight_order(std::ostream& out, const TightOrder& t) {
  out << fmt::format("  U^({}): {:<10} max |U^({})| in [{}, {}]  (R_{} = {}, gap {:.3g}, {} boxes, {:.2f} s{})\n", t.order,
                     status_name(t.status), t.order, decimal_string(t.bnb.lower, 8, Rounding::Down),
                     decimal_string(t.bnb.upper, 8, Rounding::Up), t.order, decimal_string(t.R, 8),
                     relative_gap(t.bnb.upper, t.bnb.lower), t.bnb.boxes, t.bnb.seconds,
                     t.bnb.budget_hit ? ", box budget reached" : t.bnb.time_hit ? ", time limit reached" : "");
  if (t.witness_state.empty())
    out << "          witness at infinity, hemisphere point (w, tau) = " << exact_list(t.witness_point)
        << ": U^(" << t.order << ") tends to " << value_text(t.bnb.witness_value) << " along that direction\n";
  else
    out << "          witness x = " << exact_list(t.witness_state) << ", exact U^(" << t.order
        << (t.bnb.witness_value.is_rational() ? ") = " : ") ") << value_text(t.bnb.witness_value) << "\n";
}

void print_chain_tight(const ChainCertificate& cert, const std::vector<TightOrder>& orders, const TightRequest& req,
                       const TightCliOptions& o, bool as_json, nlohmann::json base, const std::string& note) {
  TightStatus all = overall(orders);
  if (as_json) {
    nlohmann::json& j = base;
    for (const auto& t : orders) {
      nlohmann::json& b = j["bounds"][t.order - 1];
      nlohmann::json tj = tight_order_json(t);
      for (auto& [k, v] : tj.items()) b[k] = v;
    }
    j["tight"] = {{"status", status_name(all)},
                  {"gap_target", o.gap},
                  {"domain", req.shard ? shard_text(*req.shard) : "ChainBox (docs/where-the-sup-lives.md)"}};
    put_exact(j["tight"], "lambda", cert.lambda_used);
    if (!note.empty()) j["tight"]["note"] = note;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << fmt::format("Tight bounds (interval branch-and-bound over the ChainBox{}), lambda = {}:\n",
                           req.shard ? ", " + shard_text(*req.shard) : "", decimal_string(cert.lambda_used, 12));
  for (const auto& t : orders) print_tight_order(std::cout, t);
  std::cout << "  status: " << status_name(all) << "\n";
  const Rational s = Rational(1) / cert.lambda_used;
  std::cout << "  (the recursion's bounds P_j(1/lambda):";
  for (int j = 1; j <= cert.problem.p; ++j) std::cout << " " << decimal_string(cert.bounds.P[j - 1](s), 8, Rounding::Up);
  std::cout << ")\n";
  if (!note.empty()) std::cout << "  " << note << "\n";
}

int run_chain_tight_certify(const ChainCertificate& cert, const TightCliOptions& o, bool as_json, const std::string& proof_log) {
  TightRequest req = tight_request(o);
  req.bnb.keep_cover = !proof_log.empty();
  std::vector<TightOrder> orders = tight_chain_orders(cert, cert.feedback, req);
  if (!proof_log.empty()) write_proof_log(proof_log, tight_chain_log(cert, cert.feedback, req, orders));
  print_chain_tight(cert, orders, req, o, as_json, chain_report_json(cert), "");
  return 0;
}

void print_skew_tight(const SkewCertificate& cert, const std::vector<TightOrder>& orders, const TightRequest& req,
                      const TightCliOptions& o, bool as_json, nlohmann::json base, const std::string& note) {
  TightStatus all = overall(orders);
  if (as_json) {
    nlohmann::json& j = base;
    nlohmann::json amplitude;
    for (const auto& t : orders) {
      if (t.order == 0) {
        amplitude = tight_order_json(t);
        continue;
      }
      nlohmann::json& b = j["bounds"][t.order - 1];
      nlohmann::json tj = tight_order_json(t);
      for (auto& [k, v] : tj.items()) b[k] = v;
    }
    j["tight"] = {{"status", status_name(all)},
                  {"gap_target", o.gap},
                  {"amplitude", amplitude},
                  {"domain", req.shard ? shard_text(*req.shard) : "closed hemisphere (docs/tight-bounds.md)"}};
    put_exact(j["tight"], "beta", cert.beta_used);
    if (!note.empty()) j["tight"]["note"] = note;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << fmt::format("Tight bounds (interval branch-and-bound over the closed hemisphere{}), beta = {}:\n",
                           req.shard ? ", " + shard_text(*req.shard) : "", decimal_string(cert.beta_used, 12));
  for (const auto& t : orders) print_tight_order(std::cout, t);
  std::cout << "  status: " << status_name(all) << "\n";
  if (!note.empty()) std::cout << "  " << note << "\n";
}

void require_rational_hemisphere(const SkewCertificate& cert) {
  if (cert.field.q != 1)  // docs/tight-bounds.md, "Limits": not wired through the lti path yet
    throw InputError("--proof-log", "tight proof logs of lti specs reduced to a skew system need 2 alpha - 1 to be an integer (here q = " +
                                        std::to_string(cert.field.q) + ")");
}

int run_skew_tight_certify(const nlohmann::json& spec, const std::string& beta, const TightCliOptions& o, bool as_json,
                           const std::string& proof_log) {
  SkewProblem pr = parse_skew_problem(spec);
  if (!beta.empty()) {
    pr.beta = parse_exact(nlohmann::json(beta), "--beta");
    if (*pr.beta <= 0) throw InputError("--beta", "must be > 0, got " + beta);
  }
  TightRequest req = tight_request(o);
  req.bnb.keep_cover = !proof_log.empty();
  SkewCertificate cert = skew_certificate(pr);
  std::vector<TightOrder> orders = tight_skew_orders(cert, cert.beta_used, req);
  if (!proof_log.empty()) write_proof_log(proof_log, tight_skew_log(cert, cert.beta_used, req, orders));
  print_skew_tight(cert, orders, req, o, as_json, skew_report_json(cert), "");
  return 0;
}

}  // namespace pbound
