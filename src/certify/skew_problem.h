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
  // A diagonal metric |x|_D^2 = sum_i D_i x_i^2 with every D_i > 0; empty means D = I. With a
  // metric, "skew-symmetric" means A'D + D A = 0 (x'DAx = 0), b'x becomes b'D x and |x|^2
  // becomes |x|_D^2 in the feedback: the LTI reduction (lti_transform.h) lands here with a
  // rational D when no rational Euclidean frame exists.
  std::vector<Rational> metric;
};

// D_i (1 when the metric is empty).
inline Rational metric_weight(const std::vector<Rational>& metric, int i) {
  return metric.empty() ? Rational(1) : metric[static_cast<std::size_t>(i)];
}

}  // namespace pbound
