#pragma once
// The gain a command line may give (--lambda for integrator chains, --beta for skew-symmetric
// systems), parsed and range-checked in one place for every command.
#include <string>

#include "certify/chain_certificate.h"
#include "certify/skew_problem.h"

namespace pbound {

struct GainOptions {
  std::string lambda, beta;  // exact text as typed; empty when the option was not given
};

// Sets problem.lambda from --lambda (exact, >= 1). Throws InputError for --beta or a bad lambda.
void apply_gain(ChainProblem& problem, const GainOptions& gains);
// Sets problem.beta from --beta (exact, > 0). Throws InputError for --lambda or a bad beta.
void apply_gain(SkewProblem& problem, const GainOptions& gains);
// For feedbacks without a gain (the paper's failing examples): either option is an InputError.
void reject_gains(const GainOptions& gains);

}  // namespace pbound
