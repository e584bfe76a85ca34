// Outside the exact core (exact/rational.cpp): the conversions to doubles, which need MPFR and
// which the checker never makes.
#include <mpfr.h>

#include "exact/rational.h"

namespace pbound {

double nearest_double(const Rational& q) { return rounded_double(q, Rounding::Nearest); }

double rounded_double(const Rational& q, Rounding dir) {
  const mpfr_rnd_t rnd = dir == Rounding::Up ? MPFR_RNDU : dir == Rounding::Down ? MPFR_RNDD : MPFR_RNDN;
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, q.get_mpq_t(), rnd);
  double d = mpfr_get_d(f, rnd);  // exact for normal doubles (f has 53 bits); directed below them
  mpfr_clear(f);
  return d;
}

}  // namespace pbound
