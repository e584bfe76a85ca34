#include "exact/extremum.h"
#include "exact/rational_convert.h"

#include <stdexcept>

namespace pbound {

namespace {
constexpr int kValueBits = 66;  // enclosure width, leaving 2 bits for the final rounding

// Value of P/r^e over the isolating interval of a root, narrowed until relatively tight.
QInterval value_at_root(const QPoly& P, int e, RealRoot& root) {
  for (int bits = 80;; bits *= 2) {
    refine_root(root, bits);
    QInterval v = range_enclosure(P, root.lo, root.hi);
    if (e == 1) v = v / QInterval{root.lo, root.hi};
    if (relatively_narrow(v, kValueBits) || root.lo == root.hi) return v;
    // A value that is exactly zero never becomes relatively narrow; accept an absolute width.
    if (bits > 4096) return v;
  }
}

QInterval value_at(const QPoly& P, int e, const Rational& x) {
  Rational v = P(x);
  if (e == 1) v /= x;
  return QInterval::point(v);
}

// Is candidate a preferable as the witness? The witness must reach the combined enclosure's
// near end (the max of the lower ends for a max, the min of the upper ends for a min), so the
// candidate whose near end is best is the one that proves it.
bool better(const QInterval& a, const QInterval& b, ExtremumKind kind) {
  if (kind == ExtremumKind::Min) return a.hi < b.hi;
  return a.lo > b.lo;
}

// Is candidate a's value proven at least as good as b's (so a attains the extremum of the two)?
bool dominates(const QInterval& a, const QInterval& b, ExtremumKind kind) {
  if (kind == ExtremumKind::Min) return a.hi <= b.lo;
  return a.lo >= b.hi;
}
}  // namespace

std::string ExtremumWitness::describe() const {
  switch (kind) {
    case Kind::Rational: return "r = " + exact_string(point);
    case Kind::Algebraic:
      return "r ~ " + decimal_string(root.lo, 12) + ", the root of " + root.poly.to_string("r") + " there";
    case Kind::Infinity: return "r -> +infinity";
  }
  return "";
}

std::string CertifiedExtremum::describe() const {
  return std::string(exact() ? "exact" : "irrational, rounded safe") + (attained ? ", attained at " : ", reached within the enclosure at ") +
         where.describe();
}

Rational safe_bound(const QInterval& enc, ExtremumKind kind) {
  if (enc.is_point()) return enc.lo;
  if (kind == ExtremumKind::Min) return round_dyadic(enc.lo, kValueBits, Rounding::Down);
  return round_dyadic(enc.hi, kValueBits, Rounding::Up);
}

CertifiedExtremum piece_extremum(const QPoly& P0, int e, const Rational& a, const std::optional<Rational>& b,
                                 ExtremumKind kind) {
  if (e != 0 && e != 1) throw std::invalid_argument("piece_extremum: e must be 0 or 1");
  QPoly P = P0;
  if (e == 1 && P(Rational(0)) == 0) {  // P(r)/r is then a polynomial
    std::vector<Rational> c(P.coefficients().begin() + (P.is_zero() ? 0 : 1), P.coefficients().end());
    P = QPoly(c);
    e = 0;
  }
  if (e == 1 && a <= 0) throw std::invalid_argument("piece_extremum: P(r)/r needs a > 0");
  if (b && *b < a) throw std::invalid_argument("piece_extremum: empty interval");

  struct Candidate {
    QInterval value;
    ExtremumWitness where;
  };
  std::vector<Candidate> cands;
  auto add_rational = [&](const Rational& x) {
    ExtremumWitness w;
    w.point = x;
    cands.push_back({value_at(P, e, x), w});
  };
  if (!b) {
    if (P.degree() > 0) throw std::invalid_argument("piece_extremum: unbounded piece must be constant");
    add_rational(a);
    if (e == 1) {  // c/r tends to 0 at infinity (an infimum / supremum not attained)
      ExtremumWitness w;
      w.kind = ExtremumWitness::Kind::Infinity;
      cands.push_back({QInterval::point(Rational(0)), w});
    }
  } else {
    add_rational(a);
    if (*b != a) add_rational(*b);
    QPoly crit = e == 0 ? P.derivative() : (QPoly({Rational(0), Rational(1)}) * P.derivative() - P);
    if (!crit.is_zero() && *b != a) {
      for (auto& root : isolate_roots(crit, a, *b, 80)) {
        if (root.lo == root.hi) {
          if (root.lo > a && root.lo < *b) add_rational(root.lo);
          continue;
        }
        ExtremumWitness w;
        w.kind = ExtremumWitness::Kind::Algebraic;
        QInterval v = value_at_root(P, e, root);
        w.root = root;
        cands.push_back({v, w});
      }
    }
  }
  std::vector<CertifiedExtremum> parts;
  for (auto& c : cands) {
    CertifiedExtremum x;
    x.enclosure = kind == ExtremumKind::MaxAbs ? abs(c.value) : c.value;
    x.where = c.where;
    x.attained = c.where.kind != ExtremumWitness::Kind::Infinity;  // a limit at infinity is approached, not attained
    parts.push_back(x);
  }
  return combine_extrema(parts, kind);
}

CertifiedExtremum combine_extrema(const std::vector<CertifiedExtremum>& parts, ExtremumKind kind) {
  if (parts.empty()) throw std::invalid_argument("combine_extrema: nothing to combine");
  CertifiedExtremum best = parts.front();
  std::size_t witness = 0;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const auto& v = parts[i].enclosure;
    if (better(v, parts[witness].enclosure, kind)) {
      best.where = parts[i].where;
      witness = i;
    }
    if (kind == ExtremumKind::Min)
      best.enclosure = {std::min(best.enclosure.lo, v.lo), std::min(best.enclosure.hi, v.hi)};
    else
      best.enclosure = {std::max(best.enclosure.lo, v.lo), std::max(best.enclosure.hi, v.hi)};
  }
  best.bound = safe_bound(best.enclosure, kind);
  best.attained = true;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (i != witness && !(parts[witness].attained && dominates(parts[witness].enclosure, parts[i].enclosure, kind))) best.attained = false;
  best.attained = best.attained && parts[witness].attained;
  return best;
}

}  // namespace pbound
