#include "input/spec.h"

#include "input/design_spec.h"
#include "input/units.h"

namespace pbound {

namespace {
const std::set<std::string> kChainKeys = {"saturation", "mu_max", "lambda", "against_min_R"};
const std::set<std::string> kSkewKeys = {"alpha", "beta", "metric_scale", "invariant_form"};

// A key of the other case is a mistake worth naming: the case follows from A, not from the spec.
void reject_keys_of_other_case(const json& spec, const std::set<std::string>& keys, const std::string& why) {
  for (const auto& k : keys)
    if (spec.contains(k)) throw InputError(k, "does not apply: " + why);
}
}  // namespace

LtiProblem parse_lti_problem(const json& spec) {
  reject_unknown_keys(spec, {"system", "p", "R", "saturation", "mu_max", "lambda", "against_min_R", "alpha", "beta", "metric_scale", "invariant_form", "name", "comment", "simulation", "units", "design"}, "");
  const json& sys = require(spec, "system", "");
  reject_unknown_keys(sys, {"type", "A", "b"}, "system");
  RationalMatrix A = parse_square_matrix(require(sys, "A", "system"), "system.A", 16);
  std::vector<Rational> b = parse_exact_list(require(sys, "b", "system"), "system.b");
  if (b.size() != A.size()) throw InputError("system.b", "must have n = " + std::to_string(A.size()) + " entries");
  parse_units(spec, static_cast<int>(A.size()));  // the plant's states
  parse_design(spec);
  LtiProblem pr;
  pr.reduction = lti_reduce(A, b);
  const LtiReduction& R = pr.reduction;
  if (R.kind == LtiCase::IntegratorChain) {
    reject_keys_of_other_case(spec, kSkewKeys,
                              "every critical eigenvalue of A is zero (Case 1): the feedback is Theorem 1's nested "
                              "saturation, which takes saturation/lambda, not alpha/beta");
    json chain = spec;
    chain["system"] = {{"type", "integrator_chain"}, {"n", R.r}};
    chain.erase("units");  // the plant's, checked above
    chain.erase("design");
    pr.chain = parse_chain_problem(chain);
  } else {
    reject_keys_of_other_case(spec, kChainKeys,
                              "the critical eigenvalues of A are simple and imaginary (Case 2): the feedback is Theorem "
                              "2's -beta b'x/(1+|x|^2)^alpha, which takes alpha/beta, not saturation/lambda");
    // The invariant form: the whole family in coordinate-free (Krylov) coordinates, or the
    // canonical form of the given coordinates, which any c > 0 may rescale.
    if (spec.contains("invariant_form")) {
      if (spec.contains("metric_scale"))
        throw InputError("metric_scale", "does not apply with invariant_form (its theta_0 is the scale)");
      const json& theta = spec["invariant_form"];
      if (!theta.is_array()) throw InputError("invariant_form", "must be a list of exact numbers (theta_0, theta_1, ...)");
      use_invariant_form(pr.reduction, parse_exact_list(theta, "invariant_form"));
    }
    if (spec.contains("metric_scale")) {
      Rational c = parse_exact(spec["metric_scale"], "metric_scale");
      if (c <= 0) throw InputError("metric_scale", "must be positive, got " + exact_string(c));
      for (auto& row : pr.reduction.Q)
        for (auto& x : row) x *= c;
      for (auto& d : pr.reduction.D) d *= c;
    }
    SkewProblem s;
    s.n = R.r;
    s.A = R.F;
    s.b = R.g;
    // D = I is the Euclidean problem itself (empty metric), so the Euclidean-only code applies.
    bool identity = true;
    for (const auto& d : R.D) identity = identity && d == 1;
    if (!identity) s.metric = R.D;
    parse_skew_gains(spec, s);
    pr.skew = s;
  }
  return pr;
}

void set_lti_gain(LtiProblem& pr, const std::string& lambda, const std::string& beta) {
  if (pr.chain) {
    if (!beta.empty()) throw InputError("--beta", "does not apply: this system reduces to an integrator chain (Case 1); use --lambda");
    if (!lambda.empty()) {
      pr.chain->lambda = parse_exact(json(lambda), "--lambda");
      if (*pr.chain->lambda < 1) throw InputError("--lambda", "must be >= 1 (Theorem 1's construction), got " + lambda);
    }
  } else {
    if (!lambda.empty()) throw InputError("--lambda", "does not apply: this system reduces to a skew-symmetric one (Case 2); use --beta");
    if (!beta.empty()) {
      pr.skew->beta = parse_exact(json(beta), "--beta");
      if (*pr.skew->beta <= 0) throw InputError("--beta", "must be positive, got " + beta);
    }
  }
}

}  // namespace pbound
