#pragma once
// `pbound simulate` for a spec: the certified closed loop (optimize/certified_loop.h), the
// initial conditions (--x0, else the default set of input/simulation_spec.h) and the runs.
#include <optional>
#include <string>
#include <vector>

#include "numeric/simulate.h"
#include "optimize/certified_loop.h"

namespace pbound {

struct SimulateRequest {
  std::vector<std::string> x0;    // --x0 texts "a,b,c"; empty: the default set
  std::optional<double> t_end;    // --t-end; empty: the spec's simulation.t_end, else chosen from the decay (below)
  double record_dt = 0;           // --dt: also record t = k dt; 0: the accepted steps only
  double record_points = 0;       // > 0 (and record_dt = 0): record at t_end / record_points intervals
  std::function<void(std::size_t, std::size_t, double)> progress;
};

struct SimulationResult {
  double t_end = 0;
  bool horizon_chosen = false;      // t_end was chosen from the loop's decay (neither --t-end nor simulation.t_end)
  bool first_is_highlight = false;  // the first run is the spec's (or the user's first) x0
  std::vector<Trajectory> runs;
  // Every run ended within kConvergedShare of its |x0| (and finite): the figure shows the
  // whole transient. Otherwise the runs say nothing about later times.
  bool converged = false;
  // The slowest run's measured decay rate of |x|, ln(|x(t_end / 2)| / |x(t_end)|) / (t_end / 2)
  // (negative: |x| grows), numerical.
  double measured_decay_rate = 0;
};

// A run has converged when |x(t_end)| <= kConvergedShare |x0|.
constexpr double kConvergedShare = 1e-3;
// Without a horizon, t_end = clamp(kDecayTimes / rate, kMinHorizon, kMaxHorizon) for the loop's
// local decay rate (optimize/decay_rate.h), multiplied by 4 (up to kMaxHorizon) while the runs
// have not converged: the saturated phase of a nonlinear loop can last much longer.
constexpr double kDecayTimes = 12, kMinHorizon = 20, kMaxHorizon = 1e5;

// Throws InputError on bad options or a bad "simulation" block.
SimulationResult simulate_spec(const nlohmann::json& spec, const CertifiedLoop& c, const SimulateRequest& req);

// True when max |U^(j)| along every run is <= the certified bound[j] (loops with a certificate),
// over the simulated horizon only.
bool within_certified_bounds(const SimulationResult& r, const CertifiedLoop& c);

// "every run within the certified bounds: yes", or, when the runs have not converged, that this
// holds up to t_end only, with the measured decay rate.
std::string bounds_verdict_text(const SimulationResult& r, const CertifiedLoop& c);

}  // namespace pbound
