#include "optimize/search_domain.h"

#include <stdexcept>

namespace pbound {

namespace {
std::vector<std::vector<Rational>> inverse(std::vector<std::vector<Rational>> M) {
  int n = static_cast<int>(M.size());
  std::vector<std::vector<Rational>> I(n, std::vector<Rational>(n, Rational(0)));
  for (int i = 0; i < n; ++i) I[i][i] = 1;
  for (int c = 0; c < n; ++c) {
    int piv = c;
    while (piv < n && M[piv][c] == 0) ++piv;
    if (piv == n) throw std::logic_error("ChainBox: the gain matrix is singular");
    std::swap(M[c], M[piv]);
    std::swap(I[c], I[piv]);
    Rational d = M[c][c];
    for (int k = 0; k < n; ++k) {
      M[c][k] /= d;
      I[c][k] /= d;
    }
    for (int r = 0; r < n; ++r)
      if (r != c && M[r][c] != 0) {
        Rational m = M[r][c];
        for (int k = 0; k < n; ++k) {
          M[r][k] -= m * M[c][k];
          I[r][k] -= m * I[c][k];
        }
      }
  }
  return I;
}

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
