#pragma once
// Skew-symmetric systems x' = A x + b u with A' = -A and (A, b) controllable (paper,
// Theorem 2), and the feedback nu(x) = -beta b'x / (1 + |x|^2)^alpha, alpha >= 1/2.
#include <optional>
#include <vector>

#include "exact/linear_algebra.h"
#include "exact/rational.h"

namespace pbound {

struct SkewProblem {
  int n = 0, p = 0;
  RationalMatrix A;               // n x n, A' = -A
  std::vector<Rational> b;        // n
  std::vector<Rational> R;        // R_0..R_p, all > 0
  Rational alpha;                 // >= 1/2
  std::optional<Rational> beta;   // > 0 when given; absent: find the largest certified beta
};

}  // namespace pbound
