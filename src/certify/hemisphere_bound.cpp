#include "certify/hemisphere_bound.h"

#include <map>

#include "certify/skew_problem.h"
#include "certify/sphere_sup.h"

namespace pbound {

namespace {
void add(RationalTerms& P, const Exponents& e, const Rational& c) {
  if (c == 0) return;
  Rational& slot = P[e];
  slot += c;
  if (slot == 0) P.erase(e);
}

long weighted_degree(const Exponents& e, int q) {
  long d = e.back();
  for (std::size_t i = 0; i + 1 < e.size(); ++i) d += static_cast<long>(q) * e[i];
  return d;
}

// (sum D_i w_i^2 + tau^(2q))^r expanded, n = number of w variables.
RationalTerms sphere_power(int n, int q, int r, const std::vector<Rational>& metric) {
  RationalTerms out{{Exponents(static_cast<std::size_t>(n + 1), 0), Rational(1)}};
  for (int step = 0; step < r; ++step) {
    RationalTerms next;
    for (const auto& [e, c] : out) {
      for (int i = 0; i <= n; ++i) {
        Exponents f = e;
        f[static_cast<std::size_t>(i)] += i < n ? 2 : 2 * q;
        add(next, f, i < n ? c * metric_weight(metric, i) : c);
      }
    }
    out.swap(next);
  }
  return out;
}
}  // namespace

Rational monomial_bound(const RationalTerms& P, int q, const std::vector<Rational>& metric) {
  Rational sum;
  for (const auto& [e, c] : P) sum += abs_q(c) * hemisphere_monomial_sup(e, q, metric).upper;
  return sum;
}

RationalTerms homogenize_on_hemisphere(const RationalTerms& P, int q, const std::vector<Rational>& metric) {
  if (P.empty()) return P;
  const int n = static_cast<int>(P.begin()->first.size()) - 1;
  const long period = 2L * q;
  std::map<long, long> top;  // class (d mod 2q) -> largest d
  for (const auto& kv : P) {
    long d = weighted_degree(kv.first, q);
    long cls = d % period;
    auto it = top.find(cls);
    if (it == top.end() || it->second < d) top[cls] = d;
  }
  std::map<int, RationalTerms> powers;
  RationalTerms out;
  for (const auto& [e, c] : P) {
    long d = weighted_degree(e, q);
    int r = static_cast<int>((top[d % period] - d) / period);
    auto it = powers.find(r);
    if (it == powers.end()) it = powers.emplace(r, sphere_power(n, q, r, metric)).first;
    for (const auto& [f, cf] : it->second) {
      Exponents g = e;
      for (std::size_t i = 0; i < g.size(); ++i) g[i] += f[i];
      add(out, g, c * cf);
    }
  }
  return out;
}

HemisphereBound hemisphere_sup_bound(const RationalTerms& P, int q, const std::vector<Rational>& metric) {
  HemisphereBound best{monomial_bound(P, q, metric), "monomial", P};
  RationalTerms H = homogenize_on_hemisphere(P, q, metric);
  if (H != P) {
    Rational h = monomial_bound(H, q, metric);
    if (h < best.upper) best = {h, "homogenized", H};
  }
  return best;
}

RationalTerms beta_coefficient(const MPoly& P, int k) {
  RationalTerms out;
  for (const auto& [e, c] : P.terms()) add(out, e, c.coefficient(k));
  return out;
}

}  // namespace pbound
