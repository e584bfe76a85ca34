#pragma once
// `pbound simulate` for a spec: the certified closed loop (optimize/certified_loop.h), the
// initial conditions (--x0, else the default set of spec/simulation_spec.h) and the runs.
#include <optional>
#include <string>
#include <vector>

#include "numeric/simulate.h"
#include "optimize/certified_loop.h"

namespace pbound {

struct SimulateRequest {
  std::vector<std::string> x0;    // --x0 texts "a,b,c"; empty: the default set
  std::optional<double> t_end;    // --t-end; empty: the spec's simulation.t_end or the default
  double record_dt = 0;           // --dt: also record t = k dt; 0: the accepted steps only
  double record_points = 0;       // > 0 (and record_dt = 0): record at t_end / record_points intervals
  std::function<void(std::size_t, std::size_t, double)> progress;
};

struct SimulationResult {
  double t_end = 0;
  bool first_is_highlight = false;  // the first run is the spec's (or the user's first) x0
  std::vector<Trajectory> runs;
};

// Throws InputError on bad options or a bad "simulation" block.
SimulationResult simulate_spec(const nlohmann::json& spec, const CertifiedLoop& c, const SimulateRequest& req);

// True when max |U^(j)| along every run is <= the certified bound[j] (loops with a certificate).
bool within_certified_bounds(const SimulationResult& r, const CertifiedLoop& c);

}  // namespace pbound
