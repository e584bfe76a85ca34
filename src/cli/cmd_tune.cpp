// pbound tune SPEC [--tight [--gap G] [--bracket B] [--max-boxes N] [--time-limit S]] [--json]
// Chains: the smallest certified lambda; skew-symmetric systems: the largest certified beta.
// Without --tight, the recursion's (Assertion 2) or the hemisphere certificate's value, as
// `certify` gives it; with --tight, a bracket [refuted, certified] from tight certificates.
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "certify/skew_certificate.h"
#include "cli/commands.h"
#include "cli/tight_report.h"
#include "spec/spec.h"

namespace pbound {

namespace {
struct TuneOptions {
  std::string spec_path;
  bool json = false;
  double bracket = 0.01;
  std::string free;
  TightCliOptions tight;
};

nlohmann::json refuted_json(const TightTuneResult& r, const std::string& gain) {
  if (!r.refuted) return nullptr;
  nlohmann::json j = tight_order_json(*r.refuting);
  j[gain] = decimal_string(*r.refuted, 12);
  j[gain + "_exact"] = exact_string(*r.refuted);
  return j;
}

// The bracket as text and JSON, for lambda (chains: smaller is more aggressive) or beta.
int print_tuned(const TightTuneResult& r, const TuneOptions& o, const std::string& gain, const std::string& certificate_gain,
                const std::string& certificate_name) {
  if (o.json) {
    nlohmann::json j = {{"status", status_name(r.status)},
                        {"method", "tight"},
                        {gain, decimal_string(r.gain, 12, gain == "lambda" ? Rounding::Up : Rounding::Down)},
                        {gain + "_exact", exact_string(r.gain)},
                        {"at_floor", r.at_floor},
                        {"bracket", o.bracket},
                        {"bracket_reached", r.bracket_reached},
                        {"refuted", refuted_json(r, gain)},
                        {certificate_name, certificate_gain},
                        {"steps", r.steps},
                        {"seconds", r.seconds}};
    j["orders"] = nlohmann::json::array();
    for (const auto& t : r.orders) j["orders"].push_back(tight_order_json(t));
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "Tuning " << gain << " on tight certificates (" << r.steps << " gains judged, "
            << fmt::format("{:.1f}", r.seconds) << " s)\n";
  std::cout << "  " << certificate_name << ": " << certificate_gain << "\n";
  if (r.status != TightStatus::Certified) {
    std::cout << "  status: " << status_name(r.status) << " at " << gain << " = " << decimal_string(r.gain, 12)
              << " (raise --max-boxes or --time-limit)\n";
    for (const auto& t : r.orders) print_tight_order(std::cout, t);
    return 0;
  }
  std::cout << "  certified " << gain << ": " << decimal_string(r.gain, 12, gain == "lambda" ? Rounding::Up : Rounding::Down)
            << " = " << exact_string(r.gain) << (r.at_floor ? "  (the floor lambda = 1 of Theorem 1's construction)" : "")
            << "\n";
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

int tune_chain(const json& spec, const TuneOptions& o) {
  ChainProblem pr = parse_chain_problem(spec);
  pr.lambda.reset();  // tuning chooses lambda
  ChainCertificate cert = chain_certificate(pr);
  const std::string recursion = decimal_string(cert.lambda_min.upper, 12, Rounding::Up);
  if (!o.tight.tight) {
    if (o.json)
      std::cout << nlohmann::json{{"status", "CERTIFIED"}, {"method", "recursion"}, {"lambda", recursion},
                                  {"lambda_exact", exact_string(cert.lambda_min.upper)}}.dump(2)
                << "\n";
    else
      std::cout << "smallest lambda certified by the recursion (Assertion 2): " << recursion << "\n";
    return 0;
  }
  TightRequest req = tight_request(o.tight);
  return print_tuned(tune_chain_tight(cert, req, o.bracket), o, "lambda", recursion, "recursion_lambda");
}

int tune_skew(const json& spec, const TuneOptions& o) {
  SkewProblem pr = parse_skew_problem(spec);
  pr.beta.reset();
  SkewCertificate cert = skew_certificate(pr);
  std::string beta = decimal_string(cert.beta_max.lower, 12, Rounding::Down);
  if (o.tight.tight) return print_tuned(tune_skew_tight(cert, tight_request(o.tight), o.bracket), o, "beta", beta, "hemisphere_beta");
  if (o.json)
    std::cout << nlohmann::json{{"status", "CERTIFIED"}, {"method", "hemisphere"}, {"beta", beta},
                                {"beta_exact", exact_string(cert.beta_max.lower)}}.dump(2)
              << "\n";
  else
    std::cout << "largest beta certified by the hemisphere certificate (Theorem 2): " << beta << "\n";
  return 0;
}
}  // namespace

void register_tune(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<TuneOptions>();
  auto* cmd = app.add_subcommand("tune", "The most aggressive certified gain (smallest lambda, largest beta)");
  cmd->add_option("spec", o->spec_path, "spec file (JSON)")->required();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("--bracket", o->bracket, "--tight: relative width of [refuted, certified] (default 0.01)");
  cmd->add_option("--free", o->free, "also choose these parameters (mu_max)");
  add_tight_options(cmd, o->tight, false);
  cmd->callback([o, &run]() {
    run = [o]() {
      if (!(o->bracket > 0 && o->bracket < 1)) throw InputError("--bracket", fmt::format("must be in (0, 1), got {}", o->bracket));
      if (!o->free.empty()) {
        if (o->free != "mu_max") throw InputError("--free", "unknown parameter '" + o->free + "' (mu_max)");
        throw InputError("--free", "mu_max tuning is not implemented on this build");
      }
      if (o->tight.tight) (void)tight_request(o->tight);  // bad options fail before any work
      json spec = load_spec_file(o->spec_path);
      std::string type = system_type(spec);
      if (type == "integrator_chain") return tune_chain(spec, *o);
      if (type == "skew_symmetric") return tune_skew(spec, *o);
      throw InputError("system.type", "'" + type + "' has no certificate to tune (integrator_chain, skew_symmetric)");
    };
  });
}

}  // namespace pbound
