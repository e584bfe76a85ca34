// Re-derivation of the LTI reduction (docs/lti.md, the paper's Section 2.1): the facts that make
// the chain or skew certificate that follows a certificate of the original system x' = A x + b u.
#include <optional>

#include "check/checker.h"
#include "check/hurwitz.h"
#include "check/read_exact.h"
#include "exact/linear_algebra.h"

namespace pbound::check {

namespace {
using nlohmann::json;

RationalMatrix mul(const RationalMatrix& X, const RationalMatrix& Y) {
  RationalMatrix Z(X.size(), std::vector<Rational>(Y.empty() ? 0 : Y[0].size()));
  for (std::size_t i = 0; i < X.size(); ++i)
    for (std::size_t k = 0; k < Y.size(); ++k)
      for (std::size_t j = 0; j < Z[i].size(); ++j) Z[i][j] += X[i][k] * Y[k][j];
  return Z;
}

std::vector<Rational> mul(const RationalMatrix& X, const std::vector<Rational>& v) {
  std::vector<Rational> y(X.size());
  for (std::size_t i = 0; i < X.size(); ++i)
    for (std::size_t k = 0; k < v.size(); ++k) y[i] += X[i][k] * v[k];
  return y;
}

// det(s I - A) by the Faddeev-LeVerrier recurrence (exact over Q).
QPoly characteristic(const RationalMatrix& A) {
  const std::size_t n = A.size();
  std::vector<Rational> c(n + 1);
  c[n] = 1;
  RationalMatrix Mk(n, std::vector<Rational>(n));  // M_0 = 0
  for (std::size_t k = 1; k <= n; ++k) {
    RationalMatrix AM = mul(A, Mk);
    for (std::size_t i = 0; i < n; ++i) AM[i][i] += c[n - k + 1];
    Mk = AM;  // M_k = A M_{k-1} + c_{n-k+1} I
    RationalMatrix AMk = mul(A, Mk);
    Rational tr;
    for (std::size_t i = 0; i < n; ++i) tr += AMk[i][i];
    c[n - k] = -tr / Rational(static_cast<long>(k));
  }
  return QPoly(c);
}

QPoly mirrored(const QPoly& p) {  // p(-s)
  std::vector<Rational> c = p.coefficients();
  for (std::size_t k = 1; k < c.size(); k += 2) c[k] = -c[k];
  return QPoly(c);
}

// Every root of p lies on the imaginary axis: p(s) = s^k h(s^2) up to the sign symmetry
// p(-s) = +-p(s), and h has all its roots real and <= 0: its square-free part (the same roots,
// once each) has as many distinct roots in (-inf, 0] as its degree.
bool roots_on_imaginary_axis(const QPoly& p) {
  QPoly m = mirrored(p);
  if (!(m == p || m == p * Rational(-1))) return false;
  std::vector<Rational> c = p.coefficients();
  std::size_t k = 0;
  while (k < c.size() && c[k] == 0) ++k;
  std::vector<Rational> h;
  for (std::size_t i = k; i < c.size(); i += 2) h.push_back(c[i]);
  QPoly H(h);
  if (H.degree() <= 0) return true;
  const QPoly sf = square_free_part(H);
  return roots_in_open(sf, std::nullopt, Rational(0)) + (sf(Rational(0)) == 0 ? 1 : 0) == sf.degree();
}

struct LtiSystem {
  RationalMatrix A;
  std::vector<Rational> b;
};

LtiSystem read_system(const Fact& f) {
  LtiSystem s;
  s.b = rationals(f.data, "b");
  expect(!s.b.empty(), "b must not be empty");
  s.A = matrix(f.data, "A", s.b.size(), s.b.size());
  return s;
}

void spec_rule(const Fact& f, const Earlier&) { read_system(f); }

void reduction_rule(const Fact& f, const Earlier& E) {
  LtiSystem sys = read_system(E.cited(f, "lti_spec", "lti.spec"));
  const std::size_t n = sys.b.size();
  const json& d = f.data;
  QPoly chi = poly(d, "chi"), critical = poly(d, "critical"), stable = poly(d, "stable");
  expect_equal(chi, characteristic(sys.A), "chi_A");
  expect_equal(critical * stable, chi, "critical * stable");
  expect(hurwitz(stable), "the stable factor has a root with Re >= 0");
  expect(roots_on_imaginary_axis(critical), "the critical factor has a root off the imaginary axis");
  const std::size_t r = static_cast<std::size_t>(critical.degree());
  expect(r >= 1 && r <= n, "the critical part must have dimension 1..n");
  RationalMatrix Pi = matrix(d, "Pi", r, n), A2 = matrix(d, "A2", r, r), T = matrix(d, "T", r, r), M = matrix(d, "M", r, n),
                 F = matrix(d, "F", r, r);
  std::vector<Rational> B2 = rationals(d, "B2"), g = rationals(d, "g");
  expect(B2.size() == r && g.size() == r, "B2 and g must have r entries");
  // x2 = Pi x follows the critical part alone, and the rest of the state is the stable factor's.
  expect(mul(Pi, sys.A) == mul(A2, Pi), "Pi A differs from A2 Pi");
  expect(mul(Pi, sys.b) == B2, "Pi b differs from B2");
  expect(rank(Pi) == static_cast<int>(r), "Pi does not have rank r");
  expect_equal(characteristic(A2), critical, "chi_A2");
  expect(rank(kalman_matrix(A2, B2)) == static_cast<int>(r), "(A2, B2) is not controllable");
  // z = M x = T x2 solves z' = F z + g u.
  expect(rank(T) == static_cast<int>(r), "T is not invertible");
  expect(M == mul(T, Pi), "M differs from T Pi");
  expect(mul(F, T) == mul(T, A2), "F T differs from T A2");
  expect(mul(T, B2) == g, "T B2 differs from g");
  const json& kind = field(d, "case");
  expect(kind.is_string(), "\"case\" must be a string");
  if (kind == "integrator_chain") {
    expect(!d.contains("D"), "a Case 1 reduction has no metric D");
    for (std::size_t i = 0; i < r; ++i) {
      for (std::size_t j = 0; j < r; ++j) expect(F[i][j] == (j == i + 1 ? 1 : 0), "F is not the Jordan block J_r");
      expect(g[i] == (i + 1 == r ? 1 : 0), "g is not e_r");
    }
  } else if (kind == "skew_symmetric") {
    std::vector<Rational> D = rationals(d, "D");
    expect(D.size() == r, "D must have r entries");
    for (const auto& w : D) expect(w > 0, "D is not positive definite");
    for (std::size_t i = 0; i < r; ++i)
      for (std::size_t j = 0; j < r; ++j) expect(D[i] * F[i][j] == -D[j] * F[j][i], "F'D + D F is not 0");
    QPoly dc = critical.derivative();
    expect(gcd(critical, dc).degree() == 0, "a critical eigenvalue is repeated");
  } else {
    throw Mismatch("\"case\" must be integrator_chain or skew_symmetric");
  }
}

// The certified system's problem statement: the one fact besides the reduction that the link
// cites (the recursion's "spec", or the tight "tight.spec" / "tight.skew.spec").
const Fact& linked_spec(const Fact& link, const Earlier& E) {
  const Fact* spec = nullptr;
  for (const auto& id : link.cites) {
    if (id == "lti_reduction") continue;
    expect(spec == nullptr, "must cite the reduction and one problem statement only");
    spec = &E.cited(link, id);
  }
  expect(spec != nullptr, "cites no problem statement");
  return *spec;
}

void link_rule(const Fact& f, const Earlier& E) {
  const Fact& red = E.cited(f, "lti_reduction", "lti.reduction");
  const Fact& spec = linked_spec(f, E);
  const json& d = red.data;
  const std::size_t r = rationals(d, "g").size();
  RationalMatrix F = matrix(d, "F", r, r);
  if (field(d, "case") == "integrator_chain") {
    // Both chain families fix the system to J_n, e_n; the reduction proved F = J_r, g = e_r.
    expect((spec.rule == "chain.spec" || spec.rule == "tight.spec") && integer(spec.data, "n") == static_cast<int>(r),
           "the chain certificate is not of length r");
    if (spec.rule == "tight.spec")
      expect(field(spec.data, "system") == "integrator_chain", "the tight certificate is not an integrator chain's");
  } else {
    expect(spec.rule == "skew.spec" || spec.rule == "tight.skew.spec", "the certificate after a Case 2 reduction must be a skew one");
    const std::size_t n = static_cast<std::size_t>(integer(spec.data, "n"));
    expect(n == r, "the skew system is not of dimension r");
    expect(matrix(spec.data, "A", n, n) == F, "the skew system's A is not the reduction's F");
    expect(rationals(spec.data, "b") == rationals(d, "g"), "the skew system's b is not the reduction's g");
    // Both skew families read the metric (absent: D = I) and check A'D + DA = 0 in it.
    const std::vector<Rational> D = rationals(d, "D");
    const std::vector<Rational> metric = spec.data.contains("metric") ? rationals(spec.data, "metric") : std::vector<Rational>(n, Rational(1));
    expect(metric == D, "the skew system's metric is not the reduction's D");
  }
}

// The feedback the user deploys, nu(x) = nu_c(M x), re-derived: Case 1, k_i (in x) = k_i^z' M
// with k^z, a Theorem 1's gains of the certified chain (derived by the checker from its spec);
// Case 2, form = M' D g with the certified beta and alpha (the denominator's M and D are the
// reduction's).
void feedback_rule(const Fact& f, const Earlier& E) {
  const Fact& red = E.cited(f, "lti_reduction", "lti.reduction");
  const Fact& spec = linked_spec(E.cited(f, "lti_link", "lti.link"), E);
  const json& d = red.data;
  const std::size_t r = rationals(d, "g").size(), n = rationals(E.cited(red, "lti_spec", "lti.spec").data, "b").size();
  const RationalMatrix M = matrix(d, "M", r, n);
  const std::string kind = field(d, "case").get<std::string>();
  expect(field(f.data, "case") == kind, "the case differs from the reduction's");
  if (kind == "integrator_chain") {
    expect(!f.data.contains("beta") && !f.data.contains("alpha") && !f.data.contains("form"), "a chain feedback has k and a only");
    ChainGains g;
    if (spec.rule == "tight.spec") {  // its gains were checked to be Theorem 1's
      for (const auto& row : field(spec.data, "k")) g.k.push_back(rationals(json{{"row", row}}, "row"));
      g.a = rationals(spec.data, "a");
    } else {
      g = recursion_chain_gains(E);
    }
    RationalMatrix kx;
    for (const auto& kz : g.k) {
      std::vector<Rational> row(n);
      for (std::size_t c = 0; c < n; ++c)
        for (std::size_t i = 0; i < r; ++i) row[c] += kz[i] * M[i][c];
      kx.push_back(row);
    }
    expect(matrix(f.data, "k", r, n) == kx, "the gains k_i in x are not k_i^z' M");
    expect(rationals(f.data, "a") == g.a, "the a_i are not the certified chain's");
  } else {
    expect(!f.data.contains("k") && !f.data.contains("a"), "a skew feedback has beta, alpha and form only");
    std::optional<Rational> beta;
    if (spec.data.contains("beta")) beta = rational(spec.data, "beta");
    if (!beta) {
      const Fact& bm = E.get("beta_max");
      expect(bm.rule == "skew.beta_max", "the fact beta_max is not a skew.beta_max");
      beta = rational(bm.data, "lower");
    }
    expect_equal(rational(f.data, "beta"), *beta, "beta");
    expect_equal(rational(f.data, "alpha"), rational(spec.data, "alpha"), "alpha");
    const std::vector<Rational> D = rationals(d, "D"), g = rationals(d, "g");
    std::vector<Rational> form(n);
    for (std::size_t c = 0; c < n; ++c)
      for (std::size_t i = 0; i < r; ++i) form[c] += M[i][c] * D[i] * g[i];
    expect(rationals(f.data, "form") == form, "form is not M' D g");
  }
}
}  // namespace

RuleCheckers lti_rule_checkers() {
  return {{"lti.spec", spec_rule}, {"lti.reduction", reduction_rule}, {"lti.link", link_rule}, {"lti.feedback", feedback_rule}};
}

}  // namespace pbound::check
