#include "interval/interval.h"

#include <mpfr.h>

#include <boost/numeric/interval/utility.hpp>
#include <boost/numeric/interval/arith2.hpp>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace pbound {

namespace {
using interval_detail::raw;
using interval_detail::wrap;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

Interval Interval::whole() { return Interval(-kInf, kInf); }

void Interval::refuse_ends() { throw std::logic_error("Interval: lower end above upper end (or NaN)"); }

Interval add_slow(const Interval& a, const Interval& b) { return wrap(raw(a) + raw(b)); }
Interval sub_slow(const Interval& a, const Interval& b) { return wrap(raw(a) - raw(b)); }
Interval mul_slow(const Interval& a, const Interval& b) { return wrap(raw(a) * raw(b)); }

Interval Interval::enclose(const Rational& q) {
  double d = q.get_d();  // truncation toward zero; +-inf beyond the double range
  if (std::isinf(d)) return d > 0 ? Interval(std::numeric_limits<double>::max(), kInf)
                                  : Interval(-kInf, -std::numeric_limits<double>::max());
  double lo = d, hi = d;
  int c = cmp(Rational(d), q);
  if (c < 0) hi = std::nextafter(d, kInf);
  if (c > 0) lo = std::nextafter(d, -kInf);
  return Interval(lo, hi);
}

bool Interval::contains(const Rational& q) const {
  if (std::isinf(lo_) && std::isinf(hi_)) return true;
  bool above = std::isinf(lo_) || Rational(lo_) <= q;
  bool below = std::isinf(hi_) || q <= Rational(hi_);
  return above && below;
}


Interval hull(const Interval& a, const Interval& b) {
  return Interval(std::min(a.lo(), b.lo()), std::max(a.hi(), b.hi()));
}

bool intersect(const Interval& a, const Interval& b, Interval& out) {
  double lo = std::max(a.lo(), b.lo()), hi = std::min(a.hi(), b.hi());
  if (lo > hi) return false;
  out = Interval(lo, hi);
  return true;
}

Interval sqrt(const Interval& a) {
  if (a.lo() < 0) throw std::domain_error("Interval sqrt of an interval reaching below 0");
  return wrap(boost::numeric::sqrt(raw(a)));
}

Interval abs(const Interval& a) {
  if (a.lo() >= 0) return a;
  if (a.hi() <= 0) return -a;
  return Interval(0, std::max(-a.lo(), a.hi()));
}

Interval pow_neg_rational(const Interval& g, const Rational& alpha) {
  if (!(g.lo() > 0)) throw std::domain_error("pow_neg_rational: base must be positive");
  if (alpha <= 0) throw std::domain_error("pow_neg_rational: exponent must be positive");
  if (!alpha.get_num().fits_ulong_p() || !alpha.get_den().fits_ulong_p())
    throw std::domain_error("pow_neg_rational: exponent too large");
  unsigned long m = alpha.get_num().get_ui(), q = alpha.get_den().get_ui();
  // g^(-m/q) decreases in g: the lower end comes from g.hi(), the upper end from g.lo().
  // MPFR rounds each step in the stated direction, so the composition is directed too.
  mpfr_t t;
  mpfr_init2(t, 128);
  auto bound = [&](double base, bool upper) {
    mpfr_rnd_t in = upper ? MPFR_RNDD : MPFR_RNDU;  // a smaller root gives a larger reciprocal
    mpfr_rnd_t out = upper ? MPFR_RNDU : MPFR_RNDD;
    mpfr_set_d(t, base, MPFR_RNDN);  // exact: base is a double and 128 >= 53 bits
    mpfr_pow_ui(t, t, m, in);
    mpfr_rootn_ui(t, t, q, in);
    mpfr_ui_div(t, 1, t, out);
    return mpfr_get_d(t, out);
  };
  double lo = std::isinf(g.hi()) ? 0.0 : bound(g.hi(), false);
  double hi = bound(g.lo(), true);
  mpfr_clear(t);
  return Interval(lo, hi);
}

std::string to_string(const Interval& a) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << a.lo() << ", " << a.hi() << "]";
  return s.str();
}

}  // namespace pbound
