#include "input/gains.h"

#include "input/spec.h"

namespace pbound {

void apply_gain(ChainProblem& pr, const GainOptions& g) {
  if (!g.beta.empty()) throw InputError("--beta", "applies to skew_symmetric systems; integrator chains take --lambda");
  if (g.lambda.empty()) return;
  pr.lambda = parse_exact(json(g.lambda), "--lambda");
  if (*pr.lambda < 1) throw InputError("--lambda", "must be >= 1 (Theorem 1's construction), got " + exact_string(*pr.lambda));
}

void apply_gain(SkewProblem& pr, const GainOptions& g) {
  if (!g.lambda.empty()) throw InputError("--lambda", "applies to integrator chains; skew_symmetric systems take --beta");
  if (g.beta.empty()) return;
  pr.beta = parse_exact(json(g.beta), "--beta");
  if (*pr.beta <= 0) throw InputError("--beta", "must be positive, got " + exact_string(*pr.beta));
}

void reject_gains(const GainOptions& g) {
  if (!g.lambda.empty()) throw InputError("--lambda", "applies to integrator chains only");
  if (!g.beta.empty()) throw InputError("--beta", "applies to skew_symmetric systems only");
}

}  // namespace pbound
