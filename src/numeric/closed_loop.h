#pragma once
// A closed loop x' = A x + b nu(x) with exact data, and the feedback laws pbound measures.
// The jets (model/jets.h) are computed from this description for any scalar type.
#include <string>
#include <variant>
#include <vector>

#include "certify/chain_feedback.h"
#include "certify/lti_certificate.h"
#include "certify/saturation.h"
#include "certify/skew_problem.h"

namespace pbound {

// nu(x) = -a_n sigma_n(k_n'x + a_{n-1} sigma_{n-1}(... + a_1 sigma_1(k_1'x))), Theorem 1,
// eq. (nested_com_th). Level i has gain row k[i-1], factor a[i-1], saturation sigma[i-1].
struct NestedSaturationLaw {
  std::vector<std::vector<Rational>> k;
  std::vector<Rational> a;
  std::vector<Saturation> sigma;
};

// nu(x) = sum_i c_i sigma_i(k_i'x): a linear combination of saturations, as in [SSY]
// (paper, Remark 1) and -sigma(x_2) for the oscillator (Section 2.3).
struct SaturationSumLaw {
  std::vector<Rational> c;
  std::vector<std::vector<Rational>> k;
  std::vector<Saturation> sigma;
};

// nu(x) = -beta b'x / (1 + |x|^2)^alpha, Theorem 2, eq. (Yfeed), alpha >= 1/2 rational.
// More generally |x|^2 is the quadratic form sum_i weights_i (rows_i' x)^2 (rows empty: the
// coordinates x_i; weights empty: all 1), which the LTI reduction uses for a metric in
// transformed coordinates (certify/lti_transform.h).
struct RationalDecayLaw {
  Rational beta, alpha;
  std::vector<Rational> b;
  std::vector<std::vector<Rational>> rows;
  std::vector<Rational> weights;
};

using FeedbackLaw = std::variant<NestedSaturationLaw, SaturationSumLaw, RationalDecayLaw>;

struct ClosedLoop {
  int n = 0;
  int p = 0;  // the orders of interest are 1..p; the feedback is C^p
  RationalMatrix A;
  std::vector<Rational> b;
  FeedbackLaw law;
  std::string description;  // the law as a formula, for reports
};

// The chain x_i' = x_{i+1}, x_n' = u with the feedback of Theorem 1.
ClosedLoop chain_closed_loop(const ChainFeedback& f, int p);
// x' = A x + b u with nu = -beta b'x/(1+|x|^2)^alpha.
// With a metric D (skew_problem.h): nu = -beta b'D x/(1+|x|_D^2)^alpha.
ClosedLoop skew_closed_loop(const SkewProblem& pr, const Rational& beta);
// The original x' = A x + b u of an LTI certificate with its feedback nu(x) = nu_c(M x).
ClosedLoop lti_closed_loop(const LtiCertificate& cert);

}  // namespace pbound
