#include "interval/interval_root.h"

#include <cmath>
#include <mpfr.h>
#include <stdexcept>

namespace pbound {

Interval root_interval(const Interval& a, unsigned long k) {
  if (!(a.lo() >= 0)) throw std::domain_error("root_interval: the interval must be nonnegative");
  if (k == 0) throw std::domain_error("root_interval: the order must be at least 1");
  if (k == 1) return a;
  mpfr_t t;
  mpfr_init2(t, 64);
  auto end = [&](double x, mpfr_rnd_t dir) {
    mpfr_set_d(t, x, MPFR_RNDN);  // exact: x is a double
    mpfr_rootn_ui(t, t, k, dir);
    return mpfr_get_d(t, dir);  // rounding the 64-bit end to a double in the same direction
  };
  double lo = end(a.lo(), MPFR_RNDD);
  double hi = std::isinf(a.hi()) ? a.hi() : end(a.hi(), MPFR_RNDU);
  mpfr_clear(t);
  return Interval(lo, hi);
}

}  // namespace pbound
