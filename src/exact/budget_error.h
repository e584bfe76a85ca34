#pragma once
// A computation that would exceed pbound's exact-arithmetic budget (README, Limits and
// budgets): refused before it starts, or stopped cleanly when an intermediate result outgrows
// its bound. It is bad input in the CLI's sense (exit code 2, one line naming the budget),
// so it derives from InputError; what() reads "budget: <what was too large and why>".
#include "exact/input_error.h"

namespace pbound {

struct BudgetExceeded : InputError {
  explicit BudgetExceeded(const std::string& problem) : InputError("budget", problem) {}
};

}  // namespace pbound
