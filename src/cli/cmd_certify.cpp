// pbound certify SPEC [--lambda L | --beta B] [--json] [--proof-log FILE] [--paper-min-R] [--tight ...] [-o DESIGN]
#include <iostream>
#include <memory>

#include "cli/chain_report.h"
#include "cli/commands.h"
#include "cli/design_file.h"
#include "cli/lti_report.h"
#include "cli/option_checks.h"
#include "cli/output_files.h"
#include "cli/skew_report.h"
#include "cli/tight_report.h"
#include "optimize/certified_loop.h"
#include "proof/build/chain_facts.h"
#include "proof/build/lti_facts.h"
#include "proof/build/skew_facts.h"
#include "proof/build/tight_facts.h"
#include "spec/spec.h"

namespace pbound {

namespace {
struct CertifyOptions {
  std::string spec_path, lambda, beta, proof_log, output;
  bool json = false;
  bool paper_min_R = false;
  TightCliOptions tight;
};

// The paper's min-R variant is a spec key: setting it here also records it in a design file.
void apply_paper_min_R(json& spec, const std::string& type) {
  if (type == "skew_symmetric") throw InputError("--paper-min-R", "applies to integrator_chain systems only");
  if (type == "lti") {
    LtiProblem pr = parse_lti_problem(spec);
    if (!pr.chain) throw InputError("--paper-min-R", "applies to integrator chains (Case 1) only");
  }
  spec["against_min_R"] = true;
}

ProofLog exact_proof_log(const CertifiedLoop& c) {
  if (c.lti) return lti_proof_log(*c.lti);
  return c.chain ? chain_proof_log(*c.chain) : skew_proof_log(*c.skew);
}

// What the tight facts of an lti spec cannot state is refused before the search
// (docs/tight-bounds.md, "Limits").
void require_tight_log_support(const CertifiedLoop& c) {
  if (!c.lti || !c.skew) return;
  if (!c.skew->problem.metric.empty())
    throw InputError("--proof-log", "with --tight is not supported for lti specs reduced in a metric D != I (the tight skew facts and checker use the Euclidean hemisphere)");
  require_rational_hemisphere(*c.skew);
}

// The tight proof facts are of the certified coordinates (witnesses not lifted yet).
ProofLog tight_proof_log(const CertifiedLoop& c, const TightRequest& req, const std::vector<TightOrder>& orders) {
  if (c.lti) return lti_tight_proof_log(*c.lti, req, orders);
  return c.chain ? tight_chain_log(*c.chain, c.chain->feedback, req, orders) : tight_skew_log(*c.skew, c.skew->beta_used, req, orders);
}

void print_exact(const CertifiedLoop& c, bool as_json) {
  if (as_json)
    std::cout << (c.lti ? lti_report_json(*c.lti) : c.chain ? chain_report_json(*c.chain) : skew_report_json(*c.skew)).dump(2) << "\n";
  else if (c.lti)
    print_lti_report(std::cout, *c.lti);
  else if (c.chain)
    print_chain_report(std::cout, *c.chain);
  else
    print_skew_report(std::cout, *c.skew);
}

int run_certify(const CertifyOptions& o) {
  std::vector<OutputFile> outputs;
  if (!o.proof_log.empty()) outputs = {{o.proof_log, "", "--proof-log"}, {markdown_path_for(o.proof_log), "", "--proof-log"}};
  if (!o.output.empty()) outputs.push_back({o.output, "", "-o"});
  if (!outputs.empty()) check_output_paths(outputs, {o.spec_path});  // a bad output path is refused before the work
  if (!o.output.empty() && !o.tight.shard.empty())
    throw InputError("-o", "a shard's bounds hold on its slab only, so they make no design; write it from a whole-domain run");
  json spec = load_spec_file(o.spec_path);
  const std::string type = system_type(spec);
  if (type == "ssy_double_integrator" || type == "oscillator_saturated")
    throw InputError("system.type", "'" + echo_input(type) + "' has no certificate: the paper shows this feedback is not " +
                                        "p-bounded for p >= 1 (Remark 1, Section 2.3); see pbound measure --radius");
  if (o.paper_min_R) apply_paper_min_R(spec, type);
  if (o.tight.tight) (void)tight_request(o.tight);  // bad options fail before any work
  CertifiedLoop c = certified_loop(spec, o.lambda, o.beta);
  TightRequest req;
  if (o.tight.tight) {
    req = tight_request(o.tight);
    req.bnb.keep_cover = !o.proof_log.empty();
    if (!o.proof_log.empty()) require_tight_log_support(c);
    std::vector<TightOrder> orders = tight_orders_of(c, req);
    if (!o.proof_log.empty()) write_proof_log(o.proof_log, tight_proof_log(c, req, orders));
    set_tight(c, std::move(orders));
    c.certificate_note = "computed now (--tight)";
    const json base = c.lti ? lti_report_json(*c.lti) : c.chain ? chain_report_json(*c.chain) : skew_report_json(*c.skew);
    const std::string note = c.lti ? lti_reduction_note(*c.lti) : "";
    if (c.chain) print_chain_tight(*c.chain, c.tight, req, o.tight, o.json, base, note);
    else print_skew_tight(*c.skew, c.tight, req, o.tight, o.json, base, note);
  } else {
    if (!o.proof_log.empty()) write_proof_log(o.proof_log, exact_proof_log(c));
    print_exact(c, o.json);
  }
  if (!o.output.empty()) {
    DesignExtras x;
    x.written_by = o.tight.tight ? "pbound certify --tight" : "pbound certify";
    x.proof_log = o.proof_log;
    x.tight = req;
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
