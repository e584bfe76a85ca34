#include "catalog/examples.h"

#include <cstdlib>
#include <filesystem>

#if !defined(PBOUND_EXAMPLES_DIR) || !defined(PBOUND_INSTALLED_EXAMPLES_DIR)
#error "PBOUND_EXAMPLES_DIR and PBOUND_INSTALLED_EXAMPLES_DIR must name the examples folders (CMakeLists.txt sets them)"
#endif

namespace pbound {

std::string examples_dir() {
  const char* env = std::getenv("PBOUND_EXAMPLES");
  if (env && *env) return env;
  // The source tree's, else the copy `make install` put beside an installed binary.
  std::error_code ec;
  if (std::filesystem::is_directory(PBOUND_EXAMPLES_DIR, ec)) return PBOUND_EXAMPLES_DIR;
  return PBOUND_INSTALLED_EXAMPLES_DIR;
}

json load_example(const std::string& name) { return load_spec_file(examples_dir() + "/" + name + ".json"); }

ChainProblem paper_triple_integrator() { return parse_chain_problem(load_example("triple_integrator")); }

SkewProblem paper_harmonic_oscillator() {
  SkewProblem pr = parse_skew_problem(load_example("harmonic_oscillator"));
  pr.beta.reset();
  return pr;
}

}  // namespace pbound
