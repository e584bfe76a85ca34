#include "numeric/jets.h"

#include <stdexcept>

#include "numeric/saturation_jet.h"
#include "numeric/scalar_traits.h"
#include "numeric/series.h"

namespace pbound {

namespace {
template <class T>
std::vector<T> convert(const std::vector<Rational>& v) {
  std::vector<T> out;
  for (const Rational& q : v) out.push_back(ScalarTraits<T>::from(q));
  return out;
}

// A linear form w'x on the state series X (layout X[k*n + i]) at coefficient k; zero
// weights are skipped (the chain gains are triangular).
template <class T>
struct LinearJet {
  std::vector<int> idx;
  std::vector<T> w;
  explicit LinearJet(const std::vector<Rational>& row) {
    for (std::size_t i = 0; i < row.size(); ++i)
      if (row[i] != 0) {
        idx.push_back(static_cast<int>(i));
        w.push_back(ScalarTraits<T>::from(row[i]));
      }
  }
  T at(const T* X, int n, int k) const {
    T s(0);
    for (std::size_t m = 0; m < idx.size(); ++m) s += w[m] * X[k * n + idx[m]];
    return s;
  }
};
}  // namespace

template <class T>
struct JetEvaluator<T>::Impl {
  int n, order;
  std::vector<std::vector<std::pair<int, T>>> A;  // row i: the nonzero entries (column, value)
  std::vector<T> b;
  int kind;  // index into FeedbackLaw
  // Saturation laws (nested: level i; sum: term i).
  std::vector<LinearJet<T>> forms;
  std::vector<T> factors;  // a_i (nested) or c_i (sum)
  std::vector<SaturationJet<T>> sats;
  // Rational-decay law.
  Rational alpha;
  T beta, minus_alpha;
  std::vector<T> weights;  // of the metric (empty: 1)
  std::vector<T> y;        // workspace: the series of the metric's rows
  // Workspace, sized for order + 1 terms.
  std::vector<T> X, s, G, h, bx, Ux;
  // Saturation laws, per term i: its argument's coefficients, sigma's Taylor coefficients at
  // the argument's constant term, and the coefficients of the powers of the argument's
  // non-constant part (saturation_coefficient).
  std::vector<T> args, sigma_taylor, powers;

  Impl(const ClosedLoop& loop, int ord) : n(loop.n), order(ord), kind(static_cast<int>(loop.law.index())) {
    if (ord < 0) throw std::invalid_argument("jet order must be >= 0");
    for (const auto& row : loop.A) {  // sparse rows: a chain's A has n - 1 nonzero entries
      std::vector<std::pair<int, T>> nz;
      for (int c = 0; c < static_cast<int>(row.size()); ++c)
        if (row[c] != 0) nz.emplace_back(c, ScalarTraits<T>::from(row[c]));
      A.push_back(std::move(nz));
    }
    b = convert<T>(loop.b);
    if (const auto* L = std::get_if<NestedSaturationLaw>(&loop.law)) {
      for (std::size_t i = 0; i < L->k.size(); ++i) {
        forms.emplace_back(L->k[i]);
        factors.push_back(ScalarTraits<T>::from(L->a[i]));
        sats.emplace_back(L->sigma[i]);
      }
    } else if (const auto* L = std::get_if<SaturationSumLaw>(&loop.law)) {
      for (std::size_t i = 0; i < L->k.size(); ++i) {
        forms.emplace_back(L->k[i]);
        factors.push_back(ScalarTraits<T>::from(L->c[i]));
        sats.emplace_back(L->sigma[i]);
      }
    } else {
      const auto& D = std::get<RationalDecayLaw>(loop.law);
      forms.emplace_back(D.b);
      for (const auto& row : D.rows) forms.emplace_back(row);  // forms[1..]: the metric's rows
      for (const auto& w : D.weights) weights.push_back(ScalarTraits<T>::from(w));
      alpha = D.alpha;
      beta = ScalarTraits<T>::from(D.beta);
      minus_alpha = ScalarTraits<T>::from(Rational(-D.alpha));
    }
    if (kind != 2 && ord > loop.p)
      throw std::invalid_argument("jet order " + std::to_string(ord) + " exceeds the smoothness p = " +
                                  std::to_string(loop.p) + " of the saturations");
    std::size_t len = static_cast<std::size_t>(ord) + 1;
    X.assign(len * n, T(0));
    for (auto* v : {&s, &G, &h, &bx, &Ux, &y}) v->assign(len, T(0));
    args.assign(sats.size() * len, T(0));
    sigma_taylor.assign(sats.size() * len, T(0));
    powers.assign(sats.size() * len * len, T(0));
  }

  // Coefficient k of sigma_i(arg_i(t)) for a saturation term i, from its argument's
  // coefficients 0..k (args[i * len + 0..k]): with d_m = sigma^(m)(arg_0) / m! (computed at
  // k = 0) and g = arg - arg_0, which has no constant term, sigma(arg) = sum_m d_m g^m and only
  // m <= k reaches coefficient k. The powers' coefficients [g^m]_k are kept
  // (pw[(i * len + m) * len + k]), so each coefficient costs O(k^2) products.
  T saturation_coefficient(int i, int k, bool coordinate) {
    const int len = order + 1;
    const T* g = &args[i * len];
    T* d = &sigma_taylor[i * len];
    if (k == 0) {
      sats[i].taylor_coefficients(g[0], d, len, coordinate);
      return d[0];
    }
    auto pw = [&](int m, int t) -> T& { return powers[(i * len + m) * len + t]; };
    pw(1, k) = g[k];
    T out = d[1] * g[k];
    for (int m = 2; m <= k; ++m) {
      T c = g[1] * pw(m - 1, k - 1);
      for (int l = 2; l <= k - m + 1; ++l) c += g[l] * pw(m - 1, k - l);
      pw(m, k) = c;
      out += d[m] * c;
    }
    return out;
  }

  // Ux[k], the coefficient k of nu(x(t)), from X's first k + 1 coefficients (the saturation
  // laws keep what the lower coefficients computed; see saturation_coefficient).
  void law_coefficient(int k) {
    const int len = order + 1;
    const T* Xp = X.data();
    if (kind == 0) {  // nested saturations, innermost level first
      T inner_k(0);
      for (std::size_t i = 0; i < sats.size(); ++i) {
        const int I = static_cast<int>(i);
        args[I * len + k] = k == 0 && arguments ? arguments[i]  // the same value, known without recombination
                                               : T(forms[i].at(Xp, n, k) + inner_k);
        inner_k = factors[i] * saturation_coefficient(I, k, arguments != nullptr);
      }
      Ux[k] = -inner_k;
    } else if (kind == 1) {  // sum of saturations
      T sum(0);
      for (std::size_t i = 0; i < sats.size(); ++i) {
        const int I = static_cast<int>(i);
        args[I * len + k] = forms[i].at(Xp, n, k);
        sum += factors[i] * saturation_coefficient(I, k, false);
      }
      Ux[k] = sum;
    } else {
      law(k + 1);
    }
  }

  // Ux[0..len) = coefficients of nu(x(t)) from X's first len coefficients (rational decay).
  void law(int len) {
    const T* Xp = X.data();
    {  // -beta b'x (1 + |x|^2)^(-alpha); Assertion 2 of Section 3.2 differentiates this
      for (int k = 0; k < len; ++k) {
        bx[k] = forms[0].at(Xp, n, k);
        T g(k == 0 ? 1 : 0);
        const int terms = forms.size() > 1 ? static_cast<int>(forms.size()) - 1 : n;
        for (int i = 0; i < terms; ++i) {
          // Coefficient k of (row_i'x(t))^2, or of x_i(t)^2 without rows.
          if (forms.size() > 1)
            for (int m = 0; m <= k; ++m) y[m] = forms[1 + i].at(Xp, n, m);
          T sq(0);
          for (int m = 0; m <= k; ++m) sq += forms.size() > 1 ? T(y[m] * y[k - m]) : T(X[m * n + i] * X[(k - m) * n + i]);
          g += weights.empty() ? sq : T(weights[i] * sq);
        }
        G[k] = g;
      }
      h[0] = ScalarTraits<T>::pow_neg(G[0], alpha);
      for (int k = 1; k < len; ++k) {
        T acc(0);
        for (int j = 1; j <= k; ++j) acc += (minus_alpha * T(j) - T(k - j)) * G[j] * h[k - j];
        h[k] = acc / (T(k) * G[0]);
      }
      series_mul(bx.data(), h.data(), s.data(), len);
      for (int k = 0; k < len; ++k) Ux[k] = -(beta * s[k]);
    }
  }

  const T* arguments = nullptr;  // nested law: the saturation arguments at x, when known

  void taylor(const T* x, T* U) {
    for (int i = 0; i < n; ++i) X[i] = x[i];
    for (int k = 0; k <= order; ++k) {
      law_coefficient(k);
      U[k] = Ux[k];
      if (k == order) break;
      T inv = T(1) / T(k + 1);
      for (int i = 0; i < n; ++i) {
        T acc = b[i] * U[k];
        for (const auto& [c, a] : A[i]) acc += a * X[k * n + c];
        X[(k + 1) * n + i] = acc * inv;
      }
    }
  }
};

template <class T>
JetEvaluator<T>::JetEvaluator(const ClosedLoop& loop, int order) : impl_(std::make_unique<Impl>(loop, order)) {}
template <class T>
JetEvaluator<T>::~JetEvaluator() = default;
template <class T>
JetEvaluator<T>::JetEvaluator(JetEvaluator&&) noexcept = default;
template <class T>
JetEvaluator<T>& JetEvaluator<T>::operator=(JetEvaluator&&) noexcept = default;
template <class T>
int JetEvaluator<T>::n() const { return impl_->n; }
template <class T>
int JetEvaluator<T>::order() const { return impl_->order; }
template <class T>
void JetEvaluator<T>::taylor(const T* x, T* U) { impl_->taylor(x, U); }
template <class T>
void JetEvaluator<T>::derivatives(const T* x, T* D) {
  impl_->taylor(x, D);
  T fact(1);
  for (int j = 2; j <= impl_->order; ++j) {
    fact = fact * T(j);
    D[j] = D[j] * fact;
  }
}
template <class T>
void JetEvaluator<T>::derivatives_at_arguments(const T* x, const T* w, T* D) {
  if (impl_->kind != 0) throw std::invalid_argument("jet: saturation arguments are given for nested saturations only");
  impl_->arguments = w;
  try {
    derivatives(x, D);
  } catch (...) {
    impl_->arguments = nullptr;
    throw;
  }
  impl_->arguments = nullptr;
}
template <class T>
std::vector<T> JetEvaluator<T>::derivatives(const std::vector<T>& x) {
  if (static_cast<int>(x.size()) != impl_->n) throw std::invalid_argument("jet: state has the wrong dimension");
  std::vector<T> D(impl_->order + 1);
  derivatives(x.data(), D.data());
  return D;
}
template <class T>
T JetEvaluator<T>::feedback(const T* x) {
  std::vector<T> U(impl_->order + 1);
  impl_->taylor(x, U.data());
  return U[0];
}

template class JetEvaluator<double>;
template class JetEvaluator<Rational>;
template class JetEvaluator<Interval>;
template class JetEvaluator<Tangent>;
template class JetEvaluator<IntervalGrad>;
template class JetEvaluator<TaylorModel2>;
template class JetEvaluator<Traced>;

}  // namespace pbound
