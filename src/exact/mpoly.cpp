#include "exact/mpoly.h"

#include <algorithm>
#include <cmath>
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

int MPoly::total_degree() const {
  int d = -1;
  for (const auto& [e, c] : terms_) {
    int s = 0;
    for (int k : e) s += k;
    d = std::max(d, s);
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

double MPoly::evaluate(const std::vector<double>& v, double beta) const {
  if (static_cast<int>(v.size()) != nvars_) throw std::logic_error("MPoly: point of the wrong dimension");
  double sum = 0;
  for (const auto& [e, c] : terms_) {
    double cb = c.approximate(beta);
    for (std::size_t i = 0; i < e.size(); ++i)
      if (e[i]) cb *= std::pow(v[i], e[i]);
    sum += cb;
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

std::string MPoly::to_string(const std::vector<std::string>& names, const std::string& param) const {
  if (terms_.empty()) return "0";
  std::string out;
  for (const auto& [e, c] : terms_) {
    if (!out.empty()) out += " + ";
    out += "(" + c.to_string(param) + ")";
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (e[i] == 0) continue;
      out += " " + (i < names.size() ? names[i] : "v" + std::to_string(i));
      if (e[i] > 1) out += "^" + std::to_string(e[i]);
    }
  }
  return out;
}

MPoly lie_derivative(const MPoly& P, const std::vector<MPoly>& field) {
  if (static_cast<int>(field.size()) != P.nvars()) throw std::logic_error("lie_derivative: field of the wrong dimension");
  MPoly d(P.nvars());
  for (int i = 0; i < P.nvars(); ++i) {
    MPoly di = P.partial(i);
    if (di.is_zero()) continue;
    d += di * field[static_cast<std::size_t>(i)];
  }
  return d;
}

}  // namespace pbound
