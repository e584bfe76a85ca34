#pragma once
// The checker's own reading of a skew-symmetric problem (Theorem 2) and its hemisphere field
// (docs/skew-certificate.md), shared by the recursion's rules (check/skew_rules.cpp) and the
// tight-bound rules (check/tight_skew_rules.cpp): built from the spec's A, b, alpha, beta only,
// never from the producer's polynomials.
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "check/checker.h"
#include "exact/linear_algebra.h"
#include "exact/mpoly.h"

namespace pbound::check {

struct SkewSpec {
  int n = 0, p = 0;
  RationalMatrix A;
  std::vector<Rational> b, R;
  Rational alpha;
  std::optional<Rational> beta;
  std::vector<Rational> metric;  // D (empty: the Euclidean norm); docs/lti.md
  Rational weight(int i) const { return metric.empty() ? Rational(1) : metric[static_cast<std::size_t>(i)]; }
};

// n, p, A, b, R, alpha, beta (optional), metric (optional) of a spec fact's data. Throws Mismatch.
SkewSpec read_skew_spec(const nlohmann::json& data);

// Mismatch unless the spec's parameters meet Theorem 2's: R_0..R_p all positive, alpha >= 1/2,
// beta (when given) positive.
void expect_theorem2_parameters(const SkewSpec& s);

// Mismatch unless A'D + DA = 0 (x'DAx = 0), exactly: the hemisphere field rests on it.
void expect_skew_symmetric(const SkewSpec& s);

// Mismatch when the spec has a metric D but the log no LTI reduction before it (lti.reduction,
// whose lti.link checks that D is the reduction's, and whose summary prints the controller with
// D): a skew system of its own is certified in the Euclidean norm, the one its statements name.
void expect_metric_only_from_a_reduction(const SkewSpec& s, const Earlier& E);

// 2 alpha - 1 = m / q in lowest terms (Mismatch when out of range).
void exponents_of(const SkewSpec& s, int& m, int& q);

// The field of docs/skew-certificate.md, built again from the spec (coefficients in Q[beta]):
//   u = -beta (b'w) tau^m,  w' = A w + tau^q u (b - w (b'w)),  tau' = (beta/q) (b'w)^2 tau^(q+1+m).
// Variables w_1..w_n, tau. Precondition: A is skew-symmetric (in D), which the field rests on.
struct Field {
  int q = 1, m = 0;
  MPoly u;
  std::vector<MPoly> f;
};
Field derive_field(const SkewSpec& s);

// The Lie derivative sum_i dP/dv_i f_i of P along the field.
MPoly lie_derivative(const MPoly& P, const Field& F);

}  // namespace pbound::check
