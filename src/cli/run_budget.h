#pragma once
// The run-time budget of every pbound command (README, Limits and budgets): a wall-clock limit
// (--max-seconds) and a memory limit (--max-memory). They back up the cost estimates made
// before expensive work (isolation_budget.h, check_saturation_cost, the expansion and
// Lie-derivative budgets): whatever the input, a run ends within them, and one that reaches
// them ends with exit code 2 and one line, never a crash, a hang or a half-written file.
//
// Time: a watchdog thread; when the limit passes it waits for a file write in progress to
// finish (output_files.h), removes temporary files, prints the line and exits.
// Memory: RLIMIT_AS (the address space, which bounds the resident memory too); an allocation
// that fails (operator new, or GMP's, which would otherwise abort) prints the line and exits.
#include <CLI/CLI.hpp>

namespace pbound {

struct RunBudget {
  double max_seconds = 60;   // wall clock
  long max_memory_mib = 4096;  // address space
};

// Adds --max-seconds and --max-memory to `app`: to pbound itself (before the subcommand is
// named, and inherited by the subcommands), and to each subcommand, so that its --help lists
// them (e.g. pbound certify SPEC --max-seconds 10). Every copy sets the same budget.
void add_budget_options(CLI::App& app, RunBudget& budget);

// Installs the limits for the rest of the process. Call once, after parsing the options.
void enforce_run_budget(const RunBudget& budget);

}  // namespace pbound
