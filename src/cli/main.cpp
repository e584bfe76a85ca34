// pbound: certified bounds on a feedback and its time derivatives (see README.md).
#include <iostream>

#include "cli/commands.h"
#include "cli/output_files.h"
#include "cli/budget_options.h"
#include "exact/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"pbound: global stabilization with certified bounds on the feedback and its derivatives"};
  app.require_subcommand(1);
  pbound::CommandRunner run;
  pbound::RunBudget budget;
  pbound::add_budget_options(app, budget);  // before the subcommands, which inherit them
  pbound::register_certify(app, run);
  pbound::register_reproduce(app, run);
  pbound::register_measure(app, run);
  pbound::register_check(app, run);
  pbound::register_simulate(app, run);
  pbound::register_report(app, run);
  pbound::register_export(app, run);
  pbound::register_tune(app, run);
  auto known = [&](const std::string& name) {
    for (const CLI::App* sub : app.get_subcommands({})) if (sub->check_name(name)) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::cerr << "pbound: error: unknown command '" << pbound::echo_input(argv[1]) << "' (certify, check, tune, measure, reproduce, simulate, report, export; see pbound --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "pbound: error: " << pbound::echo_input(e.what(), 1000) << "\n";
    return 2;
  }
  pbound::enforce_run_budget(budget, "pbound", pbound::abandon_pending_output);
  try {
    int code = run ? run() : 2;
    pbound::finish_stdout();  // a failed write of the result is an error, not exit 0
    return code;
  } catch (const pbound::InputError& e) {
    std::cerr << "pbound: error: " << e.what() << "\n";
    return 2;
  } catch (const pbound::OutputError& e) {
    std::cerr << "pbound: error: " << pbound::echo_input(e.what(), 1000) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "pbound: internal error: " << pbound::echo_input(e.what(), 1000) << "\n";
    return 1;
  }
}
