// pbound export SPEC --lang c -o FILE [--lambda L | --beta B]
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/export_c.h"
#include "cli/output_files.h"
#include "spec/spec.h"

namespace pbound {

namespace {
struct ExportOptions {
  std::string spec_path, lang, output, lambda, beta;
};
}  // namespace

void register_export(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export", "Write the certified feedback as a self-contained C99 header");
  cmd->add_option("spec", o->spec_path, "spec file (JSON)")->required();
  cmd->add_option("--lang", o->lang, "target language (c)")->required();
  cmd->add_option("-o,--output", o->output, "the header to write")->required();
  auto* lam = cmd->add_option("--lambda", o->lambda, "integrator chains: the gain lambda >= 1 (default: the spec's, else lambda_min)");
  cmd->add_option("--beta", o->beta, "skew-symmetric systems: the gain beta > 0 (default: the spec's, else beta_max)")->excludes(lam);
  cmd->callback([o, &run]() {
    run = [o]() {
      if (o->lang != "c") throw InputError("--lang", "unknown language '" + o->lang + "' (c)");
      json spec = load_spec_file(o->spec_path);
      CertifiedLoop c = certified_loop(spec, o->lambda, o->beta);
      write_files_atomically({{o->output, controller_header_c(c, spec), "-o"}}, {o->spec_path});
      for (std::size_t j = 0; j < c.bound.size(); ++j)
        if (c.bound[j] > c.R[j])
          std::cerr << "pbound: warning: at " << c.gain_name << " = " << c.gain_value << " the certificate does not prove |"
                    << "U^(" << j << ")| <= R_" << j << " (the header says so)\n";
      std::cout << "controller written to " << o->output << " (" << c.gain_name << " = " << c.gain_value << ")\n";
      return 0;
    };
  });
}

}  // namespace pbound
