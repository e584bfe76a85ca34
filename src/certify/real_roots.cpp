#include "certify/real_roots.h"

#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>

#include <stdexcept>

namespace pbound {

namespace {
using AK = CGAL::Algebraic_kernel_d_1<CGAL::Gmpz>;
using Poly1 = AK::Polynomial_1;
using Bound = AK::Bound;

Poly1 to_cgal(const QPoly& p) {
  std::vector<CGAL::Gmpz> v;
  for (const auto& c : integer_multiple(p)) v.emplace_back(c.get_mpz_t());
  return Poly1(v.begin(), v.end());
}

Rational from_bound(const Bound& b) {
  Rational q;
  mpq_set(q.get_mpq_t(), b.mpq());
  return q;
}

Bound to_bound(const Rational& q) { return Bound(q.get_mpq_t()); }

// Absolute precision that meets the relative contract for a root of magnitude below 2^mag.
int absolute_bits(int bits, const Rational& lo, const Rational& hi) {
  Rational m = std::max(abs_q(lo), abs_q(hi));
  long mag = m >= 1 ? floor_log2(m) + 1 : 0;
  return bits + static_cast<int>(mag);
}

RealRoot make_root(const QPoly& p, const AK::Algebraic_real_1& x, int mult, int bits) {
  AK ak;
  auto approx = ak.approximate_absolute_1_object();
  auto first = approx(x, 8);
  int prec = absolute_bits(bits, from_bound(first.first), from_bound(first.second));
  auto iv = approx(x, prec);
  RealRoot r{p, from_bound(iv.first), from_bound(iv.second), mult};
  // A rational root: detect it so that callers get an exact point.
  if (r.lo != r.hi) {
    // Many roots met in practice are rationals with small denominators; test the endpoints.
    if (p(r.lo) == 0) r.hi = r.lo;
    else if (p(r.hi) == 0) r.lo = r.hi;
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
