// pbound export SPEC --lang c -o FILE [--name NAME] [--derivatives] [--type double|float] [--lambda L | --beta B] [--tight ...]
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/design_file.h"
#include "cli/export_c.h"
#include "cli/option_checks.h"
#include "cli/output_files.h"
#include "input/spec.h"
#include "input/units.h"

namespace pbound {

namespace {
struct ExportOptions {
  std::string spec_path, lang, output, name, type = "double";
  bool derivatives = false;
  CertificateRequest certificate;
};

int run_export(ExportOptions& o) {
  if (o.lang != "c") throw InputError("--lang", "unknown language '" + echo_input(o.lang) + "' (c)");
  CExportOptions e;
  e.name = o.name.empty() ? c_identifier_from_path(o.spec_path) : o.name;
  check_c_identifier(e.name);
  e.derivatives = o.derivatives;
  e.type = o.type;
  if (e.type != "double" && e.type != "float") throw InputError("--type", "must be double or float, got '" + echo_input(e.type) + "'");
  check_output_paths({{o.output, "", "-o"}}, {o.spec_path});
  json spec = load_spec_file(o.spec_path);
  // A controller carries the certificate that holds: the tight one when the exact one does not.
  o.certificate.tight_when_needed = true;
  CertifiedLoop c = certified_for_use(spec, o.spec_path, o.certificate);
  e.units = parse_units(spec, c.loop.n);
  write_files_atomically({{o.output, controller_header_c(c, spec, e), "-o"}}, {o.spec_path});
  for (std::size_t j = 0; j < c.orders.size(); ++j)
    if (!c.orders[j].holds)
      std::cerr << "pbound: warning: at " << c.gain_name << " = " << c.gain_value << " the " << c.certificate
                << " certificate does not prove |U^(" << j << ")| <= R_" << j
                << (c.orders[j].status == TightStatus::Violated ? ": a witness exceeds it" : "") << " (the header says so)\n";
  std::cout << "controller written to " << o.output << " (" << e.name << "_feedback" << (e.derivatives ? ", " + e.name + "_derivatives" : "")
            << "; " << c.gain_name << " = " << c.gain_value << "; " << certificate_line(c) << ")\n";
  return 0;
}
}  // namespace

void register_export(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export", "Write the certified feedback as a self-contained C99 header");
  cmd->add_option("spec", o->spec_path, "spec or design file (JSON)")->required();
  cmd->add_option("--lang", o->lang, "target language (c)")->required();
  cmd->add_option("-o,--output", o->output, "the header to write")->required();
  cmd->add_option("--name", o->name, "C identifier for the guard, macros and functions (default: from the spec's file name)")
      ->check(non_empty_value());
  cmd->add_flag("--derivatives", o->derivatives, "also NAME_derivatives(x, d): U, U', ..., U^(p) at the state x (for logging)");
  cmd->add_option("--type", o->type, "C scalar type: double (default) or float");
  auto* lam = cmd->add_option("--lambda", o->certificate.lambda, "integrator chains: the gain lambda >= 1 (default: the spec's, else lambda_min)");
  cmd->add_option("--beta", o->certificate.beta, "skew-symmetric systems: the gain beta > 0 (default: the spec's, else beta_max)")->excludes(lam);
  add_tight_options(cmd, o->certificate.tight, false);
  cmd->callback([o, &run]() { run = [o]() { return run_export(*o); }; });
}

}  // namespace pbound
