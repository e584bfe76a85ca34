// pbound certify SPEC [--lambda L | --beta B] [--json] [--proof-log FILE] [--paper-min-R]
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/chain_report.h"
#include "cli/commands.h"
#include "cli/emit_certificate.h"
#include "cli/lti_report.h"
#include "proof/build/chain_facts.h"
#include "cli/option_checks.h"
#include "cli/skew_report.h"
#include "spec/gains.h"
#include "cli/tight_report.h"
#include "spec/spec.h"

namespace pbound {

namespace {
struct CertifyOptions {
  std::string spec_path;
  std::string lambda;
  std::string beta;
  std::string proof_log;
  bool json = false;
  bool paper_min_R = false;
  TightCliOptions tight;
};

int run_chain(const json& spec, const CertifyOptions& o) {
  ChainProblem pr = parse_chain_problem(spec);
  apply_gain(pr, {o.lambda, o.beta});
  if (o.paper_min_R) pr.against_min_R = true;
  if (o.tight.tight) return run_chain_tight_certify(chain_certificate(pr), o.tight, o.json, o.proof_log);
  return emit_certificate(chain_certificate(pr), o.proof_log, o.json, chain_proof_log, chain_report_json, print_chain_report);
}
}  // namespace

void register_certify(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<CertifyOptions>();
  auto* cmd = app.add_subcommand("certify", "Certify the bounds of a spec; without a gain, find the best certified gain");
  cmd->add_option("spec", o->spec_path, "spec file (JSON)")->required();
  cmd->add_option("--lambda", o->lambda, "integrator chains: the gain lambda >= 1 (exact: 13/2 or 6.5)")
      ->check(non_empty_value());
  cmd->add_option("--beta", o->beta, "skew-symmetric systems: the gain beta > 0 (exact: 7/20 or 0.35)")
      ->check(non_empty_value());
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("--proof-log", o->proof_log, "write every fact of the certificate to FILE (JSON lines) and FILE.md")
      ->check(non_empty_value());
  cmd->add_flag("--paper-min-R", o->paper_min_R, "integrator chains: compare every order with min(R_1..R_p), as the paper does");
  add_tight_options(cmd, o->tight, true);
  cmd->callback([o, &run]() {
    run = [o]() {
      if (!o->proof_log.empty())  // a bad output path is refused before the work, not after
        check_output_paths({{o->proof_log, "", "--proof-log"}, {markdown_path_for(o->proof_log), "", "--proof-log"}},
                           {o->spec_path});
      json spec = load_spec_file(o->spec_path);
      std::string type = system_type(spec);
      if (type == "integrator_chain") return run_chain(spec, *o);
      if (type == "skew_symmetric") {
        if (o->paper_min_R) throw InputError("--paper-min-R", "applies to integrator_chain systems only");
        if (o->tight.tight) return run_skew_tight_certify(spec, o->beta, o->tight, o->json, o->proof_log);
        return run_skew_certify(spec, {o->beta, o->lambda, o->proof_log, o->json});
      }
      if (type == "lti") {
        LtiCertifyOptions lo{o->lambda, o->beta, o->proof_log, o->json, o->paper_min_R};
        return o->tight.tight ? run_lti_tight_certify(spec, lo, o->tight) : run_lti_certify(spec, lo);
      }
      if (type == "ssy_double_integrator" || type == "oscillator_saturated")
        throw InputError("system.type", "'" + echo_input(type) + "' has no certificate: the paper shows this feedback is not " +
                                            "p-bounded for p >= 1 (Remark 1, Section 2.3); see pbound measure --radius");
      throw InputError("system.type", "unknown system type '" + echo_input(type) + "' (integrator_chain, skew_symmetric, lti)");
    };
  });
}

}  // namespace pbound
