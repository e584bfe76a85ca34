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

}  // namespace pbound
