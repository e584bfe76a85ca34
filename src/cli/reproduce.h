#pragma once
// The sections of `pbound reproduce`, one per example of the paper's Section 4.
#include <ostream>

namespace pbound {

// Section 4.1: the triple integrator, the printed bound polynomials against the engine's.
void reproduce_triple_integrator(std::ostream& out);

}  // namespace pbound
