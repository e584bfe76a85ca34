#pragma once
// Where the sup of |U^(j)| lives (docs/where-the-sup-lives.md), as compact search domains:
// each maps a box of search variables v to states x (templated on the scalar, so the same
// map runs in double for the global search and in Tangent for exact gradients).
//
// * ChainBox (Theorem 1's feedback): v = w, the saturation arguments
//     w_1 = k_1'x,  w_i = k_i'x + a_{i-1} sigma_{i-1}(w_{i-1})   (w_i = z_i L_{sigma_i}/L_{mu_i}),
//   over the box |w_i| <= S_{sigma_i}, i.e. |z_i| <= S_{mu_i}. clamp() sends any state to the
//   box without changing U^(j), j = 0..p.
// * Ball(R): v in [-1,1]^n, w = v |v|_inf / |v|_2 fills the unit ball, x = R w.
// * Compactified (skew systems): v -> w as for Ball, x = w / sqrt(1 - |w|^2), with
//   1 - |w|^2 floored at `floor` so that |x| <= 1/sqrt(floor); a witness with |x| at that cap
//   means the sup may only be approached as |x| -> infinity.
#include <cmath>
#include <tuple>
#include <variant>
#include <vector>

#include "certify/chain_feedback.h"
#include "numeric/saturation_jet.h"
#include "numeric/scalar_traits.h"

namespace pbound {

class ChainBox {
 public:
  explicit ChainBox(const ChainFeedback& f, const std::vector<Rational>& S_sigma);
  int n() const { return n_; }
  const std::vector<double>& lower() const { return lo_; }
  const std::vector<double>& upper() const { return hi_; }
  const std::vector<Rational>& S() const { return S_; }

  template <class T>
  void to_state(const T* w, T* x) const {
    const auto& sat = std::get<std::vector<SaturationJet<T>>>(sats_);
    std::vector<T> r(n_);
    for (int i = 0; i < n_; ++i) {
      r[i] = w[i];
      if (i > 0) r[i] -= ScalarTraits<T>::from(f_.a[i - 1]) * sat[i - 1].value(w[i - 1]);
    }
    for (int i = 0; i < n_; ++i) {  // x = K^{-1} r
      T s(0);
      for (int c = 0; c < n_; ++c) s += ScalarTraits<T>::from(Kinv_[i][c]) * r[c];
      x[i] = s;
    }
  }
  // The saturation arguments w of a state.
  template <class T>
  void arguments(const T* x, T* w) const {
    const auto& sat = std::get<std::vector<SaturationJet<T>>>(sats_);
    for (int i = 0; i < n_; ++i) {
      T s = i > 0 ? T(ScalarTraits<T>::from(f_.a[i - 1]) * sat[i - 1].value(w[i - 1])) : T(0);
      for (int c = 0; c < n_; ++c) s += ScalarTraits<T>::from(f_.k[i][c]) * x[c];
      w[i] = s;
    }
  }
  // The state whose arguments are w clamped to the box (same U^(j), j = 0..p).
  std::vector<Rational> clamp(const std::vector<Rational>& x) const;
  std::vector<double> clamp(const std::vector<double>& x) const;

 private:
  int n_;
  ChainFeedback f_;
  std::vector<std::vector<Rational>> Kinv_;
  std::vector<Rational> S_;
  std::vector<double> lo_, hi_;
  std::tuple<std::vector<SaturationJet<double>>, std::vector<SaturationJet<Tangent>>, std::vector<SaturationJet<Rational>>,
             std::vector<SaturationJet<Interval>>, std::vector<SaturationJet<IntervalGrad>>>
      sats_;
};

// v in [-1,1]^n -> the unit ball (continuous and onto; radial rescaling of the cube).
template <class T>
void cube_to_ball(const T* v, T* w, int n) {
  using std::sqrt;
  double inf = 0;
  T two(0);
  for (int i = 0; i < n; ++i) {
    inf = std::max(inf, std::fabs(ScalarTraits<T>::to_double(v[i])));
    two += v[i] * v[i];
  }
  if (inf == 0) {
    for (int i = 0; i < n; ++i) w[i] = v[i];
    return;
  }
  // |v|_inf is piecewise one coordinate: take it with its derivative.
  T vinf(0);
  for (int i = 0; i < n; ++i)
    if (std::fabs(ScalarTraits<T>::to_double(v[i])) == inf) {
      vinf = ScalarTraits<T>::to_double(v[i]) < 0 ? T(-v[i]) : v[i];
      break;
    }
  T scale = vinf / sqrt(two);
  for (int i = 0; i < n; ++i) w[i] = v[i] * scale;
}

struct Ball {
  int dim;
  double R;
  int n() const { return dim; }
  template <class T>
  void to_state(const T* v, T* x) const {
    cube_to_ball(v, x, dim);
    for (int i = 0; i < dim; ++i) x[i] = x[i] * T(R);
  }
};

struct Compactified {
  int dim;
  double floor = 1e-12;  // |x| <= 1e6
  int n() const { return dim; }
  template <class T>
  void to_state(const T* v, T* x) const {
    using std::sqrt;
    std::vector<T> w(dim);
    cube_to_ball(v, w.data(), dim);
    T r2(0);
    for (int i = 0; i < dim; ++i) r2 += w[i] * w[i];
    T gap = T(1) - r2;
    if (ScalarTraits<T>::to_double(gap) < floor) gap = T(floor);
    T inv = T(1) / sqrt(gap);
    for (int i = 0; i < dim; ++i) x[i] = w[i] * inv;
  }
};

using SearchDomain = std::variant<ChainBox, Ball, Compactified>;

int domain_dimension(const SearchDomain& d);
std::vector<double> domain_lower(const SearchDomain& d);
std::vector<double> domain_upper(const SearchDomain& d);

}  // namespace pbound
