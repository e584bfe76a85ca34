// pbound: certified bounds on a feedback and its time derivatives (see README.md).
#include <iostream>

#include "cli/commands.h"
#include "cli/help_format.h"
#include "cli/output_files.h"
#include "cli/budget_options.h"
#include "cli/unknown_arguments.h"
#include "cli/version.h"
#include "exact/input_error.h"
#ifdef PBOUND_WITH_MPI
#include "distributed/mpi_session.h"
#endif

namespace {
// Under MPI the other ranks' time budget runs this much longer than rank 0's, so that rank 0,
// which reports, is the one that stops at the budget.
constexpr double kOtherRanksExtraSeconds = 30;

int run_pbound(int argc, char** argv, bool coordinator) {
  CLI::App app{"pbound: global stabilization with certified bounds on the feedback and its derivatives", "pbound"};
  app.require_subcommand(1);
  app.formatter(std::make_shared<pbound::HelpFormatter>());  // before the subcommands, which share it
  app.set_version_flag("--version", pbound::version_text(), "print pbound's version and its libraries' versions and exit");
  pbound::CommandRunner run;
  pbound::RunBudget budget;
  pbound::add_budget_options(app, budget);  // before the subcommand: pbound --max-seconds 10 certify ...
  pbound::register_certify(app, run);
  pbound::register_reproduce(app, run);
  pbound::register_measure(app, run);
  pbound::register_check(app, run);
  pbound::register_simulate(app, run);
  pbound::register_report(app, run);
  pbound::register_export(app, run);
  pbound::register_tune(app, run);
  // ... and after it, listed in each subcommand's --help (pbound certify SPEC --max-seconds 10).
  for (CLI::App* sub : app.get_subcommands({})) pbound::add_budget_options(*sub, budget);
  // Set after the subcommands are added, which would otherwise inherit it.
  app.set_help_all_flag("--help-all", "print the help of every subcommand and exit (the man page is made from it)");
  auto known = [&](const std::string& name) {
    for (const CLI::App* sub : app.get_subcommands({})) if (sub->check_name(name)) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::cerr << "pbound: error: " << pbound::unknown_command_message(app, argv[1]) << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ExtrasError& e) {
    std::cerr << "pbound: error: " << pbound::unexpected_arguments_message(app, e) << "\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    std::cerr << "pbound: error: " << pbound::echo_input(e.what(), 1000) << "\n";
    return 2;
  }
  if (!coordinator) budget.max_seconds += kOtherRanksExtraSeconds;
  pbound::enforce_run_budget(budget, "pbound", pbound::abandon_pending_output);
  try {
    int code = run ? run() : 2;
    pbound::end_run_budget();
    pbound::finish_stdout();  // a failed write of the result is an error, not exit 0
    pbound::end_output_budget();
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
}  // namespace

int main(int argc, char** argv) {
#ifdef PBOUND_WITH_MPI
  pbound::MpiSession mpi(argc, argv, pbound::abandon_pending_output);
  return mpi.run([&] { return run_pbound(argc, argv, mpi.coordinator()); });
#else
  return run_pbound(argc, argv, true);
#endif
}
