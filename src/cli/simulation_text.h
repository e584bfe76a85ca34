#pragma once
// Rendering of simulations: the CSV of every recorded time and the text summary.
#include <ostream>
#include <string>

#include "optimize/simulate_spec.h"

namespace pbound {

// Header run,t,x1..xn,U,U1..Up (U1 = U', ...); one row per recorded time, %.17g.
std::string trajectories_csv(const SimulationResult& r);
// "U", "U'", "U''", "U^(3)", ...
std::string signal_name(int j);
void print_simulation(std::ostream& out, const CertifiedLoop& c, const SimulationResult& r);

}  // namespace pbound
