#include "exact/algebraic.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pbound {

int compare(RealRoot a, RealRoot b) {
  Rational lo = std::max(a.lo, b.lo), hi = std::min(a.hi, b.hi);
  if (lo <= hi) {
    QPoly g = gcd(a.poly, b.poly);
    if (g.degree() >= 1 && count_roots(g, lo, hi) > 0) return 0;
  }
  for (int bits = 64;; bits *= 2) {
    if (a.hi < b.lo) return -1;
    if (b.hi < a.lo) return 1;
    refine_root(a, bits);
    refine_root(b, bits);
  }
}

namespace {
void check_premise(const QPoly& Q, std::size_t k) {
  if (!(Q.coefficient(0) < 0))
    throw std::domain_error("constraint " + std::to_string(k) + ": Q(0) = " + exact_string(Q.coefficient(0)) + " is not negative");
  for (int d = 1; d <= Q.degree(); ++d)
    if (Q.coefficient(d) < 0)
      throw std::domain_error("constraint " + std::to_string(k) + ": coefficient of degree " + std::to_string(d) +
                              " is negative, so the inequality need not be monotone");
}

// The unique positive root of a constraint that satisfies the premise and is not constant,
// isolated in (0, hi] with hi the cap when Q(cap) > 0, else the first power of 2 where Q > 0.
RealRoot positive_root(const QPoly& Q, const std::optional<Rational>& cap, int bits) {
  Rational hi = cap ? *cap : Rational(1);
  while (Q(hi) <= 0) hi *= 2;
  auto roots = isolate_roots(Q, Rational(0), hi, bits);
  if (roots.size() != 1) throw std::logic_error("largest_admissible: a monotone constraint must have one positive root");
  return roots.front();
}
}  // namespace

AdmissibleThreshold largest_admissible(const std::vector<QPoly>& constraints, const std::optional<Rational>& cap,
                                       const std::function<Rational(const RealRoot&)>& pick, int bits) {
  AdmissibleThreshold out;
  out.capped = true;
  out.roots.assign(constraints.size(), std::nullopt);
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    const QPoly& Q = constraints[k];
    check_premise(Q, k);
    if (Q.degree() == 0) continue;
    if (cap && Q(*cap) <= 0) continue;  // t_k >= cap
    RealRoot r = positive_root(Q, cap, bits);
    out.roots[k] = r;
    if (out.capped || compare(r, out.root) < 0) {
      out.capped = false;
      out.binding = static_cast<int>(k);
      out.root = r;
    }
  }
  if (out.capped) {
    if (!cap) throw std::logic_error("largest_admissible: no constraint binds and no cap was given");
    out.safe = *cap;
  } else {
    out.safe = pick(out.root);
    // The binding Q is increasing on t >= 0: Q(safe) <= 0 iff safe <= t*.
    bool at_or_below = constraints[static_cast<std::size_t>(out.binding)](out.safe) <= 0;
    if (!(out.safe > 0) || !at_or_below)
      throw std::logic_error("largest_admissible: the proposed rational " + exact_string(out.safe) + " is not in (0, t*]");
  }
  for (std::size_t k = 0; k < constraints.size(); ++k)
    if (constraints[k](out.safe) > 0)
      throw std::logic_error("largest_admissible: constraint " + std::to_string(k) + " fails at " + exact_string(out.safe));
  return out;
}

}  // namespace pbound
