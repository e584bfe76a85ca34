#pragma once
// The shipped examples (examples/*.json) are the one definition of the paper's worked problems;
// reproduce, tests and benchmarks load them from there.
#include <string>

#include "certify/chain_certificate.h"
#include "certify/skew_problem.h"
#include "input/spec.h"

namespace pbound {

// The folder holding the examples: $PBOUND_EXAMPLES when set, else the source tree's examples/,
// else (an installed binary whose sources are gone) the installed share/pbound/examples.
std::string examples_dir();

// examples_dir()/name.json, parsed. Throws InputError("spec", ...) when missing or malformed.
json load_example(const std::string& name);

// Section 4.1: examples/triple_integrator.json (n = 3, p = 2, R = (2, 20, 18), the paper's quartic,
// mu^max = (1/12, 2/5), lambda = 13/2).
ChainProblem paper_triple_integrator();

// Section 4.2: examples/harmonic_oscillator.json without its beta (certify finds the largest).
SkewProblem paper_harmonic_oscillator();

}  // namespace pbound
