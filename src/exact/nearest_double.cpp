// Outside the exact core (exact/rational.cpp): the one conversion that needs MPFR, which the
// checker never makes.
#include <mpfr.h>

#include "exact/rational.h"

namespace pbound {

double nearest_double(const Rational& q) {
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDN);
  double d = mpfr_get_d(f, MPFR_RNDN);  // exact: f has 53 bits
  mpfr_clear(f);
  return d;
}

}  // namespace pbound
