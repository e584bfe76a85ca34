// pbound reproduce: the paper's examples side by side with the engine.
#include <iostream>

#include "cli/commands.h"
#include "cli/reproduce.h"

namespace pbound {

void register_reproduce(CLI::App& app, CommandRunner& run) {
  auto* cmd = app.add_subcommand("reproduce", "The paper's examples (Section 4) side by side with the engine");
  cmd->callback([&run]() {
    run = []() {
      reproduce_triple_integrator(std::cout);
      reproduce_harmonic_oscillator(std::cout);
      reproduce_conservativeness(std::cout);
      return 0;
    };
  });
}

}  // namespace pbound
