#include "cli/budget_options.h"

#include <cmath>
#include <cstdlib>

namespace pbound {

void add_budget_options(CLI::App& app, RunBudget& budget) {
  app.fallthrough();
  app.add_option("--max-seconds", budget.max_seconds,
                 "stop with exit code 2 after this many seconds of wall-clock time (default 60)")
      ->check(CLI::Validator(
          [](std::string& text) {  // a range check passes NaN (every comparison with it is false)
            const double v = std::strtod(text.c_str(), nullptr);
            return std::isnan(v) ? std::string("Value " + text + " is not a number of seconds") : std::string();
          },
          "", "not NaN"))
      ->check(CLI::Range(0.001, 1e6));
  app.add_option("--max-memory", budget.max_memory_mib,
                 "stop with exit code 2 when the process needs more than this many MiB (default 4096)")
      ->check(CLI::Range(64L, 1L << 30));
}

}  // namespace pbound
