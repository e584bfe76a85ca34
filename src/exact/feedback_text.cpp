#include "exact/feedback_text.h"

namespace pbound {

std::string linear_form_text(const std::vector<Rational>& c) {
  std::string out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] == 0) continue;
    Rational a = abs_q(c[i]);
    out += out.empty() ? (c[i] < 0 ? "-" : "") : (c[i] < 0 ? " - " : " + ");
    out += (a == 1 ? "" : exact_string(a) + " ") + "x" + std::to_string(i + 1);
  }
  return out.empty() ? "0" : out;
}

std::string nested_saturation_text(const std::vector<std::vector<Rational>>& k, const std::vector<Rational>& a) {
  std::string inner;
  for (std::size_t i = 0; i < k.size(); ++i) {
    std::string arg = linear_form_text(k[i]) + (inner.empty() ? "" : " + " + inner);
    std::string coef = a[i] == 1 ? "" : exact_string(a[i]) + " ";
    inner = coef + "sigma" + std::to_string(i + 1) + "(" + arg + ")";
  }
  return "nu(x) = -" + inner;
}

std::string skew_feedback_text(const Rational& beta, const std::vector<Rational>& form, const std::vector<std::vector<Rational>>& M,
                               const std::vector<Rational>& D, const Rational& alpha) {
  std::string G = "1";
  for (std::size_t i = 0; i < M.size(); ++i) G += " + " + exact_string(D[i]) + " (" + linear_form_text(M[i]) + ")^2";
  return "nu(x) = -(" + exact_string(beta) + ") (" + linear_form_text(form) + ") / (" + G + ")^(" + exact_string(alpha) + ")";
}

}  // namespace pbound
