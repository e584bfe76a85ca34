#include "optimize/simulate_spec.h"

#include "spec/simulation_spec.h"

namespace pbound {

SimulationResult simulate_spec(const json& spec, const CertifiedLoop& c, const SimulateRequest& req) {
  const int n = c.loop.n;
  SimulationSetup setup = parse_simulation_setup(spec, n);
  SimulationResult r;
  r.t_end = req.t_end ? check_horizon(*req.t_end, "--t-end") : setup.t_end;
  if (!(req.record_dt >= 0 && req.record_dt <= r.t_end))
    throw InputError("--dt", "must be in [0, t_end] (0: record every integrator step)");
  std::vector<std::vector<double>> x0s;
  for (std::size_t k = 0; k < req.x0.size(); ++k) x0s.push_back(parse_state_text(req.x0[k], n, "--x0"));
  if (x0s.empty()) x0s = default_initial_conditions(setup, n);
  if (x0s.size() > 1000) throw InputError("--x0", "at most 1000 initial conditions");
  r.first_is_highlight = !req.x0.empty() || !setup.x0.empty();
  SimulationOptions o;
  o.t_end = r.t_end;
  const double per_time = c.loop.n + c.loop.p + 2;  // t, x, U..U^(p)
  if (req.record_dt > 0 && (r.t_end / req.record_dt + 1) * per_time * x0s.size() > o.max_doubles)
    throw InputError("--dt", "the grid needs more than " + std::to_string(static_cast<long>(o.max_doubles / per_time)) +
                                 " recorded times in all; use a larger --dt, a shorter horizon or fewer --x0");
  o.record_dt = req.record_dt > 0 || req.record_points <= 0 ? req.record_dt : r.t_end / req.record_points;
  o.progress = req.progress;
  try {
    r.runs = simulate(c.loop, x0s, o);
  } catch (const RecordLimit&) {
    throw InputError(req.t_end ? "--t-end" : "simulation.t_end",
                     "the runs need more than " + std::to_string(static_cast<long>(o.max_doubles / per_time)) +
                         " recorded times in all; shorten the horizon, use fewer --x0 or a larger --dt");
  }
  return r;
}

bool within_certified_bounds(const SimulationResult& r, const CertifiedLoop& c) {
  for (const auto& tr : r.runs)
    for (std::size_t j = 0; j < c.bound.size() && j < tr.max_abs.size(); ++j)
      if (Rational(tr.max_abs[j]) > c.bound[j]) return false;
  return true;
}

}  // namespace pbound
