// pbound tune SPEC [--objective decay|gain] [--free mu_max] [--tight [--gap G] [--bracket B] ...] [--json]
// The best certified design: by default the largest local decay rate (Case 2 lti plants over
// beta and every invariant form, optimize/form_tune.h), else the most aggressive gain (chains:
// the smallest certified lambda; skew-symmetric systems: the largest certified beta). Without
// --tight, the recursion's (Assertion 2) or the hemisphere certificate's value, as `certify`
// gives it; with --tight, a bracket [refuted, certified] from tight certificates.
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/design_file.h"
#include "cli/output_files.h"
#include "cli/tight_report.h"
#include "cli/tune_run.h"
#include "exact/rational_convert.h"
#include "json/exact_field.h"
#include "json/exact_json.h"
#include "input/spec.h"

namespace pbound {

namespace {
struct TuneOptions {
  std::string spec_path, output;
  bool json = false;
  std::string free, objective = "decay";
  TuneSettings settings;
  TightCliOptions tight;
};

// The bracket as text, for lambda (chains: smaller is more aggressive) or beta.
void print_tuned(const TuneOutcome& out) {
  const TightTuneResult& r = *out.tight;
  const std::string& gain = out.tuned.gain_name;
  const std::string certificate_gain = readable_decimal(out.certificate_gain, 12, gain == "lambda" ? Rounding::Up : Rounding::Down);
  std::cout << "Tuning " << gain << " on tight certificates (" << r.steps << " gains judged, "
            << fmt::format("{:.1f}", r.seconds) << " s)\n";
  std::cout << "  " << out.certificate_name << ": " << certificate_gain
            << fmt::format("  (local decay rate {:.4g}: slowest eigenvalue of the linearization at 0)", out.other_decay_rate) << "\n";
  if (r.stopped_by_budget)  // what follows is the bracket reached so far
    std::cout << "  stopped at the time budget (--max-seconds): the bracket so far"
              << (r.status == TightStatus::Certified ? "" : ", no gain certified on tight certificates yet (the " + out.certificate_name + " above is certified)")
              << "\n";
  if (r.status != TightStatus::Certified) {
    std::cout << "  status: " << status_name(r.status) << " at " << gain << " = " << readable_decimal(r.gain, 12)
              << (r.stopped_by_budget ? " (raise --max-seconds)\n" : " (each order below says what would decide it)\n");
    for (const auto& t : r.orders) print_tight_order(std::cout, t);
    if (r.refuted) {
      std::cout << "  refuted " << gain << ":   " << readable_decimal(*r.refuted, 12) << "\n";
      print_tight_order(std::cout, *r.refuting);
    }
    return;
  }
  std::cout << "  certified " << gain << ": " << readable_decimal(r.gain, 12, gain == "lambda" ? Rounding::Up : Rounding::Down)
            << " = " << exact_string(r.gain) << (r.at_floor ? "  (the floor lambda = 1 of Theorem 1's construction)" : "")
            << fmt::format("  (local decay rate {:.4g})", out.decay_rate) << "\n";
  for (const auto& t : r.orders) print_tight_order(std::cout, t);
  if (r.refuted) {
    std::cout << "  refuted " << gain << ":   " << readable_decimal(*r.refuted, 12) << "  ("
              << fmt::format("{:.3g}", std::fabs(Rational((r.gain - *r.refuted) / r.gain).get_d()) * 100) << "% more aggressive)\n";
    print_tight_order(std::cout, *r.refuting);
  } else if (!r.at_floor) {
    std::cout << "  no more aggressive " << gain << " was refuted within the budget (bracket open)\n";
  }
}

std::string mu_text(const std::vector<Rational>& mu) {
  std::string s;
  for (std::size_t i = 0; i < mu.size(); ++i) s += (i ? ", " : "") + exact_string(mu[i]);
  return "(" + s + ")";
}

void print_mu_tuned(const TuneOutcome& out) {
  const MuTuneResult& r = *out.mu;
  auto lam = [](const TightTuneResult& t) {
    return t.status == TightStatus::Certified ? readable_decimal(t.gain, 12, Rounding::Up) : std::string("none");
  };
  std::cout << "Tuning mu^max and lambda on " << (out.report.value("method", "tight") == "tight" ? "tight certificates" : "the recursion (Assertion 2)") << ", by " << (out.report.value("objective", "") == "gain" ? "lambda" : "the local decay rate") << " (" << r.candidates << " designs judged)\n";
  std::cout << "  spec's mu^max " << mu_text(r.spec_mu) << ": lambda = " << lam(r.at_spec)
            << fmt::format("  (local decay rate {:.4g})", out.other_decay_rate) << "\n";
  std::cout << "  best mu^max   " << mu_text(r.mu) << ": lambda = " << lam(r.best)
            << fmt::format("  (local decay rate {:.4g})", out.decay_rate) << "\n";
  if (r.best.refuted)
    std::cout << "  refuted at that mu^max: lambda = " << readable_decimal(*r.best.refuted, 12) << "\n";
  for (const auto& t : r.best.orders) print_tight_order(std::cout, t);
}

std::string decay_text(const DecayEnclosure& d) {
  return "[" + readable_decimal(d.lower, 8, Rounding::Down) + ", " + readable_decimal(d.upper, 8, Rounding::Up) + "]";
}

void print_form_tuned(const TuneOutcome& out) {
  const FormTuneResult& r = *out.form;
  std::cout << "Tuning beta and the invariant form by the local decay rate, on "
            << (out.certificate_name == "tight" ? "tight certificates" : "the hemisphere certificate") << " (" << r.designs
            << " designs judged, " << fmt::format("{:.1f}", r.seconds) << " s)\n";
  std::cout << fmt::format("  best decay rate of the family's linearizations: {:.6g}", r.family_optimum)
            << (r.capped ? " (the stable part's rate: the critical part is made at least as fast with the smallest gain)" : "")
            << "\n";
  if (r.stopped_by_budget) std::cout << "  stopped at the time budget (--max-seconds): the bracket so far\n";
  if (r.status != TightStatus::Certified) {
    std::cout << "  status: " << status_name(r.status) << ": no design at that decay rate was certified\n";
    for (const auto& t : r.orders) print_tight_order(std::cout, t);
    return;
  }
  std::cout << "  certified beta: " << readable_decimal(r.beta, 12, Rounding::Down) << " = " << exact_string(r.beta) << "\n";
  std::cout << "  invariant_form: " << mu_text(r.theta) << "\n";
  std::cout << "  local decay rate in " << decay_text(r.decay) << " (exact enclosure: slowest eigenvalue of the linearization at 0)\n";
  for (const auto& t : r.orders) print_tight_order(std::cout, t);
  for (const auto& v : r.verdicts)
    std::cout << "  order " << v.order << ": bound " << readable_decimal(v.value, 8, Rounding::Up) << " <= R = " << exact_string(v.R) << "\n";
  if (r.refuted) {
    std::cout << "  " << (r.refuting ? "refuted" : "not certified") << " at beta = " << readable_decimal(*r.refuted, 12)
              << " (the same linearization)\n";
    if (r.refuting) print_tight_order(std::cout, *r.refuting);
  }
}

void print_tune(const TuneOutcome& out) {
  if (out.form) print_form_tuned(out);
  else if (out.mu) print_mu_tuned(out);
  else if (out.tight) print_tuned(out);
  else if (out.tuned.gain_name == "lambda")
    std::cout << "smallest lambda certified by the recursion (Assertion 2): " << readable_decimal(out.tuned.gain, 12, Rounding::Up) << "\n";
  else if (out.report.contains("decay_optimal"))
    std::cout << "beta with the largest local decay rate, below the hemisphere certificate's largest (Theorem 2): "
              << readable_decimal(out.tuned.gain, 12, Rounding::Down) << "  (certified: every smaller beta is)\n";
  else
    std::cout << "largest beta certified by the hemisphere certificate (Theorem 2): " << readable_decimal(out.tuned.gain, 12, Rounding::Down) << "\n";
}

// The design file: the spec at the tuned gain (and mu^max), certified again there; with
// --tight the tight certificate at the design's gap (not the tuning's decision-only runs), so
// that simulate, report and export, which prove it again with the same options, find the same
// bounds.
void write_tuned_design(const json& spec, const TuneOptions& o, const Tuned& t) {
  if (!t.certified) throw InputError("-o", "the tuning found no certified gain, so no design was written");
  json designed = spec;
  designed.erase("design");
  designed[t.gain_name] = exact_string(t.gain);
  if (!t.mu_max.empty()) designed["mu_max"] = exact_json(t.mu_max);
  if (!t.invariant_form.empty()) {
    designed.erase("metric_scale");
    designed["invariant_form"] = exact_json(t.invariant_form);
  }
  CertifiedLoop c = certified_loop(designed, "", "");
  DesignExtras x;
  x.written_by = o.tight.tight ? (o.free.empty() ? "pbound tune --tight" : "pbound tune --tight --free mu_max") : "pbound tune";
  if (o.tight.tight) {
    x.tight = *o.settings.tight;
    add_tight(c, x.tight);
    c.certificate_note = "computed at the tuned gain";
    x.refuted = t.refuted;
    x.refuting = t.refuting;
  }
  x.mu_max = t.mu_max;
  x.decay_rate = local_decay_rate(c);
  write_design_file(o.output, design_json(designed, c, x, o.output), {o.spec_path});
  if (!o.json) std::cout << "design written to " << o.output << " (" << certificate_line(c) << ")\n";
}
}  // namespace

void register_tune(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<TuneOptions>();
  auto* cmd = app.add_subcommand("tune", "The best certified design: largest local decay rate, or the most aggressive gain (--objective gain)");
  cmd->add_option("spec", o->spec_path, "spec or design file (JSON)")->required();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("-o,--output", o->output, "write a design file: the spec at the tuned gain with its certificate (a spec for every command)");
  cmd->add_option("--bracket", o->settings.bracket, "with --tight, the relative width of [refuted, certified] (default 0.01)");
  cmd->add_option("--free", o->free, "also choose these parameters (mu_max: chains), by the objective");
  cmd->add_option("--candidates", o->settings.candidates, "with --free, the designs judged at most (default 12)");
  cmd->add_option("--objective", o->objective,
                  "decay (default: the largest local decay rate; Case 2 lti plants over beta and every invariant form) or "
                  "gain (the paper's: smallest lambda, largest beta)");
  add_tight_options(cmd, o->tight, false);
  cmd->callback([o, &run]() {
    run = [o]() {
      if (!o->free.empty() && o->free != "mu_max") throw InputError("--free", "unknown parameter '" + o->free + "' (mu_max)");
      o->settings.free_mu_max = !o->free.empty();
      if (o->objective != "decay" && o->objective != "gain")
        throw InputError("--objective", "unknown objective '" + o->objective + "' (decay, gain)");
      o->settings.objective = o->objective == "decay" ? TuneObjective::DecayRate : TuneObjective::Gain;
      o->settings.tight.reset();
      if (o->tight.tight) o->settings.tight = tight_request(o->tight);  // bad options fail before any work
      check_tune_settings(o->settings);
      if (!o->output.empty()) check_output_paths({{o->output, "", "-o"}}, {o->spec_path});
      json spec = load_spec_file(o->spec_path);
      TuneOutcome out = tune_spec(spec, o->settings);
      if (o->json) std::cout << out.report.dump(2) << "\n";
      else print_tune(out);
      if (!o->output.empty()) write_tuned_design(spec, *o, out.tuned);
      return 0;
    };
  });
}

}  // namespace pbound
