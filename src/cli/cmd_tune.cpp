// pbound tune SPEC [--tight [--gap G] [--bracket B] [--max-boxes N] [--time-limit S]] [--json]
// Chains: the smallest certified lambda; skew-symmetric systems: the largest certified beta.
// Without --tight, the recursion's (Assertion 2) or the hemisphere certificate's value, as
// `certify` gives it; with --tight, a bracket [refuted, certified] from tight certificates.
#include <algorithm>
#include <cmath>
#include <functional>
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "certify/skew_certificate.h"
#include "exact/exact_field.h"
#include "cli/commands.h"
#include "cli/design_file.h"
#include "cli/output_files.h"
#include "exact/exact_json.h"
#include "cli/tight_report.h"
#include "optimize/decay_rate.h"
#include "optimize/lti_tight.h"
#include "optimize/tight_mu_tune.h"
#include "spec/spec.h"

namespace pbound {

namespace {
struct TuneOptions {
  std::string spec_path, output;
  bool json = false;
  double bracket = 0.01;
  std::string free;
  int candidates = 12;
  TightCliOptions tight;
};

nlohmann::json refuted_json(const TightTuneResult& r, const std::string& gain) {
  if (!r.refuted) return nullptr;
  nlohmann::json j = tight_order_json(*r.refuting);
  put_exact(j, gain, *r.refuted);
  return j;
}

// The side on which a gain's float stays certified: lambda above lambda_min, beta below beta_max.
Rounding safe_side(const std::string& gain) { return gain == "lambda" ? Rounding::Up : Rounding::Down; }

// The bracket as text and JSON, for lambda (chains: smaller is more aggressive) or beta.
int print_tuned(const TightTuneResult& r, const TuneOptions& o, const std::string& gain, const std::string& certificate_gain,
                const std::string& certificate_name, const std::function<double(const Rational&)>& decay_at,
                const Rational& certificate_value) {
  if (o.json) {
    nlohmann::json j = {{"status", status_name(r.status)},
                        {"method", "tight"},
                        {"at_floor", r.at_floor},
                        {"bracket", o.bracket},
                        {"bracket_reached", r.bracket_reached},
                        {"stopped_by_budget", r.stopped_by_budget},
                        {"refuted", refuted_json(r, gain)},
                        {"steps", r.steps},
                        {"seconds", r.seconds},
                        {"decay_rate", decay_at(r.gain)},
                        {certificate_name + "_decay_rate", decay_at(certificate_value)}};
    put_exact(j, gain, r.gain, safe_side(gain));
    put_exact(j, certificate_name, certificate_value, safe_side(gain));
    j["orders"] = nlohmann::json::array();
    for (const auto& t : r.orders) j["orders"].push_back(tight_order_json(t));
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "Tuning " << gain << " on tight certificates (" << r.steps << " gains judged, "
            << fmt::format("{:.1f}", r.seconds) << " s)\n";
  std::cout << "  " << certificate_name << ": " << certificate_gain
            << fmt::format("  (local decay rate {:.4g}: slowest eigenvalue of the linearization at 0)", decay_at(certificate_value)) << "\n";
  if (r.stopped_by_budget)  // what follows is the bracket reached so far
    std::cout << "  stopped at the time budget (--max-seconds): the bracket so far"
              << (r.status == TightStatus::Certified ? "" : ", no gain certified on tight certificates yet (the " + certificate_name + " above is certified)")
              << "\n";
  if (r.status != TightStatus::Certified) {
    std::cout << "  status: " << status_name(r.status) << " at " << gain << " = " << decimal_string(r.gain, 12)
              << (r.stopped_by_budget ? " (raise --max-seconds)\n" : " (each order below says what would decide it)\n");
    for (const auto& t : r.orders) print_tight_order(std::cout, t);
    if (r.refuted) {
      std::cout << "  refuted " << gain << ":   " << decimal_string(*r.refuted, 12) << "\n";
      print_tight_order(std::cout, *r.refuting);
    }
    return 0;
  }
  std::cout << "  certified " << gain << ": " << decimal_string(r.gain, 12, gain == "lambda" ? Rounding::Up : Rounding::Down)
            << " = " << exact_string(r.gain) << (r.at_floor ? "  (the floor lambda = 1 of Theorem 1's construction)" : "")
            << fmt::format("  (local decay rate {:.4g})", decay_at(r.gain)) << "\n";
  for (const auto& t : r.orders) print_tight_order(std::cout, t);
  if (r.refuted) {
    std::cout << "  refuted " << gain << ":   " << decimal_string(*r.refuted, 12) << "  ("
              << fmt::format("{:.3g}", std::fabs(Rational((r.gain - *r.refuted) / r.gain).get_d()) * 100) << "% more aggressive)\n";
    print_tight_order(std::cout, *r.refuting);
  } else if (!r.at_floor) {
    std::cout << "  no more aggressive " << gain << " was refuted within the budget (bracket open)\n";
  }
  return 0;
}

std::string mu_text(const std::vector<Rational>& mu) {
  std::string s;
  for (std::size_t i = 0; i < mu.size(); ++i) s += (i ? ", " : "") + exact_string(mu[i]);
  return "(" + s + ")";
}

int print_mu_tuned(const MuTuneResult& r, const TuneOptions& o, const std::function<double(const std::vector<Rational>&, const Rational&)>& decay_at) {
  auto lam = [](const TightTuneResult& t) {
    return t.status == TightStatus::Certified ? decimal_string(t.gain, 12, Rounding::Up) : std::string("none");
  };
  if (o.json) {
    // A lambda is shown only where it is certified (null otherwise, as its float).
    auto put_lambda = [](nlohmann::json& j, const std::string& key, const TightTuneResult& t) {
      if (t.status == TightStatus::Certified) {
        put_exact(j, key, t.gain, Rounding::Up);
      } else {
        j[key] = nullptr;
        j[key + kFloatSuffix] = nullptr;
      }
    };
    nlohmann::json j = {{"status", status_name(r.best.status)},
                        {"candidates", r.candidates},
                        {"refuted", refuted_json(r.best, "lambda")},
                        {"decay_rate", decay_at(r.mu, r.best.gain)},
                        {"spec_decay_rate", decay_at(r.spec_mu, r.at_spec.gain)}};
    put_lambda(j, "lambda", r.best);
    put_lambda(j, "spec_lambda", r.at_spec);
    put_exact(j, "mu_max", r.mu);
    put_exact(j, "spec_mu_max", r.spec_mu);
    j["orders"] = nlohmann::json::array();
    for (const auto& t : r.best.orders) j["orders"].push_back(tight_order_json(t));
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "Tuning mu^max and lambda on tight certificates (" << r.candidates << " designs judged)\n";
  std::cout << "  spec's mu^max " << mu_text(r.spec_mu) << ": lambda = " << lam(r.at_spec)
            << fmt::format("  (local decay rate {:.4g})", decay_at(r.spec_mu, r.at_spec.gain)) << "\n";
  std::cout << "  best mu^max   " << mu_text(r.mu) << ": lambda = " << lam(r.best)
            << fmt::format("  (local decay rate {:.4g})", decay_at(r.mu, r.best.gain)) << "\n";
  if (r.best.refuted)
    std::cout << "  refuted at that mu^max: lambda = " << decimal_string(*r.best.refuted, 12) << "\n";
  for (const auto& t : r.best.orders) print_tight_order(std::cout, t);
  return 0;
}

// What was tuned, for the design file (-o).
struct Tuned {
  bool certified = false;
  std::string gain_name;  // "lambda" (chains) or "beta" (skew systems)
  Rational gain;
  std::vector<Rational> mu_max;  // --free mu_max
  std::optional<Rational> refuted;
  std::optional<TightOrder> refuting;
  void take(const TightTuneResult& r) {
    certified = r.status == TightStatus::Certified;
    gain = r.gain;
    refuted = r.refuted;
    refuting = r.refuting;
  }
};

// An LTI spec's reduction (docs/lti.md), when the problem came from one: tuned witnesses are
// mapped to original states, and the decay rate is capped by the stable factor's (a cascade).
struct Reduced {
  const LtiReduction* reduction = nullptr;
  double cap(double rate) const { return reduction ? std::min(rate, polynomial_decay_rate(reduction->stable)) : rate; }
  TightTuneResult lift(TightTuneResult r) const {
    if (reduction) lift_witnesses(*reduction, r);
    return r;
  }
  MuTuneResult lift(MuTuneResult r) const {
    if (reduction) {
      lift_witnesses(*reduction, r.best);
      lift_witnesses(*reduction, r.at_spec);
    }
    return r;
  }
};

int tune_chain(ChainProblem pr, const TuneOptions& o, const Reduced& red, Tuned& out) {
  pr.lambda.reset();  // tuning chooses lambda
  ChainCertificate cert = chain_certificate(pr);
  const std::string recursion = decimal_string(cert.lambda_min.upper, 12, Rounding::Up);
  out.gain_name = "lambda";
  if (!o.tight.tight) {
    out.certified = true;
    out.gain = cert.lambda_min.upper;
    if (o.json) {
      nlohmann::json j = {{"status", "CERTIFIED"}, {"method", "recursion"}};
      put_exact(j, "lambda", cert.lambda_min.upper, Rounding::Up);
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "smallest lambda certified by the recursion (Assertion 2): " << recursion << "\n";
    }
    return 0;
  }
  TightRequest req = tight_request(o.tight);
  auto decay_mu = [&](const std::vector<Rational>& mu, const Rational& lambda) {
    return red.cap(chain_decay_rate(chain_feedback(pr.sigma, cert.constants.sigma, mu, pr.R[0], lambda)));
  };
  if (o.free == "mu_max") {
    MuTuneResult r = red.lift(tune_mu_tight(pr, req, o.bracket, o.candidates));
    out.take(r.best);
    out.mu_max = r.mu;
    return print_mu_tuned(r, o, decay_mu);
  }
  auto decay = [&](const Rational& lambda) { return decay_mu(pr.mu_max, lambda); };
  TightTuneResult r = red.lift(tune_chain_tight(cert, req, o.bracket));
  out.take(r);
  return print_tuned(r, o, "lambda", recursion, "recursion_lambda", decay, cert.lambda_min.upper);
}

int tune_skew(SkewProblem pr, const TuneOptions& o, const Reduced& red, Tuned& out) {
  if (!o.free.empty()) throw InputError("--free", "mu_max applies to integrator_chain systems");
  pr.beta.reset();
  SkewCertificate cert = skew_certificate(pr);
  out.gain_name = "beta";
  std::string beta = decimal_string(cert.beta_max.lower, 12, Rounding::Down);
  auto decay = [&](const Rational& b) { return red.cap(skew_decay_rate(pr, b)); };
  if (o.tight.tight) {
    TightTuneResult r = red.lift(tune_skew_tight(cert, tight_request(o.tight), o.bracket));
    out.take(r);
    return print_tuned(r, o, "beta", beta, "hemisphere_beta", decay, cert.beta_max.lower);
  }
  out.certified = true;
  out.gain = cert.beta_max.lower;
  if (o.json) {
    nlohmann::json j = {{"status", "CERTIFIED"}, {"method", "hemisphere"}};
    put_exact(j, "beta", cert.beta_max.lower, Rounding::Down);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "largest beta certified by the hemisphere certificate (Theorem 2): " << beta << "\n";
  }
  return 0;
}
// An lti spec tunes its reduced system: the gain and the bounds are the original system's
// (docs/lti.md), the witnesses are mapped back to original states.
int tune_lti(const json& spec, const TuneOptions& o, Tuned& out) {
  LtiProblem pr = parse_lti_problem(spec);
  const Reduced red{&pr.reduction};
  return pr.chain ? tune_chain(*pr.chain, o, red, out) : tune_skew(*pr.skew, o, red, out);
}

int tune(const json& spec, const TuneOptions& o, Tuned& out) {
  std::string type = system_type(spec);
  if (type == "integrator_chain") return tune_chain(parse_chain_problem(spec), o, {}, out);
  if (type == "skew_symmetric") return tune_skew(parse_skew_problem(spec), o, {}, out);
  if (type == "lti") return tune_lti(spec, o, out);
  throw InputError("system.type", "'" + type + "' has no certificate to tune (integrator_chain, skew_symmetric, lti)");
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
  CertifiedLoop c = certified_loop(designed, "", "");
  DesignExtras x;
  x.written_by = o.tight.tight ? (o.free.empty() ? "pbound tune --tight" : "pbound tune --tight --free mu_max") : "pbound tune";
  if (o.tight.tight) {
    x.tight = tight_request(o.tight);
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
  auto* cmd = app.add_subcommand("tune", "The most aggressive certified gain (smallest lambda, largest beta)");
  cmd->add_option("spec", o->spec_path, "spec or design file (JSON)")->required();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("-o,--output", o->output, "write a design file: the spec at the tuned gain with its certificate (a spec for every command)");
  cmd->add_option("--bracket", o->bracket, "with --tight, the relative width of [refuted, certified] (default 0.01)");
  cmd->add_option("--free", o->free, "also choose these parameters (mu_max), with --tight");
  cmd->add_option("--candidates", o->candidates, "with --free, the designs judged at most (default 12)");
  add_tight_options(cmd, o->tight, false);
  cmd->callback([o, &run]() {
    run = [o]() {
      if (!(o->bracket > 0 && o->bracket < 1)) throw InputError("--bracket", fmt::format("must be in (0, 1), got {}", o->bracket));
      if (!o->free.empty()) {
        if (o->free != "mu_max") throw InputError("--free", "unknown parameter '" + o->free + "' (mu_max)");
        if (!o->tight.tight) throw InputError("--free", "needs --tight (each design is judged by tight certificates)");
      }
      if (o->candidates < 1 || o->candidates > 1000) throw InputError("--candidates", "must be in [1, 1000]");
      if (o->tight.tight) (void)tight_request(o->tight);  // bad options fail before any work
      if (!o->output.empty()) check_output_paths({{o->output, "", "-o"}}, {o->spec_path});
      json spec = load_spec_file(o->spec_path);
      Tuned tuned;
      int code = tune(spec, *o, tuned);
      if (code == 0 && !o->output.empty()) write_tuned_design(spec, *o, tuned);
      return code;
    };
  });
}

}  // namespace pbound
