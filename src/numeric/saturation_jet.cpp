#include "numeric/saturation_jet.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "numeric/scalar_traits.h"

namespace pbound {

template <class T>
struct SaturationJet<T>::Impl {
  struct Piece {
    bool lo_inf = false, hi_inf = false;
    Rational lo, hi;          // exact domain [lo, hi] (ends unused when infinite)
    double dlo = 0, dhi = 0;  // outward double enclosure of the domain (for Interval)
    typename ScalarTraits<T>::Key khi{};  // the upper end as a key (point scalars)
    std::vector<T> c;         // coefficients of the polynomial in r
    std::vector<Rational> exact;  // the same, exact (a recording tape's tables)
    int deg = -1;
  };
  std::vector<Piece> pieces;  // ascending, contiguous, covering the real line

  static std::vector<Rational> mirrored(const QPoly& P) {  // coefficients of -P(-r)
    std::vector<Rational> c = P.coefficients();
    for (std::size_t k = 0; k < c.size(); ++k)
      if (k % 2 == 0) c[k] = -c[k];
    return c;
  }
  void add(bool lo_inf, const Rational& lo, bool hi_inf, const Rational& hi, const std::vector<Rational>& c) {
    Piece pc;
    pc.lo_inf = lo_inf;
    pc.hi_inf = hi_inf;
    pc.lo = lo;
    pc.hi = hi;
    constexpr double inf = std::numeric_limits<double>::infinity();
    pc.dlo = lo_inf ? -inf : Interval::enclose(lo).lo();
    pc.dhi = hi_inf ? inf : Interval::enclose(hi).hi();
    if constexpr (!ScalarTraits<T>::is_interval) pc.khi = ScalarTraits<T>::key_of(hi);
    for (const Rational& q : c) pc.c.push_back(ScalarTraits<T>::from(q));
    pc.exact = c;
    pc.deg = static_cast<int>(c.size()) - 1;
    pieces.push_back(std::move(pc));
  }
  explicit Impl(const Saturation& s) {
    const auto& P = s.pieces();
    for (std::size_t i = P.size(); i-- > 0;)  // r < 0: [-to, -from] with -P(-r)
      add(!P[i].to, P[i].to ? Rational(-*P[i].to) : Rational(0), false, Rational(-P[i].from), mirrored(P[i].poly));
    for (const auto& pc : P)
      add(false, pc.from, !pc.to, pc.to ? *pc.to : Rational(0), pc.poly.coefficients());
  }
  // Point scalars: the first (leftmost) piece whose upper end is >= the argument. A NaN
  // argument belongs to no piece: callers get NaN (see the jet below), never the last piece.
  const Piece& piece_for(const T& r) const {
    if constexpr (!ScalarTraits<T>::is_interval) {
      for (const Piece& pc : pieces)
        if (pc.hi_inf || ScalarTraits<T>::key(r) <= pc.khi) return pc;
    }
    (void)r;
    return pieces.back();
  }
};

template <class T>
SaturationJet<T>::SaturationJet(const Saturation& sigma) : impl_(std::make_unique<Impl>(sigma)) {}
template <class T>
SaturationJet<T>::~SaturationJet() = default;
template <class T>
SaturationJet<T>::SaturationJet(const SaturationJet& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
template <class T>
SaturationJet<T>& SaturationJet<T>::operator=(const SaturationJet& o) {
  impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}
template <class T>
SaturationJet<T>::SaturationJet(SaturationJet&&) noexcept = default;
template <class T>
SaturationJet<T>& SaturationJet<T>::operator=(SaturationJet&&) noexcept = default;

namespace {
// The piece's coefficients expanded at m (a Taylor shift, computed in T at the point m).
template <class Piece, class T>
std::vector<T> shifted(const Piece& pc, const T& m) {
  std::vector<T> c = pc.c;
  for (int i = 0; i < pc.deg; ++i)
    for (int k = pc.deg - 1; k >= i; --k) c[k] += m * c[k + 1];
  return c;
}

// d[j] = P^(j)(m + u) / j!, j < count, for the piece P expanded at the point m: with e the
// coefficients at m, d[j] = sum_k C(k, j) e_k u^(k - j), from the powers of u.
template <class Piece, class T>
void expand(const Piece& pc, const T& m, const T& u, T* d, int count) {
  const std::vector<T> e = shifted(pc, m);
  std::vector<T> pw(std::max(pc.deg, 0) + 1, T(1));
  for (int k = 1; k <= pc.deg; ++k) pw[k] = pw[k - 1] * u;
  for (int j = 0; j < count; ++j) {
    T s(0);
    double binom = 1;  // C(k, j), k = j, j + 1, ... (exact: small integers)
    for (int k = j; k <= pc.deg; ++k) {
      s += T(binom) * e[k] * pw[k - j];
      binom = binom * (k + 1) / (k + 1 - j);
    }
    d[j] = s;
  }
}
}  // namespace

template <class T>
void SaturationJet<T>::taylor_coefficients(const T& r, T* d, int count, bool coordinate) const {
  using Tr = ScalarTraits<T>;
  if constexpr (std::is_same_v<T, Traced>) {
    // The tape selects the piece at run time and reads its coefficients from a table; the
    // Taylor shift to r is recorded like any arithmetic.
    (void)coordinate;
    Tape& tape = TapeScope::active();
    TapeSaturation ts;
    for (const auto& pc : impl_->pieces) {
      ts.pieces.push_back({pc.lo_inf, pc.hi_inf, pc.lo, pc.hi, pc.exact});
      ts.degree = std::max(ts.degree, pc.deg);
    }
    const int piece = tape.piece(tape.saturation(ts), r.id());
    std::vector<T> c;
    for (int i = 0; i <= ts.degree; ++i) c.push_back(Traced::node(tape.coefficient(piece, i)));
    for (int i = 0; i < ts.degree; ++i)
      for (int k = ts.degree - 1; k >= i; --k) c[k] += r * c[k + 1];
    for (int k = 0; k < count; ++k) d[k] = k <= ts.degree ? c[k] : T(0);
  } else if constexpr (Tr::is_interval) {
    // Every piece the enclosure of r meets, with r restricted to that piece; joined. Each is
    // expanded at the midpoint m of its part of the range (a centered form: the powers of the
    // small, centered r - m, where plain Horner on the wide r would multiply its width by
    // sum_k k |c_k| |r|^(k-1) at every nesting level: the dependency problem).
    bool any = false;
    const Interval range = Tr::range(r);
    const bool open = coordinate && range.lo() < range.hi();
    std::vector<T> part(count);
    for (const auto& pc : impl_->pieces) {
      Interval r0;
      if (!intersect(range, Interval(pc.dlo, pc.dhi), r0)) continue;
      // (lo, hi) misses the piece's domain when it starts at or above the domain's upper end
      // (dhi >= the exact end: skipping on it is conservative), or ends at or below its lower.
      if (open && (range.lo() >= pc.dhi || range.hi() <= pc.dlo)) continue;
      T m(r0.mid());
      expand(pc, m, T(Tr::with_range(r, r0) - m), part.data(), count);
      for (int k = 0; k < count; ++k) d[k] = any ? hull(d[k], part[k]) : part[k];
      any = true;
    }
    if (!any)  // r is NaN-free and the pieces cover the line, so this cannot happen
      for (int k = 0; k < count; ++k) d[k] = T(Interval::whole());
  } else {
    (void)coordinate;
    if constexpr (!std::is_same_v<T, Rational>) {
      if (std::isnan(Tr::key(r))) {  // no piece holds NaN: the jet is NaN
        for (int k = 0; k < count; ++k) d[k] = T(std::numeric_limits<double>::quiet_NaN());
        return;
      }
    }
    const auto& pc = impl_->piece_for(r);
    if constexpr (std::is_same_v<T, TaylorModel2>) {
      // Expanded at the constant term's center m, as for intervals: r - m has no constant
      // part, so the terms a product truncates are small (powers of the linear part), where a
      // shift at r itself would truncate large, cancelling terms. For a coordinate r = m + h t_i
      // (what the chain jets pass) d[j] = sum_k C(k, j) e_k (h t_i)^(k - j) directly.
      T m(Tr::key(r));
      const int i = r.coordinate_index();
      if (i < 0) {
        expand(pc, m, T(r - m), d, count);
        return;
      }
      std::vector<Interval> e(pc.deg + 1), q(pc.deg + 1);
      for (int k = 0; k <= pc.deg; ++k) e[k] = pc.c[k].c;
      for (int a = 0; a < pc.deg; ++a)  // the Taylor shift to m, on the coefficients' intervals
        for (int k = pc.deg - 1; k >= a; --k) e[k] += r.c * e[k + 1];
      for (int j = 0; j < count; ++j) {
        double binom = 1;  // C(k, j), k = j, j + 1, ...
        for (int k = j; k <= pc.deg; ++k) {
          q[k - j] = Interval(binom) * e[k];
          binom = binom * (k + 1) / (k + 1 - j);
        }
        d[j] = TaylorModel2::univariate(i, r.dim, r.a[i], q.data(), pc.deg - j);
      }
    } else {
      const std::vector<T> c = shifted(pc, r);  // exact Taylor coefficients at the point r
      for (int k = 0; k < count; ++k) d[k] = k <= pc.deg ? c[k] : T(0);
    }
  }
}

template <class T>
T SaturationJet<T>::value(const T& r, bool coordinate) const {
  T d[1];
  taylor_coefficients(r, d, 1, coordinate);
  return d[0];
}

template class SaturationJet<double>;
template class SaturationJet<Rational>;
template class SaturationJet<Interval>;
template class SaturationJet<Tangent>;
template class SaturationJet<IntervalGrad>;
template class SaturationJet<TaylorModel2>;
template class SaturationJet<Traced>;

}  // namespace pbound
