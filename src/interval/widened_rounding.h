#pragma once
// A rounding policy for Boost.Interval that never touches the FPU's rounding mode.
//
// Every operation is computed once in the default mode (round to nearest, which IEEE 754
// makes correctly rounded for + - * / and sqrt: the result r is within half an ulp of the
// exact value v), and then moved one double outward: v lies in [pred(r), succ(r)]. This
// costs one ulp of width per operation, negligible beside the boxes' widths, and is about four
// times faster than switching the rounding mode around every operation (the previous policy
// spent three quarters of the branch-and-bound's time in fesetround/fegetround).
//
// Precondition: the calling thread is in round-to-nearest mode (the C default; pbound never
// changes it, and CGAL restores it after its own interval filters).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace pbound {

struct WidenedRounding {
  // The next double above x (x itself for +inf and NaN), by stepping the bit pattern.
  static double succ(double x) {
    if (!(x < std::numeric_limits<double>::infinity())) return x;  // +inf, NaN
    if (x == 0) return std::numeric_limits<double>::denorm_min();
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    b += x > 0 ? 1 : -1;  // the magnitude grows for x > 0 and shrinks for x < 0
    std::memcpy(&x, &b, sizeof b);
    return x;
  }
  static double pred(double x) { return -succ(-x); }

  double add_down(double a, double b) { return pred(a + b); }
  double add_up(double a, double b) { return succ(a + b); }
  double sub_down(double a, double b) { return pred(a - b); }
  double sub_up(double a, double b) { return succ(a - b); }
  double mul_down(double a, double b) { return pred(a * b); }
  double mul_up(double a, double b) { return succ(a * b); }
  double div_down(double a, double b) { return pred(a / b); }
  double div_up(double a, double b) { return succ(a / b); }
  double sqrt_down(double a) { return a == 0 ? 0.0 : pred(std::sqrt(a)); }
  double sqrt_up(double a) { return a == 0 ? 0.0 : succ(std::sqrt(a)); }
  double median(double a, double b) { return 0.5 * a + 0.5 * b; }
  double int_down(double a) { return std::floor(a); }
  double int_up(double a) { return std::ceil(a); }
  template <class U>
  double conv_down(U a) { return pred(static_cast<double>(a)); }
  template <class U>
  double conv_up(U a) { return succ(static_cast<double>(a)); }
  double force_rounding(double a) { return a; }
  typedef WidenedRounding unprotected_rounding;
};

}  // namespace pbound
