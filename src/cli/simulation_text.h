#pragma once
// Rendering of simulations: the CSV of every recorded time, the JSON and the text summary.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "optimize/simulate_spec.h"

namespace pbound {

// Header run,t,x1..xn,U,U1..Up (U1 = U', ...); one row per recorded time, %.17g.
std::string trajectories_csv(const SimulationResult& r);
// "U", "U'", "U''", "U^(3)", ...
std::string signal_name(int j);
// The summary `simulate --json` prints (the trajectories go to the CSV).
nlohmann::json simulation_json(const CertifiedLoop& c, const SimulationResult& r);
void print_simulation(std::ostream& out, const CertifiedLoop& c, const SimulationResult& r);

}  // namespace pbound
