#pragma once
// The run-time budget of every pbound command (README, Limits and budgets): a wall-clock limit
// (--max-seconds) and a memory limit (--max-memory). They back up the cost estimates made
// before expensive work (isolation_budget.h, check_saturation_cost, the expansion and
// Lie-derivative budgets): whatever the input, a run ends within them, and one that reaches
// them ends with exit code 2 and one line, never a crash, a hang or a half-written file.
//
// Time: a watchdog thread; when the limit passes it waits for a file write in progress to
// finish (output_files.h), removes temporary files, prints the line and exits. Once the result
// is complete (end_run_budget), the same thread bounds the writing of it to stdout.
// Memory: RLIMIT_AS (the address space, which bounds the resident memory too); an allocation
// that fails (operator new, or GMP's, which would otherwise abort) prints the line and exits.
// Shared by pbound and pbound-check (which has no CLI11: add_budget_options is in
// budget_options.h).
#include <chrono>
#include <optional>
#include <string>

namespace pbound {

struct RunBudget {
  double max_seconds = 60;   // wall clock
  long max_memory_mib = 4096;  // address space
};

// Installs the limits for the rest of the process. Call once, after parsing the options.
// `program` prefixes the one line; `before_exit` (may be null) runs first when a limit stops the
// run (pbound removes its temporary output files there).
void enforce_run_budget(const RunBudget& budget, const char* program = "pbound", void (*before_exit)() = nullptr);

// Writing a complete result gets an allowance of its own, max(--max-seconds, this), renewed
// whenever stdout takes some of it (a write returns, or the reader of a pipe takes bytes from
// it): a reader that stops reading cannot hang the run, and a slow one that keeps reading a
// pipe is never cut off (on a socket or a terminal, only returning writes show progress).
constexpr double kMinWritingSeconds = 5;

// The run's result is complete: from now on the time limit no longer ends the process; stdout
// must take some of the result within the writing allowance, counted from this call and from
// each piece write_result writes, or the process ends with exit 2 and one line. A command that
// holds its result until then (pbound check, pbound-check) never prints a verdict and exits 2
// for the time limit; main calls it again once any command returns, before the final flush of
// stdout. If the limit passed first, the process has ended. Calling it again does nothing.
void end_run_budget();
// Writes text to stdout (fd 1: flush std::cout first) in pieces, each renewing the writing
// allowance; false when stdout refuses it. Call after end_run_budget.
bool write_result(const std::string& text);
// The result is written (stdout flushed): nothing of the budget ends the process any more.
void end_output_budget();

// The instant the time limit ends the process (set by enforce_run_budget), so that long searches
// can stop shortly before it and report what they found; nullopt before it is installed.
std::optional<std::chrono::steady_clock::time_point> run_deadline();

}  // namespace pbound
