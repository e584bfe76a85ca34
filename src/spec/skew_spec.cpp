#include "exact/linear_algebra.h"
#include "spec/spec.h"

namespace pbound {

SkewProblem parse_skew_problem(const json& spec) {
  reject_unknown_keys(spec, {"system", "p", "R", "alpha", "beta", "name", "comment"}, "");
  const json& sys = require(spec, "system", "");
  reject_unknown_keys(sys, {"type", "A", "b"}, "system");
  SkewProblem pr;
  const json& A = require(sys, "A", "system");
  if (!A.is_array() || A.empty()) throw InputError("system.A", "must be a non-empty list of rows");
  pr.n = static_cast<int>(A.size());
  if (pr.n > 32) throw InputError("system.A", "dimension above 32 is not supported");
  for (int i = 0; i < pr.n; ++i) {
    auto row = parse_exact_list(A[i], "system.A[" + std::to_string(i) + "]");
    if (static_cast<int>(row.size()) != pr.n)
      throw InputError("system.A[" + std::to_string(i) + "]", "must have " + std::to_string(pr.n) + " entries (A is square)");
    pr.A.push_back(row);
  }
  for (int i = 0; i < pr.n; ++i)
    for (int j = 0; j < pr.n; ++j)
      if (i == j && pr.A[i][i] != 0)
        throw InputError("system.A", "is not skew-symmetric: the diagonal entry A[" + std::to_string(i) + "][" +
                                         std::to_string(i) + "] = " + echo_input(exact_string(pr.A[i][i])) + " must be 0");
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
  return pr;
}

}  // namespace pbound
