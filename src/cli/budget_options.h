#pragma once
// --max-seconds and --max-memory for pbound's commands (README, Limits and budgets).
#include <CLI/CLI.hpp>

#include "cli/run_budget.h"

namespace pbound {

// Adds the two options to `app`: to pbound itself (before the subcommand is named, and
// inherited by the subcommands), and to each subcommand, so that its --help lists them (e.g.
// pbound certify SPEC --max-seconds 10). Every copy sets the same budget.
void add_budget_options(CLI::App& app, RunBudget& budget);

}  // namespace pbound
