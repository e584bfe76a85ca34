#include "certify/sphere_sup.h"

#include <stdexcept>

#include "exact/nth_root.h"

namespace pbound {

MonomialSup hemisphere_monomial_sup(const Exponents& e, int q, const std::vector<Rational>& metric) {
  if (!metric.empty() && metric.size() + 1 != e.size()) throw std::logic_error("hemisphere_monomial_sup: metric of the wrong size");
  if (e.empty() || q < 1) throw std::logic_error("hemisphere_monomial_sup: needs the exponent of tau and q >= 1");
  // Integer weights 2q e_i: q a_i for w_i, c for tau; N = their sum.
  std::vector<long> wts;
  for (std::size_t i = 0; i + 1 < e.size(); ++i) wts.push_back(static_cast<long>(q) * e[i]);
  wts.push_back(e.back());
  long N = 0;
  for (long k : wts) N += k;
  MonomialSup s;
  s.root = 2 * q;
  s.power = 1;
  if (N == 0) {  // the constant monomial 1
    s.upper = 1;
    s.exact = true;
    return s;
  }
  for (long k : wts) {
    if (k == 0) continue;  // (0/N)^0 = 1
    Rational base(k, N);
    base.canonicalize();
    Rational pw;
    mpz_pow_ui(pw.get_num_mpz_t(), base.get_num_mpz_t(), static_cast<unsigned long>(k));
    mpz_pow_ui(pw.get_den_mpz_t(), base.get_den_mpz_t(), static_cast<unsigned long>(k));
    pw.canonicalize();
    s.power *= pw;
  }
  for (std::size_t i = 0; i < metric.size(); ++i) {  // prod D_i^(-q a_i)
    if (e[i] == 0 || metric[i] == 1) continue;
    Rational Dinv = 1 / metric[i], pw;
    const unsigned long k = static_cast<unsigned long>(q) * static_cast<unsigned long>(e[i]);
    mpz_pow_ui(pw.get_num_mpz_t(), Dinv.get_num_mpz_t(), k);
    mpz_pow_ui(pw.get_den_mpz_t(), Dinv.get_den_mpz_t(), k);
    pw.canonicalize();
    s.power *= pw;
  }
  s.upper = root_upper(s.power, s.root, 64, &s.exact);  // one pair of integer roots per monomial
  return s;
}

}  // namespace pbound
