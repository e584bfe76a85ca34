#include "optimize/search_domain.h"

#include <stdexcept>

#include "exact/linear_algebra.h"

namespace pbound {

namespace {
template <class T>
std::vector<SaturationJet<T>> jets_of(const std::vector<Saturation>& s) {
  std::vector<SaturationJet<T>> out;
  for (const auto& x : s) out.emplace_back(x);
  return out;
}

template <class T>
std::vector<T> clamp_impl(const ChainBox& box, const std::vector<T>& x) {
  int n = box.n();
  std::vector<T> w(n), y(n);
  box.arguments(x.data(), w.data());
  for (int i = 0; i < n; ++i) {
    T S = ScalarTraits<T>::from(box.S()[i]);
    if (w[i] > S) w[i] = S;
    if (w[i] < -S) w[i] = -S;
  }
  box.to_state(w.data(), y.data());
  return y;
}
}  // namespace

ChainBox::ChainBox(const ChainFeedback& f, const std::vector<Rational>& S_sigma)
    : n_(f.n), f_(f), Kinv_(inverse(f.k)), S_(S_sigma) {
  for (const Rational& s : S_) {
    lo_.push_back(-s.get_d());
    hi_.push_back(s.get_d());
  }
  std::get<0>(sats_) = jets_of<double>(f.sigma);
  std::get<1>(sats_) = jets_of<Tangent>(f.sigma);
  std::get<2>(sats_) = jets_of<Rational>(f.sigma);
  std::get<3>(sats_) = jets_of<Interval>(f.sigma);
  std::get<4>(sats_) = jets_of<IntervalGrad>(f.sigma);
}

std::vector<Rational> ChainBox::clamp(const std::vector<Rational>& x) const { return clamp_impl(*this, x); }
std::vector<double> ChainBox::clamp(const std::vector<double>& x) const { return clamp_impl(*this, x); }

int domain_dimension(const SearchDomain& d) {
  return std::visit([](const auto& D) { return D.n(); }, d);
}

std::vector<double> domain_lower(const SearchDomain& d) {
  if (const auto* b = std::get_if<ChainBox>(&d)) return b->lower();
  return std::vector<double>(domain_dimension(d), -1.0);
}

std::vector<double> domain_upper(const SearchDomain& d) {
  if (const auto* b = std::get_if<ChainBox>(&d)) return b->upper();
  return std::vector<double>(domain_dimension(d), 1.0);
}

}  // namespace pbound
