#pragma once
// A certificate for a single-input LTI system x' = A x + b u (docs/lti.md): the exact
// reduction of lti_transform.h, then Theorem 1 (Case 1, in z = M x) or Theorem 2 (Case 2, in
// y = M x with the metric D), and the feedback written in the original coordinates x.
// The bounds on U^(j) carry over unchanged: U(t) = nu_c(M x(t)) and M x(t) solves the
// certified system z' = F z + g u whatever the rest of the state does.
#include <optional>
#include <string>
#include <vector>

#include "certify/chain_certificate.h"
#include "certify/lti_transform.h"
#include "certify/skew_certificate.h"

namespace pbound {

struct LtiProblem {
  LtiReduction reduction;
  std::optional<ChainProblem> chain;  // Case 1: the chain of dimension r (R, saturations, lambda)
  std::optional<SkewProblem> skew;    // Case 2: (F, g) with metric D (R, alpha, beta)
};

// The feedback in the original coordinates, as the closed loops of numeric/ take it.
struct LtiFeedback {
  // Case 1: nu(x) = -a_n sigma_n(k_n'x + ... a_1 sigma_1(k_1'x)) with k_i = (k_i^z)' M.
  std::vector<std::vector<Rational>> k;
  // Case 2: nu(x) = -beta (form'x) / (1 + sum_i D_i (M_i x)^2)^alpha, form = M' D g.
  std::vector<Rational> form;
  std::string formula;
};

struct LtiCertificate {
  LtiProblem problem;
  std::optional<ChainCertificate> chain;
  std::optional<SkewCertificate> skew;
  LtiFeedback feedback;
};

LtiCertificate lti_certificate(const LtiProblem& problem);

}  // namespace pbound
