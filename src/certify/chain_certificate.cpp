#include "certify/chain_certificate.h"

#include <algorithm>

#include "exact/bell.h"
#include "exact/input_error.h"

namespace pbound {

namespace {
using nlohmann::json;

std::string pj_id(int j) { return "P[" + std::to_string(j) + "]"; }

std::string idx(const std::string& name, int i, int j) {
  return name + "[" + std::to_string(i) + "," + std::to_string(j) + "]";
}

json poly_json(const QPoly& p) { return p.exact_coefficients(); }

json interval_json(const QInterval& v) { return json::array({exact_string(v.lo), exact_string(v.hi)}); }

json witness_json(const ExtremumWitness& w) {
  switch (w.kind) {
    case ExtremumWitness::Kind::Rational: return {{"kind", "rational"}, {"r", exact_string(w.point)}};
    case ExtremumWitness::Kind::Algebraic:
      return {{"kind", "algebraic"},
              {"polynomial", poly_json(w.root.poly)},
              {"isolating_interval", json::array({exact_string(w.root.lo), exact_string(w.root.hi)})}};
    case ExtremumWitness::Kind::Infinity: return {{"kind", "infinity"}};
  }
  return {};
}

// A constant obtained as `scale` times a certified extremum (scale > 0 keeps the direction).
Constant scaled_constant(ProofLog& log, const std::string& id, const std::string& rule, const std::string& what,
                         const CertifiedExtremum& e, const Rational& scale, std::vector<std::string> cites) {
  Constant c;
  c.name = id;
  c.value = e.bound * scale;
  c.enclosure = {e.enclosure.lo * scale, e.enclosure.hi * scale};
  c.how = std::string(e.exact() ? "exact" : "irrational, rounded safe") + ", attained at " + e.where.describe();
  json data = {{"value", exact_string(c.value)},
               {"exact", e.exact()},
               {"enclosure", interval_json(c.enclosure)},
               {"extremum", exact_string(e.bound)},
               {"extremum_enclosure", interval_json(e.enclosure)},
               {"scale", exact_string(scale)},
               {"witness", witness_json(e.where)}};
  c.fact_id = log.add({id, rule, what + " = " + exact_string(c.value) + " (" + c.how + ")", std::move(cites), data});
  return c;
}

// Size of the exact coefficients: the work of the recursion grows with it (README, Numbers).
constexpr std::size_t kExpansionBitBudget = 32000000;

std::size_t coefficient_bits(const QPoly& p) {
  std::size_t b = 0;
  for (const auto& c : p.coefficients()) b += mpz_sizeinbase(c.get_num_mpz_t(), 2) + mpz_sizeinbase(c.get_den_mpz_t(), 2);
  return b;
}

// -1, 0, 1 as the real algebraic number a is below, equal to, or above b, decided exactly:
// equal when gcd(a.poly, b.poly) vanishes where their isolating intervals overlap, otherwise
// the intervals are narrowed until they separate (distinct algebraic numbers always do).
int compare_roots(RealRoot a, RealRoot b) {
  Rational lo = std::max(a.lo, b.lo), hi = std::min(a.hi, b.hi);
  if (lo <= hi) {
    QPoly g = gcd(a.poly, b.poly);
    if (g.degree() >= 1 && count_roots(g, lo, hi) > 0) return 0;
  }
  for (int bits = 64;; bits *= 2) {
    if (a.hi < b.lo) return -1;
    if (b.hi < a.lo) return 1;
    refine_root(a, bits);
    refine_root(b, bits);
  }
}

bool same_pieces(const Saturation& a, const Saturation& b) {
  if (a.pieces().size() != b.pieces().size()) return false;
  for (std::size_t i = 0; i < a.pieces().size(); ++i) {
    const auto &x = a.pieces()[i], &y = b.pieces()[i];
    if (x.from != y.from || x.to != y.to || x.poly != y.poly) return false;
  }
  return true;
}

// The first level k < i whose saturation has the same pieces as sigma_i, or -1.
int earlier_level_with_same_saturation(const ChainProblem& pr, int i) {
  for (int k = 0; k < i; ++k)
    if (same_pieces(pr.sigma[k], pr.sigma[i])) return k;
  return -1;
}

std::string rat_fact(ProofLog& log, const std::string& id, const std::string& rule, const std::string& what,
                     const Rational& v, std::vector<std::string> cites) {
  return log.add({id, rule, what + " = " + exact_string(v), std::move(cites), json{{"value", exact_string(v)}}});
}
}  // namespace

Rational bound_for_order(const ChainProblem& problem, int j) {
  if (!problem.against_min_R || problem.R.size() < 2) return problem.R[static_cast<std::size_t>(j)];
  return *std::min_element(problem.R.begin() + 1, problem.R.end());
}

std::vector<Rational> default_mu_max(const std::vector<SaturationParams>& sp) {
  const int n = static_cast<int>(sp.size());
  std::vector<Rational> mu(static_cast<std::size_t>(std::max(n - 1, 0)));
  if (n < 2) return mu;
  mu[n - 2] = Rational(2, 5);
  for (int i = n - 3; i >= 0; --i) {
    Rational L_next = scaled_linear_zone(mu[i + 1], sp[i + 1]);
    mu[i] = Rational(5, 12) * L_next;
  }
  return mu;
}

void check_mu_constraints(const std::vector<Rational>& mu, const std::vector<SaturationParams>& sp) {
  const int n = static_cast<int>(sp.size());
  if (static_cast<int>(mu.size()) != n - 1)
    throw InputError("mu_max", "needs n - 1 = " + std::to_string(n - 1) + " entries, got " + std::to_string(mu.size()));
  for (int i = 0; i + 1 < n; ++i) {
    std::string f = "mu_max[" + std::to_string(i) + "] (mu_" + std::to_string(i + 1) + "^max)";
    if (mu[i] <= 0) throw InputError(f, "must be positive");
    if (i == n - 2) {
      if (mu[i] >= Rational(1, 2)) throw InputError(f, "must be < 1/2 (Section 3.1)");
    } else {
      Rational L_next = scaled_linear_zone(mu[i + 1], sp[i + 1]);
      if (mu[i] >= L_next / 2)
        throw InputError(f, "must be < L_{mu_" + std::to_string(i + 2) + "}/2 = " + exact_string(L_next / 2) +
                                " (Section 3.1)");
    }
  }
}

namespace {
// The input, as the first fact of the log.
void log_spec(const ChainProblem& pr, ChainCertificate& cert) {
  ProofLog& log = cert.log;
  const int n = pr.n, p = pr.p;
  {
    json spec = {{"n", n}, {"p", p}, {"against_min_R", pr.against_min_R}};
    std::vector<std::string> R, mu, sat;
    for (const auto& r : pr.R) R.push_back(exact_string(r));
    for (const auto& m : pr.mu_max) mu.push_back(exact_string(m));
    spec["R"] = R;
    spec["mu_max"] = mu;
    spec["mu_max_defaulted"] = pr.mu_max_defaulted;
    if (pr.lambda) spec["lambda"] = exact_string(*pr.lambda);
    json sats = json::array();
    for (const auto& s : pr.sigma) {
      json pieces = json::array();
      for (const auto& pc : s.pieces())
        pieces.push_back({{"from", exact_string(pc.from)},
                          {"to", pc.to ? exact_string(*pc.to) : "inf"},
                          {"coefficients", poly_json(pc.poly)}});
      sats.push_back(pieces);
    }
    spec["saturations"] = sats;
    log.add({"spec", "input", "integrator chain of length " + std::to_string(n) + ", p = " + std::to_string(p), {}, spec});
  }

}

// S(p) membership of every sigma_i (Definition 2), and the mu^max constraints.
void check_saturations(const ChainProblem& pr, ChainCertificate& cert) {
  ProofLog& log = cert.log;
  const int n = pr.n, p = pr.p;
  ChainConstants& K = cert.constants;
  for (int i = 0; i < n; ++i) {
    std::string field = "saturation[" + std::to_string(i) + "]";
    int same = earlier_level_with_same_saturation(pr, i);  // decide a shared saturation once
    Membership m = same >= 0 ? cert.membership[same] : check_membership(pr.sigma[i], p, field);
    std::vector<std::string> ids;
    for (std::size_t c = 0; c < m.checks.size(); ++c)
      ids.push_back(log.add({"sigma" + std::to_string(i + 1) + ".check" + std::to_string(c + 1),
                             "Def. 2 (S(p)): " + m.checks[c].name, m.checks[c].detail, {"spec"}, json::object()}));
    const auto& sp = m.params;
    log.add({"sigma" + std::to_string(i + 1) + ".params", "Def. 2 (S(p)): the 4-tuple",
             "(sigma_max, L, S, alpha) = (" + exact_string(sp.sigma_max) + ", " + exact_string(sp.L) + ", " +
                 exact_string(sp.S) + ", " + exact_string(sp.alpha) + ")",
             ids,
             {{"sigma_max", exact_string(sp.sigma_max)}, {"L", exact_string(sp.L)}, {"S", exact_string(sp.S)},
              {"alpha", exact_string(sp.alpha)}}});
    K.sigma.push_back(sp);
    cert.membership.push_back(m);
  }
  check_mu_constraints(pr.mu_max, K.sigma);

}

// The constants of Section 3.1, each a certified rational with its fact.
void section31_constants(const ChainProblem& pr, ChainCertificate& cert) {
  ProofLog& log = cert.log;
  const int n = pr.n, p = pr.p;
  const Rational& R0 = pr.R[0];
  ChainConstants& K = cert.constants;
  // sigma-bar_{i,a} = max |sigma_i^(a)| (Lemma 2). Levels often share one saturation: its
  // extrema are computed once.
  std::vector<std::vector<CertifiedExtremum>> derivative_extrema;
  for (int i = 0; i < n; ++i) {
    std::vector<Constant> row;
    std::string si = "sigma" + std::to_string(i + 1);
    int same = earlier_level_with_same_saturation(pr, i);
    std::vector<CertifiedExtremum> ext;
    for (int a = 1; a <= p; ++a) ext.push_back(same >= 0 ? derivative_extrema[same][a - 1] : max_abs_derivative(pr.sigma[i], a));
    derivative_extrema.push_back(ext);
    for (int a = 1; a <= p; ++a) {
      const auto& e = ext[a - 1];
      row.push_back(scaled_constant(log, si + ".bar" + std::to_string(a), "Lemma 2: sigma-bar_a = max |sigma^(a)|",
                                    "max_r |" + si + "^(" + std::to_string(a) + ")(r)|", e, Rational(1),
                                    {si + ".params"}));
    }
    K.sigma_bar.push_back(row);
  }

  // The inner saturations mu_i(s) = mu_i^max sigma_i(s L_i / L_mu_i) / sigma_i^max (Section 3.1).
  for (int i = 0; i + 1 < n; ++i) {
    const auto& sp = K.sigma[i];
    std::string mi = "mu" + std::to_string(i + 1);
    Rational L_mu = scaled_linear_zone(pr.mu_max[i], sp);
    Rational S_mu = sp.S * L_mu / sp.L;
    K.L_mu.push_back(L_mu);
    K.S_mu.push_back(S_mu);
    log.add({mi + ".params", "Section 3.1: L_mu_i = mu_i^max L_i alpha_i / sigma_i^max, S_mu_i = S_i L_mu_i / L_i",
             "mu_" + std::to_string(i + 1) + "^max = " + exact_string(pr.mu_max[i]) + ", L = " + exact_string(L_mu) +
                 ", S = " + exact_string(S_mu),
             {"spec", "sigma" + std::to_string(i + 1) + ".params"},
             {{"mu_max", exact_string(pr.mu_max[i])}, {"L", exact_string(L_mu)}, {"S", exact_string(S_mu)}}});
    std::vector<Rational> bars;
    Rational ratio = sp.L / L_mu, ratio_a(1);
    for (int a = 1; a <= p; ++a) {
      ratio_a *= ratio;
      Rational v = pr.mu_max[i] / sp.sigma_max * ratio_a * K.sigma_bar[i][a - 1].value;
      bars.push_back(v);
      rat_fact(log, mi + ".bar" + std::to_string(a),
               "Section 3.1: mu-bar_{i,a} = (mu_i^max / sigma_i^max) (L_i / L_mu_i)^a sigma-bar_{i,a}",
               "max |" + mi + "^(" + std::to_string(a) + ")|", v,
               {mi + ".params", K.sigma_bar[i][a - 1].fact_id});
    }
    K.mu_bar.push_back(bars);
    // b_mu_i = max_{|r| <= S_mu_i + 2 mu_{i-1}^max} |r - mu_i(r)|; with r = t L_mu/L it is
    // (mu_i^max / sigma_i^max) max_{0 <= t <= T} |alpha t - sigma_i(t)|.
    Rational mu_prev = i == 0 ? Rational(0) : pr.mu_max[i - 1];
    Rational T = (S_mu + 2 * mu_prev) * sp.L / L_mu;
    auto gap = max_abs_linear_gap(pr.sigma[i], sp.alpha, T);
    std::vector<std::string> cites = {mi + ".params"};
    if (i > 0) cites.push_back("mu" + std::to_string(i) + ".params");
    K.b_mu.push_back(scaled_constant(log, "b_mu" + std::to_string(i + 1),
                                     "Section 3.1, eq. (si-sig): b_mu_i = max |r - mu_i(r)| over |r| <= S_mu_i + 2 mu_{i-1}^max",
                                     "b_mu_" + std::to_string(i + 1) + " = (" + exact_string(pr.mu_max[i] / sp.sigma_max) +
                                         ") max_{0<=t<=" + exact_string(T) + "} |alpha t - sigma(t)|",
                                     gap, pr.mu_max[i] / sp.sigma_max, cites));
  }

  // The outer level: alpha_tilde, mu-tilde_{n,q}, and Delta of eq. (sn-sig).
  const auto& spn = K.sigma[n - 1];
  std::string sn = "sigma" + std::to_string(n);
  K.alpha_tilde = scaled_linear_zone(R0, spn);
  rat_fact(log, "alpha_tilde", "Section 3.1: alpha-tilde = R_0 L_n alpha_n / sigma_n^max", "alpha-tilde", K.alpha_tilde,
           {"spec", sn + ".params"});
  Rational Lq(1);
  for (int q = 1; q <= p; ++q) {
    Lq *= spn.L;
    Rational v = R0 * K.sigma_bar[n - 1][q - 1].value * Lq / spn.sigma_max;
    K.mu_tilde_n.push_back(v);
    rat_fact(log, "mu_tilde" + std::to_string(q),
             "Section 3.1 (after Assertion 2): mu-bar_{n,q} = mu-tilde_{n,q} / lambda^q, mu-tilde_{n,q} = R_0 sigma-bar_{n,q} L_n^q / sigma_n^max",
             "mu-tilde_{n," + std::to_string(q) + "}", v, {"spec", K.sigma_bar[n - 1][q - 1].fact_id});
  }
  K.Delta = 0;
  if (n >= 2) {
    Rational T = spn.S + 2 * pr.mu_max[n - 2] * spn.L;
    auto lo = min_slope(pr.sigma[n - 1], T);
    auto hi = max_slope(pr.sigma[n - 1]);
    K.b_under = scaled_constant(log, "b_under", "Section 3.1: b-under = min sigma_n(r)/r over 0 < |r| <= S_n + 2 mu_{n-1}^max L_n (rounded down)",
                                "min_{0<r<=" + exact_string(T) + "} " + sn + "(r)/r", lo, Rational(1),
                                {sn + ".params", "mu" + std::to_string(n - 1) + ".params"});
    K.b_over = scaled_constant(log, "b_over", "Section 3.1: b-over = max sigma_n(r)/r over r > 0 (rounded up)",
                               "max_{r>0} " + sn + "(r)/r", hi, Rational(1), {sn + ".params"});
    K.Delta = (K.b_over->value - K.b_under->value) * spn.L * R0 / spn.sigma_max;
    rat_fact(log, "Delta", "Section 3.1: Delta = (b-over - b-under) L_n R_0 / sigma_n^max", "Delta", K.Delta,
             {"b_under", "b_over", "spec"});
  }

}

// Assertion 2 expanded exactly: Y, Z, G and the bound polynomials P_j in s = 1/lambda.
void expand_assertion2(const ChainProblem& pr, ChainCertificate& cert) {
  ProofLog& log = cert.log;
  const int n = pr.n, p = pr.p;
  const Rational& R0 = pr.R[0];
  const ChainConstants& K = cert.constants;
  const auto& spn = K.sigma[n - 1];
  const std::string sn = "sigma" + std::to_string(n);
  // Assertion 2 as polynomials in s = 1/lambda.
  const QPoly s = QPoly::monomial(Rational(1), 1);
  auto& Y = cert.Y;
  auto& Z = cert.Z;
  Y.assign(n, std::vector<QPoly>(p));
  Z.assign(n, std::vector<QPoly>(p));
  cert.P.assign(p, QPoly());
  std::vector<BellRows<QPoly>> bell(n);
  std::size_t expansion_bits = 0;
  for (int j = 1; j <= p; ++j) {
    for (int i = 1; i <= n; ++i) {
      QPoly y;
      std::vector<std::string> cites;
      if (j == 1) {
        if (i == n) {
          y = QPoly::constant(R0);
          cites = {"spec"};
        } else {
          Rational sum_b = pr.mu_max[i - 1];
          cites = {"Delta", "alpha_tilde", "mu" + std::to_string(n - 1) + ".params", "mu" + std::to_string(i) + ".params"};
          for (int l = i + 1; l <= n - 1; ++l) {
            sum_b += K.b_mu[l - 1].value;
            cites.push_back(K.b_mu[l - 1].fact_id);
          }
          y = QPoly::constant(K.Delta * spn.S / spn.L) + s * (2 * K.Delta * pr.mu_max[n - 2] + K.alpha_tilde * sum_b);
          cites.push_back(sn + ".params");
        }
      } else {
        QPoly sum;
        for (int b = i + 1; b <= n; ++b) {
          sum += Y[b - 1][j - 2];
          cites.push_back(idx("Y", b, j - 1));
        }
        y = s * sum * K.alpha_tilde + cert.P[j - 2];
        cites.push_back("alpha_tilde");
        cites.push_back(pj_id(j - 1));
      }
      Y[i - 1][j - 1] = y;
      log.add({idx("Y", i, j), j == 1 ? "Assertion 2: Y_{i,1}" : "Assertion 2: Y_{i,j} = alpha-tilde s sum_{b>i} Y_{b,j-1} + P_{j-1}",
               "|y_" + std::to_string(i) + "^(" + std::to_string(j) + ")| <= " + y.to_string("s") + " on I_" + std::to_string(i),
               cites, {{"s_coefficients", poly_json(y)}}});

      QPoly z = y;
      std::vector<std::string> zc = {idx("Y", i, j)};
      if (i >= 2) {
        for (int a = 1; a <= j; ++a) {
          z += bell[i - 2](j, a) * K.mu_bar[i - 2][a - 1];
          zc.push_back("mu" + std::to_string(i - 1) + ".bar" + std::to_string(a));
        }
        for (int k = 1; k <= j; ++k) zc.push_back(idx("Z", i - 1, k));
      }
      Z[i - 1][j - 1] = z;
      expansion_bits += coefficient_bits(z);
      if (expansion_bits > kExpansionBitBudget)
        throw InputError("p", "the exact expansion of Assertion 2 outgrew its budget of " + std::to_string(kExpansionBitBudget) +
                                  " coefficient bits at Z[" + std::to_string(i) + "," + std::to_string(j) + "] (n = " +
                                  std::to_string(n) + ", p = " + std::to_string(p) + "): lower p or n");
      bell[i - 1].push(z);
      log.add({idx("Z", i, j),
               i == 1 ? "Assertion 2: Z_{1,j} = Y_{1,j}"
                      : "Assertion 2 with Lemma 2: Z_{i,j} = Y_{i,j} + sum_a mu-bar_{i-1,a} B_{j,a}(Z_{i-1,1..j-a+1})",
               "|z_" + std::to_string(i) + "^(" + std::to_string(j) + ")| <= " + z.to_string("s") + " on I_" + std::to_string(i),
               zc, {{"s_coefficients", poly_json(z)}}});
    }
    QPoly P;
    std::vector<std::string> pc;
    for (int q = 1; q <= j; ++q) {
      const QPoly& G = bell[n - 1](j, q);
      std::vector<std::string> gc;
      for (int k = 1; k <= j - q + 1; ++k) gc.push_back(idx("Z", n, k));
      log.add({idx("G", q, j), "Assertion 2: G_{q,j} = B_{j,q}(Z_{n,1..j-q+1})", "G_{" + std::to_string(q) + "," + std::to_string(j) + "} = " + G.to_string("s"), gc,
               {{"s_coefficients", poly_json(G)}}});
      P += G * QPoly::monomial(K.mu_tilde_n[q - 1], q);
      pc.push_back(idx("G", q, j));
      pc.push_back("mu_tilde" + std::to_string(q));
    }
    cert.P[j - 1] = P;
    log.add({pj_id(j), "Assertion 2, P_3(j): sup |U^(j)| <= sum_q G_{q,j} mu-tilde_{n,q} s^q",
             "sup_t |U^(" + std::to_string(j) + ")(t)| <= P_" + std::to_string(j) + "(1/lambda), P_" + std::to_string(j) +
                 "(s) = " + P.to_string("s"),
             pc, {{"s_coefficients", poly_json(P)}}});
  }
  log.add({"amplitude", "Section 3.1: |mu_n| <= mu_n^max = R_0", "sup_t |U(t)| <= R_0 = " + exact_string(R0) + " for every lambda",
           {"spec", sn + ".check" + std::to_string(cert.membership[n - 1].checks.size())},
           {{"R0", exact_string(R0)}}});

}

// The smallest lambda >= 1 with P_j(1/lambda) <= R_j for every j.
void smallest_lambda(const ChainProblem& pr, ChainCertificate& cert) {
  ProofLog& log = cert.log;
  const int p = pr.p;
  // Each P_j has nonnegative coefficients and P_j(0) = 0, so P_j(s) <= R_j
  // exactly on [0, s_j] with s_j the unique positive root of P_j - R_j.
  LambdaMin& lm = cert.lambda_min;
  lm.is_one = true;
  lm.upper = 1;
  std::vector<std::string> lc;
  RealRoot s_min;  // the smallest s_j found so far (its order binds)
  for (int j = 1; j <= p; ++j) {
    lc.push_back(pj_id(j));
    QPoly Q = cert.P[j - 1] - QPoly::constant(bound_for_order(pr, j));
    auto roots = isolate_roots(Q, Rational(0), Rational(1), 60);
    if (roots.empty()) continue;  // P_j(1) < R_j: lambda = 1 suffices for this order
    if (lm.is_one || compare_roots(roots.front(), s_min) < 0) {
      lm.is_one = false;
      lm.binding_order = j;
      s_min = roots.front();
    }
  }
  if (!lm.is_one) {
    const RealRoot& r = s_min;
    lm.upper = r.lo == r.hi ? Rational(1 / r.lo) : parse_rational(decimal_string(1 / r.lo, 15, Rounding::Up));
    lm.upper = std::max(lm.upper, Rational(1));
    lm.exact = RealRoot{r.poly.reversed(r.poly.degree()), 1 / r.hi, 1 / r.lo, r.multiplicity};
  }
  for (int j = 1; j <= p; ++j)
    if (cert.P[j - 1](1 / lm.upper) > bound_for_order(pr, j))
      throw std::logic_error("lambda_min: the rational upper approximation fails order " + std::to_string(j));
  {
    json data = {{"upper", exact_string(lm.upper)}, {"is_one", lm.is_one}, {"binding_order", lm.binding_order}};
    std::string st = "lambda_min = 1 (every inequality holds at lambda = 1)";
    if (!lm.is_one) {
      data["polynomial_in_lambda"] = poly_json(lm.exact.poly);
      data["isolating_interval"] = json::array({exact_string(lm.exact.lo), exact_string(lm.exact.hi)});
      st = "lambda_min is the root of " + lm.exact.poly.to_string("lambda") + " in [" + decimal_string(lm.exact.lo, 16, Rounding::Down) +
           ", " + decimal_string(lm.exact.hi, 16, Rounding::Up) + "] (order " + std::to_string(lm.binding_order) +
           " binds); P_j(1/" + exact_string(lm.upper) + ") <= R_j holds exactly for every j";
    }
    log.add({"lambda_min", "Section 3.1 (choice of lambda): smallest lambda >= 1 with P_j(1/lambda) <= R_j, exact root isolation",
             st, lc, data});
  }

}

// Verdicts at the lambda used, and the feedback in original coordinates.
void verdicts_and_feedback(const ChainProblem& pr, ChainCertificate& cert) {
  ProofLog& log = cert.log;
  const int p = pr.p;
  const LambdaMin& lm = cert.lambda_min;
  const ChainConstants& K = cert.constants;
  const Rational& R0 = pr.R[0];
  cert.lambda_used = pr.lambda ? *pr.lambda : lm.upper;
  for (int j = 1; j <= p; ++j) {
    OrderVerdict v{j, bound_for_order(pr, j), cert.P[j - 1](1 / cert.lambda_used), false};
    v.holds = v.value <= v.R;
    cert.verdicts.push_back(v);
    log.add({"verdict[" + std::to_string(j) + "]", "exact evaluation of P_j at s = 1/lambda",
             "at lambda = " + exact_string(cert.lambda_used) + ": P_" + std::to_string(j) + " = " + exact_string(v.value) +
                 (v.holds ? " <= " : " > ") + exact_string(v.R) + (v.holds ? " (holds)" : " (FAILS)"),
             {pj_id(j)},
             {{"lambda", exact_string(cert.lambda_used)}, {"value", exact_string(v.value)}, {"R", exact_string(v.R)},
              {"holds", v.holds}}});
  }
  cert.feedback = chain_feedback(pr.sigma, K.sigma, pr.mu_max, R0, cert.lambda_used);
}

}  // namespace

ChainCertificate chain_certificate(const ChainProblem& pr) {
  ChainCertificate cert;
  cert.problem = pr;
  log_spec(pr, cert);
  check_saturations(pr, cert);
  section31_constants(pr, cert);
  expand_assertion2(pr, cert);
  smallest_lambda(pr, cert);
  verdicts_and_feedback(pr, cert);
  return cert;
}

}  // namespace pbound
