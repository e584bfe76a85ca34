#include "exact/real_roots.h"

#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>

#include <stdexcept>

#include "exact/isolation_budget.h"
#include "exact/poly_producer.h"

namespace pbound {

namespace {
using AK = CGAL::Algebraic_kernel_d_1<CGAL::Gmpz>;
using Poly1 = AK::Polynomial_1;
using Bound = AK::Bound;

Poly1 to_cgal(const QPoly& p) {
  std::vector<CGAL::Gmpz> v;
  std::vector<Integer> ints = integer_multiple(p);
  require_isolation_budget(ints);  // before CGAL: its modular gcd may never end (isolation_budget.h)
  for (const auto& c : ints) v.emplace_back(c.get_mpz_t());
  return Poly1(v.begin(), v.end());
}

Rational from_bound(const Bound& b) {
  Rational q;
  mpq_set(q.get_mpq_t(), b.mpq());
  return q;
}

Bound to_bound(const Rational& q) { return Bound(q.get_mpq_t()); }

// The rational with the smallest denominator in [lo, hi] (continued fractions).
Rational simplest_in(const Rational& lo, const Rational& hi) {
  if (lo <= 0 && hi >= 0) return Rational(0);
  if (hi < 0) return Rational(-simplest_in(Rational(-hi), Rational(-lo)));
  Integer fl;
  mpz_fdiv_q(fl.get_mpz_t(), lo.get_num_mpz_t(), lo.get_den_mpz_t());
  if (Rational(fl) == lo) return Rational(fl);
  if (Rational(fl + 1) <= hi) return Rational(fl + 1);
  Rational inner = simplest_in(Rational(1 / (hi - fl)), Rational(1 / (lo - fl)));
  return Rational(fl) + 1 / inner;
}

RealRoot make_root(const QPoly& p, const AK::Algebraic_real_1& x, int mult, int bits) {
  AK ak;
  auto approx = ak.approximate_absolute_1_object();
  // Relative precision: first separate the root from 0 (unless it is 0), then scale the
  // absolute precision by the root's magnitude.
  int prec = 8;
  auto iv = approx(x, prec);
  while (from_bound(iv.first) <= 0 && from_bound(iv.second) >= 0 && p(Rational(0)) != 0) {
    prec *= 2;
    iv = approx(x, prec);
  }
  Rational lo = from_bound(iv.first), hi = from_bound(iv.second);
  if (!(lo <= 0 && hi >= 0)) {
    Rational smallest = std::min(abs_q(lo), abs_q(hi));
    long mag = floor_log2(smallest);  // 2^mag <= |root| (up to the current width)
    int need = std::max(bits - static_cast<int>(mag) + 2, 1);
    iv = approx(x, need);
  } else {
    iv = approx(x, bits);
  }
  RealRoot r{p, from_bound(iv.first), from_bound(iv.second), mult};
  // A rational root is reported as an exact point. Rational roots met in practice have small
  // denominators, and such a root is the simplest rational of its (narrow) isolating interval.
  if (r.lo != r.hi) {
    Rational q = simplest_in(r.lo, r.hi);
    if (p(q) == 0) r.lo = r.hi = q;
  }
  return r;
}
}  // namespace

std::vector<RealRoot> isolate_roots(const QPoly& p, const Rational& a, const Rational& b, int bits) {
  if (p.is_zero()) throw std::invalid_argument("isolate_roots: zero polynomial");
  std::vector<RealRoot> out;
  if (p.degree() == 0) return out;
  AK ak;
  std::vector<std::pair<AK::Algebraic_real_1, AK::Multiplicity_type>> roots;
  ak.solve_1_object()(to_cgal(p), to_bound(a), to_bound(b), std::back_inserter(roots));
  for (auto& [x, m] : roots) out.push_back(make_root(p, x, static_cast<int>(m), bits));
  return out;
}

std::vector<RealRoot> isolate_all_roots(const QPoly& p, int bits) {
  if (p.is_zero()) throw std::invalid_argument("isolate_all_roots: zero polynomial");
  std::vector<RealRoot> out;
  if (p.degree() == 0) return out;
  AK ak;
  std::vector<std::pair<AK::Algebraic_real_1, AK::Multiplicity_type>> roots;
  ak.solve_1_object()(to_cgal(p), std::back_inserter(roots));
  for (auto& [x, m] : roots) out.push_back(make_root(p, x, static_cast<int>(m), bits));
  return out;
}

void refine_root(RealRoot& r, int bits) {
  if (r.lo == r.hi) return;
  auto roots = isolate_roots(r.poly, r.lo, r.hi, bits);
  if (roots.size() != 1) throw std::logic_error("refine_root: interval does not isolate one root");
  r = roots.front();
}

int count_roots(const QPoly& p, const Rational& a, const Rational& b) {
  if (p.is_zero()) throw std::invalid_argument("count_roots: zero polynomial");
  if (p.degree() == 0) return 0;
  AK ak;
  std::vector<std::pair<AK::Algebraic_real_1, AK::Multiplicity_type>> roots;
  ak.solve_1_object()(to_cgal(p), to_bound(a), to_bound(b), std::back_inserter(roots));
  return static_cast<int>(roots.size());
}

}  // namespace pbound
