// pbound certify SPEC [--lambda L | --beta B] [--json] [--proof-log FILE] [--paper-min-R] [--tight ...] [-o DESIGN]
#include <iostream>
#include <memory>

#include "cli/certify_run.h"
#include "cli/chain_report.h"
#include "cli/commands.h"
#include "cli/design_file.h"
#include "cli/lti_report.h"
#include "cli/option_checks.h"
#include "cli/output_files.h"
#include "cli/skew_report.h"
#include "cli/tight_report.h"
#include "optimize/certified_loop.h"
#include "input/spec.h"

namespace pbound {

namespace {
struct CertifyOptions {
  std::string spec_path, lambda, beta, proof_log, output;
  bool json = false;
  bool paper_min_R = false;
  TightCliOptions tight;
};

void print_exact_text(const CertifiedLoop& c) {
  if (c.lti) print_lti_report(std::cout, *c.lti);
  else if (c.chain) print_chain_report(std::cout, *c.chain);
  else print_skew_report(std::cout, *c.skew);
}

int run_certify(const CertifyOptions& o) {
  std::vector<OutputFile> outputs;
  if (!o.proof_log.empty()) outputs = {{o.proof_log, "", "--proof-log"}, {markdown_path_for(o.proof_log), "", "--proof-log"}};
  if (!o.output.empty()) outputs.push_back({o.output, "", "-o"});
  if (!outputs.empty()) check_output_paths(outputs, {o.spec_path});  // a bad output path is refused before the work
  if (!o.output.empty() && !o.tight.shard.empty())
    throw InputError("-o", "a shard's bounds hold on its slab only, so they make no design; write it from a whole-domain run");
  json spec = load_spec_file(o.spec_path);
  CertifySettings settings{o.lambda, o.beta, o.proof_log, o.paper_min_R, std::nullopt};
  if (o.tight.tight) settings.tight = tight_request(o.tight);  // bad options fail before any work
  Certification cert = certify_spec(spec, settings);
  const CertifiedLoop& c = cert.loop;
  if (o.json) std::cout << cert.report.dump(2) << "\n";
  else if (!o.tight.tight) print_exact_text(c);
  else if (c.chain) print_chain_tight(*c.chain, c.tight, *settings.tight, false, cert.report, cert.note);
  else print_skew_tight(*c.skew, c.tight, *settings.tight, false, cert.report, cert.note);
  if (!o.output.empty()) {
    DesignExtras x;
    x.written_by = o.tight.tight ? "pbound certify --tight" : "pbound certify";
    x.proof_log = o.proof_log;
    if (settings.tight) x.tight = *settings.tight;
    x.decay_rate = local_decay_rate(c);
    write_design_file(o.output, design_json(spec, c, x, o.output), {o.spec_path});
    if (!o.json) std::cout << "design written to " << o.output << "\n";
  }
  return 0;
}
}  // namespace

void register_certify(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<CertifyOptions>();
  auto* cmd = app.add_subcommand("certify", "Certify the bounds of a spec; without a gain, find the best certified gain");
  cmd->add_option("spec", o->spec_path, "spec or design file (JSON)")->required();
  cmd->add_option("--lambda", o->lambda, "integrator chains: the gain lambda >= 1 (exact: 13/2 or 6.5)")
      ->check(non_empty_value());
  cmd->add_option("--beta", o->beta, "skew-symmetric systems: the gain beta > 0 (exact: 7/20 or 0.35)")
      ->check(non_empty_value());
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("--proof-log", o->proof_log, "write every fact of the certificate to FILE (JSON lines) and FILE.md")
      ->check(non_empty_value());
  cmd->add_option("-o,--output", o->output, "write a design file: the spec at this gain with its certificate (a spec for every command)")
      ->check(non_empty_value());
  cmd->add_flag("--paper-min-R", o->paper_min_R, "integrator chains: compare every order with min(R_1..R_p), as the paper does");
  add_tight_options(cmd, o->tight, true);
  cmd->callback([o, &run]() { run = [o]() { return run_certify(*o); }; });
}

}  // namespace pbound
