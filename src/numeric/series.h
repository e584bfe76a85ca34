#pragma once
// Truncated Taylor series arithmetic on coefficient arrays: a[k] multiplies t^k, k < len.
// Templated on the scalar; the caller owns all buffers (no allocation here).

namespace pbound {

// out = a * b truncated to len terms (Cauchy product). out must not alias a or b.
template <class T>
void series_mul(const T* a, const T* b, T* out, int len) {
  for (int k = 0; k < len; ++k) {
    T s = a[0] * b[k];
    for (int m = 1; m <= k; ++m) s += a[m] * b[k - m];
    out[k] = s;
  }
}

// out = P(f) truncated to len terms, P(r) = c[0] + c[1] r + ... + c[deg] r^deg, by Horner's
// rule on series. tmp has len entries; out, tmp and f are distinct.
template <class T>
void series_poly(const T* c, int deg, const T* f, T* out, T* tmp, int len) {
  for (int k = 0; k < len; ++k) out[k] = T(0);
  if (deg < 0) return;
  out[0] = c[deg];
  for (int i = deg - 1; i >= 0; --i) {
    series_mul(out, f, tmp, len);
    for (int k = 0; k < len; ++k) out[k] = tmp[k];
    out[0] += c[i];
  }
}

}  // namespace pbound
