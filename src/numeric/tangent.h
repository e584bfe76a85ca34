#pragma once
// Forward-mode derivative scalar: a value and its derivative along one direction.
// Running the jet code on Tangent with the seed e_i gives d U^(j) / d x_i exactly (up to
// floating-point rounding, with no truncation error), which the Ipopt polish uses as gradient.
#include <cmath>

namespace pbound {

struct Tangent {
  double v = 0, d = 0;
  Tangent() = default;
  Tangent(double value) : v(value), d(0) {}  // NOLINT: constants have zero derivative
  Tangent(double value, double deriv) : v(value), d(deriv) {}
  Tangent& operator+=(const Tangent& o) { v += o.v; d += o.d; return *this; }
  Tangent& operator-=(const Tangent& o) { v -= o.v; d -= o.d; return *this; }
  Tangent& operator*=(const Tangent& o) { d = d * o.v + v * o.d; v *= o.v; return *this; }
  Tangent& operator/=(const Tangent& o) { v /= o.v; d = (d - v * o.d) / o.v; return *this; }
};
inline Tangent operator+(Tangent a, const Tangent& b) { return a += b; }
inline Tangent operator-(Tangent a, const Tangent& b) { return a -= b; }
inline Tangent operator-(const Tangent& a) { return {-a.v, -a.d}; }
inline Tangent operator*(Tangent a, const Tangent& b) { return a *= b; }
inline Tangent operator/(Tangent a, const Tangent& b) { return a /= b; }
inline Tangent sqrt(const Tangent& a) {
  double s = std::sqrt(a.v);
  return {s, s > 0 ? a.d / (2 * s) : 0.0};
}

}  // namespace pbound
