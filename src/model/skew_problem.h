#pragma once
// Skew-symmetric systems x' = A x + b u with A' = -A and (A, b) controllable (paper,
// Theorem 2), and the feedback nu(x) = -beta b'x / (1 + |x|^2)^alpha, alpha >= 1/2.
#include <optional>
#include <vector>

#include "certify/rational.h"
#include "model/spec.h"

namespace pbound {

using RationalMatrix = std::vector<std::vector<Rational>>;

struct SkewProblem {
  int n = 0, p = 0;
  RationalMatrix A;               // n x n, A' = -A
  std::vector<Rational> b;        // n
  std::vector<Rational> R;        // R_0..R_p, all > 0
  Rational alpha;                 // >= 1/2
  std::optional<Rational> beta;   // > 0 when given; absent: find the largest certified beta
};

// Rank of a rational matrix (exact Gaussian elimination).
int rank(RationalMatrix M);

// [b, Ab, ..., A^{n-1} b] as an n x n matrix (columns).
RationalMatrix kalman_matrix(const RationalMatrix& A, const std::vector<Rational>& b);

// Spec: {"system": {"type": "skew_symmetric", "A": [[..]], "b": [..]}, "p": 1, "R": [..],
//        "alpha": "1/2", "beta": "0.35"}. Checks exactly: A square and skew-symmetric, (A, b)
// controllable, alpha >= 1/2, R has p + 1 positive entries, beta > 0. Throws InputError.
SkewProblem parse_skew_problem(const json& spec);

}  // namespace pbound
