// pbound reproduce: the paper's examples side by side with the engine.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/reproduce.h"

namespace pbound {

void register_reproduce(CLI::App& app, CommandRunner& run) {
  auto* cmd = app.add_subcommand("reproduce", "The paper's examples (Section 4) side by side with the engine");
  auto tight = std::make_shared<bool>(false);
  cmd->add_flag("--tight", *tight, "also tune both examples on tight certificates, and the triple integrator's mu^max (about a minute)");
  cmd->callback([&run, tight]() {
    run = [tight]() {
      reproduce_triple_integrator(std::cout);
      reproduce_harmonic_oscillator(std::cout);
      reproduce_conservativeness(std::cout);
      if (*tight) reproduce_tight(std::cout);
      return 0;
    };
  });
}

}  // namespace pbound
