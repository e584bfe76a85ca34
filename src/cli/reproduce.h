#pragma once
// The sections of `pbound reproduce`, one per example of the paper's Section 4.
#include <ostream>

namespace pbound {

// Section 4.1: the triple integrator, the printed bound polynomials against the engine's.
void reproduce_triple_integrator(std::ostream& out);

// Section 4.2: the harmonic oscillator, the paper's beta and bound beside the engine's certificate.
void reproduce_harmonic_oscillator(std::ostream& out);
// Certified vs measured sups (triple integrator, oscillator) and the failing feedbacks' growth.
void reproduce_conservativeness(std::ostream& out);
// The paper's two examples tuned on tight certificates (about 1.5 minutes on this machine).
void reproduce_tight(std::ostream& out);

}  // namespace pbound
