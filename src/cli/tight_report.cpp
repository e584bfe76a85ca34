#include "cli/tight_report.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <fmt/format.h>
#include <iostream>

#include "cli/chain_report.h"
#include "cli/skew_report.h"
#include "exact/rational_convert.h"
#include "input/spec.h"
#include "cli/output_files.h"
#include "cli/run_budget.h"
#include "json/exact_field.h"
#include "exact/input_error.h"
#include "optimize/shard.h"
#include "proof/emit/tight_facts.h"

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
  const double gap = p.upper > 0 ? 100 * (p.upper - p.lower) / p.upper : 0.0;  // undefined with an infinite upper end
  std::cerr << fmt::format("tight: {}: {} boxes, upper {:.8g}, lower {:.8g}, gap {}, {:.0f} s\n", what, p.boxes, p.upper, p.lower,
                           std::isfinite(gap) ? fmt::format("{:.3g}%", gap) : std::string("-"), p.seconds);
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
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + readable_decimal(v[i], 8);
  return "(" + s + ")";
}

// The exact value in decimals: a rational to 10 digits; an algebraic number (skew systems with
// q > 1) as a rational enclosure rounded outward.
std::string value_text(const ExactValue& v) {
  if (v.is_rational()) return readable_decimal(v.rational(), 10);
  QInterval e = v.enclosure(64);
  return "in [" + readable_decimal(e.lo, 12, Rounding::Down) + ", " + readable_decimal(e.hi, 12, Rounding::Up) + "]";
}
}  // namespace

nlohmann::json tight_order_json(const TightOrder& t) {
  nlohmann::json j;
  const Rational upper = combined_upper(t);
  j["order"] = t.order;
  j["status"] = status_name(combined_status(t));
  j["search_status"] = t.searched ? nlohmann::json(status_name(t.status)) : nlohmann::json(nullptr);
  put_exact(j, "upper", upper, Rounding::Up);
  put_exact(j, "lower", t.bnb.lower, Rounding::Down);
  if (t.searched) put_exact(j, "search_upper", t.bnb.upper, Rounding::Up);
  if (t.exact) {
    nlohmann::json e = {{"source", t.exact->source}, {"holds", t.exact->holds}};
    put_exact(e, "upper", t.exact->upper, Rounding::Up);
    j["exact_certificate"] = e;
  }
  if (combined_status(t) == TightStatus::Undecided) j["undecided"] = undecided_advice(t);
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
  j["gap"] = relative_gap(upper, t.bnb.lower);
  j["boxes"] = t.bnb.boxes;
  j["seconds"] = t.seconds;
  j["gap_reached"] = t.bnb.gap_reached;
  j["budget_hit"] = t.bnb.budget_hit;
  j["time_limit_hit"] = t.bnb.time_hit;
  return j;
}

void print_tight_order(std::ostream& out, const TightOrder& t) {
  const TightStatus verdict = combined_status(t);
  const Rational upper = combined_upper(t);
  if (!t.searched) {
    out << fmt::format("  U^({}): {:<10} max |U^({})| <= {}  (R_{} = {}, by the {} certificate; no search needed for the verdict, {:.2f} s)\n",
                       t.order, status_name(verdict), t.order, readable_decimal(upper, 8, Rounding::Up), t.order,
                       readable_decimal(t.R, 8), t.exact->source, t.seconds);
    return;
  }
  out << fmt::format("  U^({}): {:<10} max |U^({})| in [{}, {}]  (R_{} = {}, gap {:.3g}, {} boxes, {:.2f} s{})\n", t.order,
                     status_name(verdict), t.order, readable_decimal(t.bnb.lower, 8, Rounding::Down),
                     readable_decimal(upper, 8, Rounding::Up), t.order, readable_decimal(t.R, 8),
                     relative_gap(upper, t.bnb.lower), t.bnb.boxes, t.seconds,
                     t.bnb.budget_hit ? ", box budget reached" : t.bnb.time_hit ? ", time limit reached" : "");
  if (t.exact && t.status != TightStatus::Certified && t.exact->holds)
    out << "          the " << t.exact->source << " certificate proves max |U^(" << t.order << ")| <= "
        << readable_decimal(t.exact->upper, 10, Rounding::Up) << " <= R_" << t.order
        << "; the search alone ends " << status_name(t.status) << " with upper " << readable_decimal(t.bnb.upper, 8, Rounding::Up) << "\n";
  else if (t.exact && upper == t.exact->upper && t.exact->upper < t.bnb.upper)
    out << "          upper bound from the " << t.exact->source << " certificate (the search's own: "
        << readable_decimal(t.bnb.upper, 8, Rounding::Up) << ")\n";
  if (t.witness_state.empty())
    out << "          witness at infinity, hemisphere point (w, tau) = " << exact_list(t.witness_point)
        << ": U^(" << t.order << ") tends to " << value_text(t.bnb.witness_value) << " along that direction\n";
  else
    out << "          witness x = " << exact_list(t.witness_state) << ", exact U^(" << t.order
        << (t.bnb.witness_value.is_rational() ? ") = " : ") ") << value_text(t.bnb.witness_value) << "\n";
  if (verdict == TightStatus::Undecided) out << "          " << undecided_advice(t) << "\n";
}

std::string undecided_advice(const TightOrder& t) {
  const Rational upper = combined_upper(t);
  const double R = t.R.get_d(), u = upper.get_d(), l = t.bnb.lower.get_d();
  std::string s = fmt::format("UNDECIDED: {} <= max |U^({})| <= {} straddles R_{} = {}: the proven bound must fall by {:.3g}% to decide.",
                              readable_decimal(t.bnb.lower, 8, Rounding::Down), t.order, readable_decimal(upper, 8, Rounding::Up),
                              t.order, readable_decimal(t.R, 8), 100 * (u - R) / u);
  if (t.upper_at_gap) {  // the refinement towards the verdict ran: its measured progress
    const double before = t.upper_at_gap->get_d();
    const long boxes = t.bnb.boxes - t.boxes_at_gap;
    if (!(before > u) || boxes <= 0)
      s += fmt::format(" The refinement's {} boxes did not lower it ({}): more boxes do not help at this rate.", boxes,
                       readable_decimal(*t.upper_at_gap, 8, Rounding::Up));
    else
      s += fmt::format(" Measured: the refinement's {} boxes lowered it from {:.8g} to {:.8g}; at that rate (a linear "
                       "extrapolation) R_{} needs about {:.2g} more boxes{}.",
                       boxes, before, u, t.order, (u - R) / (before - u) * boxes,
                       t.bnb.time_hit ? " (--time-limit stopped it)" : t.bnb.budget_hit ? " (--max-boxes stopped it)" : "");
  } else if (t.bnb.time_hit) {
    s += fmt::format(" The time limit stopped the search after {} boxes (--time-limit).", t.bnb.boxes);
  } else if (t.bnb.budget_hit) {
    s += fmt::format(" The box budget stopped the search after {} boxes (--max-boxes).", t.bnb.boxes);
  }
  const double margin = (R - l) / R;
  if (margin < 1e-6)
    s += fmt::format(" The witnessed value is within {:.2g} (relative) of R_{}: if the sup equals R_{}, no budget proves it; a "
                     "slightly less aggressive gain (or a larger R_{}) does.",
                     margin, t.order, t.order, t.order);
  return s;
}

nlohmann::json chain_tight_json(const ChainCertificate& cert, const std::vector<TightOrder>& orders, const TightRequest& req,
                                nlohmann::json base, const std::string& note) {
  nlohmann::json& j = base;
  for (const auto& t : orders) {
    nlohmann::json& b = j["bounds"][t.order - 1];
    nlohmann::json tj = tight_order_json(t);
    for (auto& [k, v] : tj.items()) b[k] = v;
  }
  j["tight"] = {{"status", status_name(overall(orders))},
                {"gap_target", req.bnb.gap},
                {"domain", req.shard ? shard_text(*req.shard) : "ChainBox (docs/where-the-sup-lives.md)"}};
  put_exact(j["tight"], "lambda", cert.lambda_used);
  if (!note.empty()) j["tight"]["note"] = note;
  return base;
}

void print_chain_tight(const ChainCertificate& cert, const std::vector<TightOrder>& orders, const TightRequest& req,
                       bool as_json, nlohmann::json base, const std::string& note) {
  if (as_json) {
    std::cout << chain_tight_json(cert, orders, req, std::move(base), note).dump(2) << "\n";
    return;
  }
  TightStatus all = overall(orders);
  std::cout << fmt::format("Tight bounds (interval branch-and-bound over the ChainBox{}), lambda = {}:\n",
                           req.shard ? ", " + shard_text(*req.shard) : "", readable_decimal(cert.lambda_used, 12));
  for (const auto& t : orders) print_tight_order(std::cout, t);
  std::cout << "  status: " << status_name(all) << "\n";
  const Rational s = Rational(1) / cert.lambda_used;
  std::cout << "  (the recursion's bounds P_j(1/lambda):";
  for (int j = 1; j <= cert.problem.p; ++j) std::cout << " " << readable_decimal(cert.bounds.P[j - 1](s), 8, Rounding::Up);
  std::cout << ")\n";
  if (!note.empty()) std::cout << "  " << note << "\n";
}

nlohmann::json skew_tight_json(const SkewCertificate& cert, const std::vector<TightOrder>& orders, const TightRequest& req,
                               nlohmann::json base, const std::string& note) {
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
  j["tight"] = {{"status", status_name(overall(orders))},
                {"gap_target", req.bnb.gap},
                {"amplitude", amplitude},
                {"domain", req.shard ? shard_text(*req.shard) : "closed hemisphere (docs/tight-bounds.md)"}};
  put_exact(j["tight"], "beta", cert.beta_used);
  if (!note.empty()) j["tight"]["note"] = note;
  return base;
}

void print_skew_tight(const SkewCertificate& cert, const std::vector<TightOrder>& orders, const TightRequest& req,
                      bool as_json, nlohmann::json base, const std::string& note) {
  if (as_json) {
    std::cout << skew_tight_json(cert, orders, req, std::move(base), note).dump(2) << "\n";
    return;
  }
  TightStatus all = overall(orders);
  std::cout << fmt::format("Tight bounds (interval branch-and-bound over the closed hemisphere{}), beta = {}:\n",
                           req.shard ? ", " + shard_text(*req.shard) : "", readable_decimal(cert.beta_used, 12));
  for (const auto& t : orders) print_tight_order(std::cout, t);
  std::cout << "  status: " << status_name(all) << "\n";
  if (!note.empty()) std::cout << "  " << note << "\n";
}

void require_rational_hemisphere(const SkewCertificate& cert) {
  if (cert.field.q != 1)  // docs/tight-bounds.md, "Limits": not wired through the lti path yet
    throw InputError("--proof-log", "tight proof logs of lti specs reduced to a skew system need 2 alpha - 1 to be an integer (here q = " +
                                        std::to_string(cert.field.q) + ")");
}

}  // namespace pbound
