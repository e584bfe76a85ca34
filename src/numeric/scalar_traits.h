#pragma once
// What the templated jet code needs from its scalar type T, in one place:
//   from(q)        the rational constant q as a T (an enclosure for Interval);
//   key(t)         an ordered value used to choose a polynomial piece (point types only);
//   pow_neg(g, a)  g^(-a) for g >= 1 and rational a > 0 (the constant term of G^(-alpha)).
// Scalar types: double (search), Rational (exact tests), Interval (rigorous), Tangent (gradients),
// Traced (records the operations for code generation: numeric/tape.h).
#include <cmath>
#include <stdexcept>
#include <optional>

#include "exact/nth_root.h"
#include "exact/rational.h"
#include "interval/interval.h"
#include "interval/interval_grad.h"
#include "numeric/tangent.h"
#include "interval/taylor_model.h"
#include "numeric/tape.h"

namespace pbound {

template <class T>
struct ScalarTraits;

template <>
struct ScalarTraits<double> {
  using Key = double;
  static constexpr bool is_interval = false;
  static double from(const Rational& q) { return q.get_d(); }
  static Key key(double t) { return t; }
  static Key key_of(const Rational& q) { return q.get_d(); }
  static double pow_neg(double g, const Rational& a) { return std::pow(g, -a.get_d()); }
  static double to_double(double t) { return t; }
};

template <>
struct ScalarTraits<Tangent> {
  using Key = double;
  static constexpr bool is_interval = false;
  static Tangent from(const Rational& q) { return Tangent(q.get_d()); }
  static Key key(const Tangent& t) { return t.v; }
  static Key key_of(const Rational& q) { return q.get_d(); }
  static Tangent pow_neg(const Tangent& g, const Rational& a) {
    double ad = a.get_d(), h = std::pow(g.v, -ad);
    return {h, -ad * h / g.v * g.d};
  }
  static double to_double(const Tangent& t) { return t.v; }
};

template <>
struct ScalarTraits<Rational> {
  using Key = Rational;
  static constexpr bool is_interval = false;
  static Rational from(const Rational& q) { return q; }
  static const Rational& key(const Rational& t) { return t; }
  static const Rational& key_of(const Rational& q) { return q; }
  // Exact only when g^(1/den(a)) is rational (e.g. 1 + |x|^2 a perfect square for a = 1/2).
  static Rational pow_neg(const Rational& g, const Rational& a) {
    const unsigned long q = a.get_den().get_ui();
    std::optional<Rational> r = exact_root(g, static_cast<int>(q));
    if (!r) throw std::domain_error("exact jet: " + exact_string(g) + " has no rational root of order " + std::to_string(q));
    Rational p;
    mpz_pow_ui(p.get_num_mpz_t(), r->get_num_mpz_t(), a.get_num().get_ui());
    mpz_pow_ui(p.get_den_mpz_t(), r->get_den_mpz_t(), a.get_num().get_ui());
    return Rational(1) / p;
  }
  static double to_double(const Rational& t) { return t.get_d(); }
};

template <>
struct ScalarTraits<Interval> {
  using Key = double;  // unused: intervals choose pieces by intersection
  static constexpr bool is_interval = true;
  static Interval from(const Rational& q) { return Interval::enclose(q); }
  static Interval pow_neg(const Interval& g, const Rational& a) { return pow_neg_rational(g, a); }
  static double to_double(const Interval& t) { return t.mid(); }
  // Interval scalars choose saturation pieces by their value range.
  static const Interval& range(const Interval& t) { return t; }
  static Interval with_range(const Interval&, const Interval& r) { return r; }
};

template <>
struct ScalarTraits<IntervalGrad> {
  using Key = double;  // unused: intervals choose pieces by intersection
  static constexpr bool is_interval = true;
  static IntervalGrad from(const Rational& q) { return IntervalGrad(Interval::enclose(q)); }
  // h = g^(-a), h' = -a h g' / g.
  static IntervalGrad pow_neg(const IntervalGrad& g, const Rational& a) {
    IntervalGrad h(pow_neg_rational(g.v, a));
    h.dim = g.dim;
    Interval f = -(Interval::enclose(a) * h.v) / g.v;
    for (int i = 0; i < g.dim; ++i) h.g[i] = f * g.g[i];
    return h;
  }
  static double to_double(const IntervalGrad& t) { return t.v.mid(); }
  static const Interval& range(const IntervalGrad& t) { return t.v; }
  // The same gradient, the value restricted to r (a piece's part of the range).
  static IntervalGrad with_range(const IntervalGrad& t, const Interval& r) {
    IntervalGrad o = t;
    o.v = r;
    return o;
  }
};

// Taylor models choose a saturation piece like a point does, by their constant term (the
// center of the box): the tight evaluator uses them only on boxes where every saturation
// argument stays in one piece, with the center strictly inside (optimize/tight_chain.cpp).
template <>
struct ScalarTraits<TaylorModel2> {
  using Key = double;
  static constexpr bool is_interval = false;
  static TaylorModel2 from(const Rational& q) { return TaylorModel2(Interval::enclose(q)); }
  static Key key(const TaylorModel2& t) { return t.c.mid(); }
  static Key key_of(const Rational& q) { return q.get_d(); }
  static TaylorModel2 pow_neg(const TaylorModel2&, const Rational&) {
    throw std::logic_error("TaylorModel2: the rational-decay law is not supported");
  }
  static double to_double(const TaylorModel2& t) { return t.c.mid(); }
};

// Records instead of computing; saturations compose through the tape's piece op
// (numeric/saturation_jet.cpp), so key() is never used.
template <>
struct ScalarTraits<Traced> {
  using Key = int;
  static constexpr bool is_interval = false;
  static Traced from(const Rational& q) { return Traced::constant(q); }
  static Key key(const Traced&) { return 0; }
  static Key key_of(const Rational&) { return 0; }
  static Traced pow_neg(const Traced& g, const Rational& a) { return Traced::node(TapeScope::active().pow_neg(g.id(), a)); }
  static double to_double(const Traced&) { throw std::logic_error("a traced value has no number"); }
};

}  // namespace pbound
