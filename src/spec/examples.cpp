#include "spec/examples.h"

#include <cstdlib>

#ifndef PBOUND_EXAMPLES_DIR
#error "PBOUND_EXAMPLES_DIR must name the examples folder (CMakeLists.txt sets it)"
#endif

namespace pbound {

std::string examples_dir() {
  const char* env = std::getenv("PBOUND_EXAMPLES");
  return env && *env ? std::string(env) : std::string(PBOUND_EXAMPLES_DIR);
}

json load_example(const std::string& name) { return load_spec_file(examples_dir() + "/" + name + ".json"); }

ChainProblem paper_triple_integrator() { return parse_chain_problem(load_example("triple_integrator")); }

SkewProblem paper_harmonic_oscillator() {
  SkewProblem pr = parse_skew_problem(load_example("harmonic_oscillator"));
  pr.beta.reset();
  return pr;
}

}  // namespace pbound
