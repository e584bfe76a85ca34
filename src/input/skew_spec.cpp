#include "exact/linear_algebra.h"
#include "input/spec.h"

#include "input/design_spec.h"
#include "input/units.h"

namespace pbound {

RationalMatrix parse_square_matrix(const json& A, const std::string& field, int max_n) {
  if (!A.is_array() || A.empty()) throw InputError(field, "must be a non-empty list of rows");
  const int n = static_cast<int>(A.size());
  if (n > max_n) throw InputError(field, "dimension above " + std::to_string(max_n) + " is not supported");
  RationalMatrix M;
  for (int i = 0; i < n; ++i) {
    auto row = parse_exact_list(A[i], field + "[" + std::to_string(i) + "]");
    if (static_cast<int>(row.size()) != n)
      throw InputError(field + "[" + std::to_string(i) + "]", "must have " + std::to_string(n) + " entries (A is square)");
    M.push_back(row);
  }
  return M;
}

void parse_skew_gains(const json& spec, SkewProblem& pr) {
  pr.p = parse_int(require(spec, "p", ""), "p", 0, 12);
  pr.R = parse_bounds(spec, pr.p);
  pr.alpha = parse_exact(require(spec, "alpha", ""), "alpha");
  if (pr.alpha < Rational(1, 2)) throw InputError("alpha", "must be >= 1/2 (Theorem 2), got " + exact_string(pr.alpha));
  // The hemisphere form uses tau = s^(1/q) with 2 alpha - 1 = m/q: its size grows with m and q.
  Rational gamma = 2 * pr.alpha - 1;
  gamma.canonicalize();
  if (gamma > 64) throw InputError("alpha", "must be <= 65/2 (2 alpha - 1 <= 64), got " + exact_string(pr.alpha));
  if (gamma.get_den() > 128)
    throw InputError("alpha", "2 alpha - 1 = " + exact_string(gamma) + " has a denominator above 128, which pbound does not support");
  if (spec.contains("beta")) {
    pr.beta = parse_exact(spec["beta"], "beta");
    if (*pr.beta <= 0) throw InputError("beta", "must be positive");
  }
}

SkewProblem parse_skew_problem(const json& spec) {
  reject_unknown_keys(spec, {"system", "p", "R", "alpha", "beta", "name", "comment", "simulation", "units", "design"}, "");
  const json& sys = require(spec, "system", "");
  reject_unknown_keys(sys, {"type", "A", "b"}, "system");
  SkewProblem pr;
  pr.A = parse_square_matrix(require(sys, "A", "system"), "system.A", 32);
  pr.n = static_cast<int>(pr.A.size());
  parse_units(spec, pr.n);
  parse_design(spec);
  for (int i = 0; i < pr.n; ++i)
    for (int j = 0; j < pr.n; ++j)
      if (i == j && pr.A[i][i] != 0)
        throw InputError("system.A", "is not skew-symmetric: the diagonal entry A[" + std::to_string(i) + "][" + std::to_string(i) +
                                         "] = " + echo_input(exact_string(pr.A[i][i])) + " must be 0");
      else if (pr.A[i][j] != -pr.A[j][i])
        throw InputError("system.A", "is not skew-symmetric: A[" + std::to_string(i) + "][" + std::to_string(j) + "] = " +
                                         echo_input(exact_string(pr.A[i][j])) + " but A[" + std::to_string(j) + "][" + std::to_string(i) +
                                         "] = " + echo_input(exact_string(pr.A[j][i])));
  pr.b = parse_exact_list(require(sys, "b", "system"), "system.b");
  if (static_cast<int>(pr.b.size()) != pr.n)
    throw InputError("system.b", "must have n = " + std::to_string(pr.n) + " entries");
  int rk = rank(kalman_matrix(pr.A, pr.b));
  if (rk < pr.n)
    throw InputError("system", "(A, b) is not controllable: the Kalman matrix has rank " + std::to_string(rk) + " < n = " +
                                   std::to_string(pr.n));
  parse_skew_gains(spec, pr);
  return pr;
}

}  // namespace pbound
