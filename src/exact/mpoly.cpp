// The exact core's sparse polynomials (what the checker uses); degrees, doubles, text and Lie
// derivatives are in mpoly_producer.cpp, outside the core.
#include "exact/mpoly.h"

#include <algorithm>
#include <stdexcept>

namespace pbound {

MPoly MPoly::constant(int nvars, const QPoly& c) { return term(nvars, Exponents(static_cast<std::size_t>(nvars), 0), c); }

MPoly MPoly::variable(int nvars, int i) {
  Exponents e(static_cast<std::size_t>(nvars), 0);
  e.at(static_cast<std::size_t>(i)) = 1;
  return term(nvars, e, QPoly(1));
}

MPoly MPoly::term(int nvars, const Exponents& e, const QPoly& c) {
  if (static_cast<int>(e.size()) != nvars) throw std::logic_error("MPoly::term: exponent vector of the wrong length");
  MPoly p(nvars);
  p.add_term(e, c);
  return p;
}

void MPoly::add_term(const Exponents& e, const QPoly& c) {
  if (c.is_zero()) return;
  auto it = terms_.find(e);
  if (it == terms_.end()) {
    terms_.emplace(e, c);
    return;
  }
  it->second += c;
  if (it->second.is_zero()) terms_.erase(it);
}

MPoly MPoly::partial(int i) const {
  MPoly d(nvars_);
  for (const auto& [e, c] : terms_) {
    int k = e.at(static_cast<std::size_t>(i));
    if (k == 0) continue;
    Exponents f = e;
    --f[static_cast<std::size_t>(i)];
    d.add_term(f, c * Rational(k));
  }
  return d;
}

int MPoly::beta_degree() const {
  int d = -1;
  for (const auto& kv : terms_) d = std::max(d, kv.second.degree());
  return d;
}

Rational MPoly::operator()(const std::vector<Rational>& v, const Rational& beta) const {
  if (static_cast<int>(v.size()) != nvars_) throw std::logic_error("MPoly: point of the wrong dimension");
  Rational sum;
  for (const auto& [e, c] : terms_) {
    Rational t = c(beta);
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (e[i] == 0) continue;
      Rational pw;
      mpz_pow_ui(pw.get_num_mpz_t(), v[i].get_num_mpz_t(), static_cast<unsigned long>(e[i]));
      mpz_pow_ui(pw.get_den_mpz_t(), v[i].get_den_mpz_t(), static_cast<unsigned long>(e[i]));
      pw.canonicalize();
      t *= pw;
    }
    sum += t;
  }
  return sum;
}

MPoly& MPoly::operator+=(const MPoly& o) {
  if (o.nvars_ != nvars_) throw std::logic_error("MPoly: adding polynomials in different variables");
  for (const auto& [e, c] : o.terms_) add_term(e, c);
  return *this;
}

MPoly& MPoly::operator-=(const MPoly& o) {
  if (o.nvars_ != nvars_) throw std::logic_error("MPoly: subtracting polynomials in different variables");
  for (const auto& [e, c] : o.terms_) add_term(e, c * Rational(-1));
  return *this;
}

MPoly& MPoly::operator*=(const QPoly& c) {
  if (c.is_zero()) {
    terms_.clear();
    return *this;
  }
  for (auto& kv : terms_) kv.second *= c;
  return *this;
}

MPoly operator*(const MPoly& a, const MPoly& b) {
  if (a.nvars_ != b.nvars_) throw std::logic_error("MPoly: multiplying polynomials in different variables");
  MPoly r(a.nvars_);
  Exponents e(static_cast<std::size_t>(a.nvars_));
  for (const auto& [ea, ca] : a.terms_)
    for (const auto& [eb, cb] : b.terms_) {
      for (std::size_t i = 0; i < e.size(); ++i) e[i] = ea[i] + eb[i];
      r.add_term(e, ca * cb);
    }
  return r;
}

}  // namespace pbound
