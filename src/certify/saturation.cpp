#include "certify/saturation.h"

#include "exact/linear_algebra.h"

#include <cmath>

#include "exact/sign_conditions.h"
#include "exact/input_error.h"
#include "exact/isolation_budget.h"
#include "exact/matrix_algebra.h"

namespace pbound {

Saturation::Saturation(std::vector<SaturationPiece> pieces, std::string description)
    : pieces_(std::move(pieces)), description_(std::move(description)) {}

std::size_t Saturation::piece_index(const Rational& abs_r) const {
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    if (!pieces_[i].to || abs_r <= *pieces_[i].to) return i;
  return pieces_.size() - 1;
}

Rational Saturation::operator()(const Rational& r) const {
  Rational a = abs_q(r);
  Rational v = pieces_[piece_index(a)].poly(a);
  return r < 0 ? Rational(-v) : v;
}

std::string Saturation::formula(const std::string& var) const {
  std::string out;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const auto& pc = pieces_[i];
    std::string f;
    if (i == 0 && pc.poly.degree() == 1 && pc.poly.coefficient(0) == 0) {
      Rational a = pc.poly.coefficient(1);
      f = (a == 1 ? "" : exact_string(a) + " ") + var;
    } else if (pc.poly.degree() <= 0) {
      f = exact_string(pc.poly.coefficient(0)) + " sign(" + var + ")";
    } else {
      f = "sign(" + var + ") (" + pc.poly.to_string("|" + var + "|") + ")";
    }
    std::string where;
    if (!pc.to) where = "|" + var + "| >= " + exact_string(pc.from);
    else if (pc.from == 0) where = "|" + var + "| <= " + exact_string(*pc.to);
    else where = exact_string(pc.from) + " <= |" + var + "| <= " + exact_string(*pc.to);
    out += (i ? "; " : "") + f + " if " + where;
  }
  return out;
}

Membership check_membership(const Saturation& sigma, int p, const std::string& field) {
  const auto& P = sigma.pieces();
  auto fail = [&](MembershipCheck check, const std::string& what, const std::string& where,
                  std::optional<Rational> at = std::nullopt, int order = -1) {
    throw MembershipFailure(field, "not in S(" + std::to_string(p) + "): " + what + " fails " + where, check, at, order);
  };
  auto span = [&](std::size_t i) {
    return "on the piece [" + exact_string(P[i].from) + ", " + (P[i].to ? exact_string(*P[i].to) : "inf") + "]";
  };
  Membership m;
  const auto S = MembershipCheck::Structure;
  if (P.empty()) fail(S, "structure", "(no pieces)");
  if (P.front().from != 0) fail(S, "structure", "(the first piece must start at r = 0)", Rational(0));
  for (std::size_t i = 0; i < P.size(); ++i) {
    bool last = i + 1 == P.size();
    if (last != !P[i].to.has_value()) fail(S, "structure", "(only the last piece may, and must, reach infinity)", P[i].from);
    if (!last && *P[i].to <= P[i].from) fail(S, "structure", span(i) + " (empty or reversed)", P[i].from);
    if (!last && P[i + 1].from != *P[i].to)
      fail(S, "structure", "at r = " + exact_string(*P[i].to) + " (pieces must be contiguous)", *P[i].to);
  }

  const QPoly& first = P.front().poly;
  if (!(first.degree() == 1 && first.coefficient(0) == 0 && first.coefficient(1) > 0))
    fail(MembershipCheck::LinearZone, "linear zone (sigma(r) = alpha r near 0, alpha > 0)", span(0), Rational(0));
  const QPoly& tail = P.back().poly;
  if (!(tail.degree() == 0 && tail.coefficient(0) > 0))
    fail(MembershipCheck::SaturationZone, "saturation zone (sigma constant and positive for large r)", span(P.size() - 1),
         P.back().from);
  SaturationParams& sp = m.params;
  sp.alpha = first.coefficient(1);
  sp.sigma_max = tail.coefficient(0);
  std::size_t lin_end = 0;
  while (lin_end + 1 < P.size() && P[lin_end + 1].poly == first) ++lin_end;
  sp.L = *P[lin_end].to;
  std::size_t sat_begin = P.size() - 1;
  while (sat_begin > 0 && P[sat_begin - 1].poly == tail) --sat_begin;
  sp.S = P[sat_begin].from;
  m.linear_end = lin_end;
  m.saturation_begin = sat_begin;

  for (std::size_t i = 0; i + 1 < P.size(); ++i) {
    const Rational& b = *P[i].to;
    BreakpointContact contact{b, {}};
    for (int k = 0; k <= p; ++k) {
      Rational left = P[i].poly.derivative(k)(b), right = P[i + 1].poly.derivative(k)(b);
      if (left != right)
        fail(MembershipCheck::Smoothness, "C^" + std::to_string(p),
             "at the breakpoint r = " + exact_string(b) + ": derivative of order " + std::to_string(k) + " is " +
                 exact_string(left) + " on the left and " + exact_string(right) + " on the right",
             b, k);
      contact.derivatives.push_back(left);
    }
    m.breakpoints.push_back(contact);
  }
  for (std::size_t i = lin_end + 1; i < sat_begin; ++i) {
    if (!positive_on_half_open(P[i].poly, P[i].from, *P[i].to)) fail(MembershipCheck::Sign, "r sigma(r) > 0", span(i), P[i].from);
    QPoly gap = QPoly::constant(sp.sigma_max) - P[i].poly;
    if (!nonnegative_on(gap, P[i].from, *P[i].to)) fail(MembershipCheck::Bound, "|sigma(r)| <= sigma_max", span(i), P[i].from);
    m.transition_pieces.push_back(i);
  }
  return m;
}

Saturation paper_quartic() {
  auto q = [](std::vector<long> c) {
    std::vector<Rational> v;
    for (long x : c) v.emplace_back(x);
    return QPoly(v);
  };
  std::vector<SaturationPiece> pieces = {
      {Rational(0), Rational(1), q({0, 1})},
      {Rational(1), Rational(3, 2), q({-4, 15, -18, 10, -2})},
      {Rational(3, 2), Rational(2), q({50, -120, 108, -42, 6})},
      {Rational(2), std::nullopt, q({2})},
  };
  return Saturation(pieces, "paper_quartic (Section 4.1, S(2) with constants (2, 1, 2, 1))");
}

Saturation hermite_saturation(int p, const Rational& sigma_max, const Rational& L, const Rational& S,
                              const Rational& alpha, const std::string& field) {
  if (p < 0 || p > 30) throw InputError(field + ".p", "must be an integer in [0, 30]");
  if (sigma_max <= 0) throw InputError(field + ".sigma_max", "must be positive");
  if (L <= 0) throw InputError(field + ".L", "must be positive");
  if (alpha <= 0) throw InputError(field + ".alpha", "must be positive");
  if (S <= L) throw InputError(field + ".S", "must exceed L");
  // T(r) = alpha r + g(u), u = (r - L)/(S - L), g(u) = sum_{m=p+1}^{2p+1} d_m u^m: the factor
  // u^(p+1) gives the contact of order p with alpha r at r = L; the p + 1 conditions at u = 1,
  // T(S) = sigma_max, T'(S) = ... = T^(p)(S) = 0, read g(1) = sigma_max - alpha S,
  // g'(1) = -alpha (S - L), g^(k)(1) = 0 for k >= 2. In u the matrix (falling factorials
  // m!/(m-k)!, a confluent Vandermonde system) does not depend on L and S: solving it costs
  // the same for any spec, and only the final change of variable carries their bit sizes.
  const Rational h = S - L;
  const int U = p + 1;
  RationalMatrix M(static_cast<std::size_t>(U), std::vector<Rational>(static_cast<std::size_t>(U)));
  std::vector<Rational> rhs(static_cast<std::size_t>(U));
  rhs[0] = sigma_max - alpha * S;
  if (p >= 1) rhs[1] = -alpha * h;
  for (int k = 0; k <= p; ++k)
    for (int u = 0; u < U; ++u) {
      Rational f(1);
      for (int i = 0; i < k; ++i) f *= (p + 1 + u - i);
      M[k][u] = f;
    }
  std::vector<Rational> tail = solve(M, rhs);  // invertible: a confluent Vandermonde system
  std::vector<Rational> d(static_cast<std::size_t>(2 * p + 2));
  for (int u = 0; u < U; ++u) d[static_cast<std::size_t>(p + 1 + u)] = tail[u];
  QPoly transition = QPoly({Rational(0), alpha}) + QPoly(d).compose_affine(Rational(1 / h), Rational(-L / h));
  std::vector<SaturationPiece> pieces = {
      {Rational(0), L, QPoly({Rational(0), alpha})},
      {L, S, transition},
      {S, std::nullopt, QPoly::constant(sigma_max)},
  };
  return Saturation(pieces, "hermite (p = " + std::to_string(p) + ", sigma_max = " + exact_string(sigma_max) +
                                ", L = " + exact_string(L) + ", S = " + exact_string(S) +
                                ", alpha = " + exact_string(alpha) + ")");
}

void check_saturation_cost(const Saturation& sigma, int p, const std::string& field) {
  const auto& P = sigma.pieces();
  if (P.empty()) return;
  const QPoly line({Rational(0), P.front().poly.coefficient(1)});
  const QPoly top = QPoly::constant(P.back().poly.coefficient(0));
  auto check = [&](const QPoly& q, const std::string& what) {
    if (auto why = isolation_over_budget(q))
      throw InputError(field, "is too large to decide exactly: " + what + ": " + *why +
                                  "; use smaller numbers (fewer digits, a smaller S/L ratio) or a lower order");
  };
  for (std::size_t i = 0; i < P.size(); ++i) {
    const QPoly& q = P[i].poly;
    if (q.degree() < 2) continue;
    std::string piece = "piece " + std::to_string(i + 1);
    for (int a = 0; a <= p + 1 && a <= q.degree(); ++a) check(q.derivative(a), piece + ", derivative " + std::to_string(a));
    check(top - q, piece + " against sigma_max");
    check(line - q, piece + " against the linear zone");
  }
}

namespace {
// The pieces of sigma restricted to [0, T] (T = nullopt: no restriction).
std::vector<SaturationPiece> clipped(const Saturation& sigma, const std::optional<Rational>& T) {
  std::vector<SaturationPiece> out;
  for (const auto& pc : sigma.pieces()) {
    if (T && pc.from > *T) break;
    SaturationPiece c = pc;
    if (T && (!c.to || *c.to > *T)) c.to = *T;
    out.push_back(c);
  }
  return out;
}

template <class F>
CertifiedExtremum over_pieces(const std::vector<SaturationPiece>& pieces, ExtremumKind kind, F piece_fn) {
  std::vector<CertifiedExtremum> parts;
  for (const auto& pc : pieces) parts.push_back(piece_fn(pc));
  return combine_extrema(parts, kind);
}
}  // namespace

CertifiedExtremum max_abs_derivative(const Saturation& sigma, int a) {
  return over_pieces(clipped(sigma, std::nullopt), ExtremumKind::MaxAbs, [&](const SaturationPiece& pc) {
    return piece_extremum(pc.poly.derivative(a), 0, pc.from, pc.to, ExtremumKind::MaxAbs);
  });
}

CertifiedExtremum max_abs_linear_gap(const Saturation& sigma, const Rational& alpha, const Rational& T) {
  QPoly line({Rational(0), alpha});
  return over_pieces(clipped(sigma, T), ExtremumKind::MaxAbs, [&](const SaturationPiece& pc) {
    return piece_extremum(line - pc.poly, 0, pc.from, pc.to, ExtremumKind::MaxAbs);
  });
}

CertifiedExtremum min_slope(const Saturation& sigma, const Rational& T) {
  return over_pieces(clipped(sigma, T), ExtremumKind::Min, [&](const SaturationPiece& pc) {
    return piece_extremum(pc.poly, 1, pc.from, pc.to, ExtremumKind::Min);
  });
}

CertifiedExtremum max_slope(const Saturation& sigma) {
  return over_pieces(clipped(sigma, std::nullopt), ExtremumKind::Max, [&](const SaturationPiece& pc) {
    return piece_extremum(pc.poly, 1, pc.from, pc.to, ExtremumKind::Max);
  });
}

}  // namespace pbound
