// pbound: certified bounds on a feedback and its time derivatives (see README.md).
#include <iostream>

#include "cli/commands.h"
#include "exact/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"pbound: global stabilization with certified bounds on the feedback and its derivatives"};
  app.require_subcommand(1);
  pbound::CommandRunner run;
  pbound::register_certify(app, run);
  pbound::register_reproduce(app, run);
  pbound::register_measure(app, run);
  pbound::register_tune(app, run);
  auto known = [&](const std::string& name) {
    for (const CLI::App* sub : app.get_subcommands({})) if (sub->check_name(name)) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::cerr << "pbound: error: unknown command '" << argv[1] << "' (certify, measure, reproduce, tune; see pbound --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "pbound: error: " << e.what() << "\n";
    return 2;
  }
  try {
    return run ? run() : 2;
  } catch (const pbound::InputError& e) {
    std::cerr << "pbound: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pbound: internal error: " << e.what() << "\n";
    return 1;
  }
}
