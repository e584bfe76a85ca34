#pragma once
// Feedback laws with exact gains written out for people (reports, exported headers' comments,
// `pbound check`'s account of a checked controller). Text only: no decision reads it.
#include <string>
#include <vector>

#include "exact/rational.h"

namespace pbound {

// "3/2 x1 - x2 + 5 x3" (zero terms dropped, unit coefficients implicit; "0" when all vanish).
std::string linear_form_text(const std::vector<Rational>& c);

// Theorem 1's law: "nu(x) = -a_n sigman(k_n'x + a_{n-1} sigma{n-1}(... + a_1 sigma1(k_1'x)))"
// (a coefficient 1 is not written). Precondition: k and a have the same length >= 1.
std::string nested_saturation_text(const std::vector<std::vector<Rational>>& k, const std::vector<Rational>& a);

// Theorem 2's law in a metric: "nu(x) = -(beta) (form'x) / (1 + D_1 (M_1 x)^2 + ...)^(alpha)".
// Precondition: M and D have the same number of rows.
std::string skew_feedback_text(const Rational& beta, const std::vector<Rational>& form, const std::vector<std::vector<Rational>>& M,
                               const std::vector<Rational>& D, const Rational& alpha);

}  // namespace pbound
