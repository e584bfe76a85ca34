#pragma once
// Real algebraic numbers (RealRoot: a polynomial and an isolating interval) compared exactly,
// and the one routine that turns monotone polynomial inequalities into an exact threshold
// (lambda_min of Theorem 1 and beta_max of Theorem 2 both come from it).
#include <functional>
#include <optional>
#include <vector>

#include "exact/real_roots.h"

namespace pbound {

// -1, 0, 1 as a is below, equal to or above b, decided exactly: equal when gcd(a.poly, b.poly)
// has a root where the isolating intervals overlap, otherwise the intervals are refined until
// they separate (distinct algebraic numbers always do).
int compare(RealRoot a, RealRoot b);

// Constraints Q_k(t) <= 0 for t >= 0, each with Q_k(0) < 0 and Q_k - Q_k(0) a nonzero
// polynomial with nonnegative coefficients (so Q_k is strictly increasing on t >= 0 and the
// admissible set of each is [0, t_k], t_k its unique positive root). The admissible set of all
// is [0, t*] with t* = min_k t_k, capped at `cap` when given.
struct AdmissibleThreshold {
  bool capped = false;     // every constraint holds on [0, cap]: t* >= cap (binding = -1)
  int binding = -1;        // the index k with t_k = t* (the smallest such k on ties)
  RealRoot root;           // t* (when !capped)
  Rational safe;           // a rational 0 < safe <= t* (cap when capped) at which every constraint holds exactly
  std::vector<std::optional<RealRoot>> roots;  // [k]: t_k, or nullopt when constraint k is constant or holds on [0, cap]
};

// `pick` proposes a rational at or below t* from the isolated root (e.g. a decimal rounded
// down); the routine checks exactly that it is positive, at most t* and admissible for every
// constraint, and throws std::logic_error otherwise. Constraints that are constant and
// negative never bind and are skipped. Throws std::domain_error naming the constraint whose
// premise (Q(0) < 0, nonnegative coefficients above degree 0) fails.
// Each root is isolated to `bits` of relative precision (isolate_roots).
AdmissibleThreshold largest_admissible(const std::vector<QPoly>& constraints, const std::optional<Rational>& cap,
                                       const std::function<Rational(const RealRoot&)>& pick, int bits = 64);

}  // namespace pbound
