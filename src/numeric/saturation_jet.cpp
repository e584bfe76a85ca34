#include "numeric/saturation_jet.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "numeric/scalar_traits.h"
#include "numeric/series.h"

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

template <class T>
void SaturationJet<T>::compose(const T* f, T* out, T* tmp1, T* tmp2, int len) const {
  if constexpr (std::is_same_v<T, Traced>) {
    // The tape selects the piece at run time and reads its coefficients from a table.
    Tape& tape = TapeScope::active();
    TapeSaturation ts;
    for (const auto& pc : impl_->pieces) {
      ts.pieces.push_back({pc.lo_inf, pc.hi_inf, pc.lo, pc.hi, pc.exact});
      ts.degree = std::max(ts.degree, pc.deg);
    }
    const int piece = tape.piece(tape.saturation(ts), f[0].id());
    std::vector<T> c;
    for (int i = 0; i <= ts.degree; ++i) c.push_back(Traced::node(tape.coefficient(piece, i)));
    (void)tmp2;
    series_poly(c.data(), ts.degree, f, out, tmp1, len);
  } else if constexpr (ScalarTraits<T>::is_interval) {
    // Every piece the enclosure of f(0) meets, with f(0) restricted to that piece; joined.
    bool any = false;
    std::vector<T> g(f, f + len);
    using Tr = ScalarTraits<T>;
    for (const auto& pc : impl_->pieces) {
      Interval r0;
      if (!intersect(Tr::range(f[0]), Interval(pc.dlo, pc.dhi), r0)) continue;
      // Centered form: expand the piece at the midpoint m of its argument range (Taylor
      // shift, computed at the point m) and compose with f - m, whose constant term is small
      // and centered. Plain Horner on the wide constant term would multiply its width by
      // sum_k k |c_k| |r|^(k-1) at every nesting level (the dependency problem).
      T m(r0.mid());
      std::vector<T> c = pc.c;
      for (int i = 0; i < pc.deg; ++i)
        for (int k = pc.deg - 1; k >= i; --k) c[k] += m * c[k + 1];
      g[0] = Tr::with_range(f[0], r0) - m;
      series_poly(c.data(), pc.deg, g.data(), tmp1, tmp2, len);
      for (int k = 0; k < len; ++k) out[k] = any ? hull(out[k], tmp1[k]) : tmp1[k];
      any = true;
    }
    if (!any)  // f(0) is NaN-free and the pieces cover the line, so this cannot happen
      for (int k = 0; k < len; ++k) out[k] = T(Interval::whole());
  } else {
    if constexpr (!std::is_same_v<T, Rational>) {
      if (std::isnan(ScalarTraits<T>::key(f[0]))) {  // no piece holds NaN: the jet is NaN
        for (int k = 0; k < len; ++k) out[k] = T(std::numeric_limits<double>::quiet_NaN());
        return;
      }
    }
    const auto& pc = impl_->piece_for(f[0]);
    (void)tmp2;
    series_poly(pc.c.data(), pc.deg, f, out, tmp1, len);
  }
}

template <class T>
T SaturationJet<T>::value(const T& r) const {
  T f[1] = {r}, out[1], t1[1], t2[1];
  compose(f, out, t1, t2, 1);
  return out[0];
}

template class SaturationJet<double>;
template class SaturationJet<Rational>;
template class SaturationJet<Interval>;
template class SaturationJet<Tangent>;
template class SaturationJet<IntervalGrad>;
template class SaturationJet<Traced>;

}  // namespace pbound
