#pragma once
// The two feedbacks the paper shows NOT to be p-bounded for p >= 1, as closed loops to measure:
//
// * ssy_double_integrator (Remark 1): x1' = x2, x2' = u, u = -a sigma1(b x2) - c sigma2(d (x1 + x2)),
//   the [SSY] linear combination of saturations. Spec:
//     {"system": {"type": "ssy_double_integrator"}, "p": 1, "a": "1", "b": "1", "c": "1", "d": "1",
//      "saturation": {...} | [{sigma1}, {sigma2}]}
// * oscillator_saturated (Section 2.3): x1' = omega x2, x2' = -omega x1 + u, u = -sigma(x2).
//   Spec: {"system": {"type": "oscillator_saturated"}, "p": 1, "omega": "1", "saturation": {...}}
//   (omega defaults to 1, the oscillator of Section 2.3; Section 4.2 uses omega = 5).
// Numbers are exact; a, b, c, d, omega > 0; 1 <= p <= 8; each sigma must be in S(p).
// Throws InputError naming the field.
#include "numeric/closed_loop.h"
#include "input/spec.h"

namespace pbound {

ClosedLoop parse_ssy_double_integrator(const json& spec);
ClosedLoop parse_oscillator_saturated(const json& spec);

}  // namespace pbound
