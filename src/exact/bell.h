#pragma once
// Partial (incomplete) exponential Bell polynomials B_{k,a}, the combinatorial core of
// Faa di Bruno's formula (paper, Lemma 1, eq. (bell)):
//   (rho o phi)^(k) = sum_{a=1..k} rho^(a)(phi) B_{k,a}(phi', ..., phi^(k-a+1)).
// B_{k,a} depends on x_1..x_{k-a+1} only. Computed by the exact recurrence
//   B_{k,a} = sum_{i=1}^{k-a+1} C(k-1, i-1) x_i B_{k-i,a-1},  B_{0,0} = 1,
// over any commutative ring T constructible from long (rationals, polynomials, intervals).
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace pbound {

// Rows B[k][0..k] of the Bell triangle, grown one argument at a time: B_{k,a} depends on
// x_1..x_{k-a+1} only, so appending x_k adds row k and leaves earlier rows unchanged.
template <class T>
class BellRows {
 public:
  BellRows() { B_.push_back({T(1L)}); }
  int size() const { return static_cast<int>(x_.size()); }  // rows 0..size() exist
  const T& operator()(int k, int a) const { return B_[static_cast<std::size_t>(k)][static_cast<std::size_t>(a)]; }
  void push(const T& xk) {
    x_.push_back(xk);
    const int k = size();
    if (static_cast<int>(binom_.size()) < k) {  // row k-1 of Pascal's triangle
      std::vector<long> row(static_cast<std::size_t>(k), 1L);
      for (int c = 1; c + 1 < k; ++c) row[c] = binom_[k - 2][c - 1] + binom_[k - 2][c];
      binom_.push_back(row);
    }
    std::vector<T> row(static_cast<std::size_t>(k) + 1, T(0L));
    for (int a = 1; a <= k; ++a) {
      T sum(0L);
      for (int i = 1; i <= k - a + 1; ++i)
        sum = sum + T(binom_[k - 1][i - 1]) * x_[static_cast<std::size_t>(i - 1)] * B_[k - i][a - 1];
      row[a] = sum;
    }
    B_.push_back(std::move(row));
  }

 private:
  std::vector<T> x_;
  std::vector<std::vector<T>> B_;
  std::vector<std::vector<long>> binom_;
};

// Table B[k][a] for 0 <= a <= k <= kmax from x = (x_1, ..., x_kmax) (x[0] is x_1).
// Precondition: x.size() >= kmax.
template <class T>
std::vector<std::vector<T>> partial_bell_table(const std::vector<T>& x, int kmax) {
  if (static_cast<int>(x.size()) < kmax) throw std::invalid_argument("partial_bell_table: too few arguments");
  BellRows<T> rows;
  for (int k = 0; k < kmax; ++k) rows.push(x[static_cast<std::size_t>(k)]);
  std::vector<std::vector<T>> B(static_cast<std::size_t>(kmax) + 1);
  for (int k = 0; k <= kmax; ++k)
    for (int a = 0; a <= k; ++a) B[k].push_back(rows(k, a));
  return B;
}

// B_{k,a}(x_1, ..., x_{k-a+1}); x may be longer, extra entries are ignored.
// Precondition: 0 <= a <= k, x.size() >= k - a + 1.
template <class T>
T partial_bell(int k, int a, std::vector<T> x) {
  if (a < 0 || a > k) throw std::invalid_argument("partial_bell: need 0 <= a <= k");
  if (k == 0) return T(1L);
  if (a == 0) return T(0L);
  // Only x_1..x_{k-a+1} may enter; pad the rest with zeros so the table recurrence applies.
  std::size_t need = static_cast<std::size_t>(k - a + 1);
  if (x.size() < need) throw std::invalid_argument("partial_bell: too few arguments");
  x.resize(static_cast<std::size_t>(k), T(0L));
  for (std::size_t i = need; i < x.size(); ++i) x[i] = T(0L);
  return partial_bell_table(x, k)[k][a];
}

}  // namespace pbound
