// Outside the exact core: the operations on sparse polynomials only the producer uses (total
// degree, evaluation in doubles, text, Lie derivatives); the checker links mpoly.cpp only.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "exact/mpoly.h"
#include "exact/poly_producer.h"

namespace pbound {

int MPoly::total_degree() const {
  int d = -1;
  for (const auto& [e, c] : terms_) {
    int s = 0;
    for (int k : e) s += k;
    d = std::max(d, s);
  }
  return d;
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
