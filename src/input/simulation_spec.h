#pragma once
// Initial conditions and horizon for `pbound simulate` and `pbound report`.
//
// A spec may carry {"simulation": {"x0": [[...], ...], "t_end": "400"}}: the states the paper
// simulates (the first is the one its figures draw in black) and the horizon. Without --x0 on
// the command line, the runs are the default set of kDefaultRuns states:
//   with simulation.x0: its states, then c x0[0] for c = 0.9, 0.8, ..., 0.1 (scaled copies of
//   the paper's state, the grey curves of the figures), up to kDefaultRuns states;
//   without: pseudo-random states uniform in [-1, 1]^n (std::mt19937, seed 1).
// The horizon is --t-end, else simulation.t_end, else kDefaultTEnd.
#include <string>
#include <vector>

#include "input/spec.h"

namespace pbound {

constexpr std::size_t kDefaultRuns = 10;
constexpr double kDefaultTEnd = 100;

struct SimulationSetup {
  std::vector<std::vector<double>> x0;  // the spec's states (may be empty)
  double t_end = kDefaultTEnd;
};

// Reads spec["simulation"] for a system of dimension n. Throws InputError naming the field.
SimulationSetup parse_simulation_setup(const json& spec, int n);

// The default set described above.
std::vector<std::vector<double>> default_initial_conditions(const SimulationSetup& setup, int n);

// "a,b,c" (each an exact number: 446.7937, -1/3, 2) as doubles; n entries. Throws InputError(field, ...).
std::vector<double> parse_state_text(const std::string& text, int n, const std::string& field);

// A horizon given on the command line or in a spec: 0 < T <= 1e6.
double check_horizon(double t_end, const std::string& field);

}  // namespace pbound
