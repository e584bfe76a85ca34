#pragma once
// Polynomial operations that only the producer uses (poly_producer.cpp, mpoly_producer.cpp).
#include <vector>

#include "exact/mpoly.h"
#include "exact/poly.h"

namespace pbound {

// Primitive integer polynomial with the same roots (content removed, positive leading term
// not enforced). Used by exact root isolation.
std::vector<Integer> integer_multiple(const QPoly& p);

// The Lie derivative sum_i (dP/dv_i) F_i of P along the polynomial vector field F (one
// component per variable): the time derivative of P along the solutions of v' = F(v).
MPoly lie_derivative(const MPoly& P, const std::vector<MPoly>& field);

}  // namespace pbound
