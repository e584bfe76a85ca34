#pragma once
// --max-seconds and --max-memory for pbound's commands (README, Limits and budgets).
#include <CLI/CLI.hpp>

#include "cli/run_budget.h"

namespace pbound {

// Adds the two options to `app`. Call before the subcommands are added, which then accept them
// too (e.g. pbound certify SPEC --max-seconds 10).
void add_budget_options(CLI::App& app, RunBudget& budget);

}  // namespace pbound
