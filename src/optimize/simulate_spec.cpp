#include "optimize/simulate_spec.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "input/simulation_spec.h"

namespace pbound {

namespace {
double norm_at(const Trajectory& tr, std::size_t k) {
  double s = 0;
  for (int i = 0; i < tr.n; ++i) s += tr.state(k, i) * tr.state(k, i);
  return std::sqrt(s);
}

// The recorded time closest to t.
std::size_t index_near(const Trajectory& tr, double t) {
  auto it = std::lower_bound(tr.t.begin(), tr.t.end(), t);
  if (it == tr.t.end()) return tr.size() - 1;
  return static_cast<std::size_t>(it - tr.t.begin());
}

void judge_convergence(SimulationResult& r) {
  r.converged = true;
  r.measured_decay_rate = INFINITY;
  for (const Trajectory& tr : r.runs) {
    double x0 = 0;
    for (double v : tr.x0) x0 += v * v;
    x0 = std::sqrt(x0);
    if (!tr.finite || tr.size() < 2) {
      r.converged = false;
      r.measured_decay_rate = -INFINITY;
      continue;
    }
    if (tr.final_distance > kConvergedShare * x0) r.converged = false;
    const std::size_t half = index_near(tr, r.t_end / 2), end = tr.size() - 1;
    const double a = norm_at(tr, half), b = norm_at(tr, end), dt = tr.t[end] - tr.t[half];
    if (a > 0 && b > 0 && dt > 0) r.measured_decay_rate = std::min(r.measured_decay_rate, std::log(a / b) / dt);
  }
}
}  // namespace

SimulationResult simulate_spec(const json& spec, const CertifiedLoop& c, const SimulateRequest& req) {
  const int n = c.loop.n;
  SimulationSetup setup = parse_simulation_setup(spec, n);
  SimulationResult r;
  const bool given = req.t_end || (spec.contains("simulation") && spec["simulation"].contains("t_end"));
  r.horizon_chosen = !given && c.certified();
  if (req.t_end) r.t_end = check_horizon(*req.t_end, "--t-end");
  else if (r.horizon_chosen) {
    const double rate = local_decay_rate(c);
    r.t_end = rate > 0 ? std::clamp(kDecayTimes / rate, kMinHorizon, kMaxHorizon) : kMaxHorizon;
  } else r.t_end = setup.t_end;
  if (!(req.record_dt >= 0 && req.record_dt <= r.t_end))
    throw InputError("--dt", "must be in [0, t_end] (0: record every integrator step)");
  std::vector<std::vector<double>> x0s;
  for (std::size_t k = 0; k < req.x0.size(); ++k) x0s.push_back(parse_state_text(req.x0[k], n, "--x0"));
  if (x0s.empty()) x0s = default_initial_conditions(setup, n);
  if (x0s.size() > 1000) throw InputError("--x0", "at most 1000 initial conditions");
  r.first_is_highlight = !req.x0.empty() || !setup.x0.empty();
  SimulationOptions o;
  const double per_time = c.loop.n + c.loop.p + 2;  // t, x, U..U^(p)
  // A chosen horizon stays within what a --dt grid can record.
  const double grid_horizon = req.record_dt > 0 ? 0.9 * o.max_doubles / (per_time * x0s.size()) * req.record_dt : kMaxHorizon;
  if (r.horizon_chosen) r.t_end = std::min(r.t_end, grid_horizon);
  if (req.record_dt > 0 && (r.t_end / req.record_dt + 1) * per_time * x0s.size() > o.max_doubles)
    throw InputError("--dt", "the grid needs more than " + std::to_string(static_cast<long>(o.max_doubles / per_time)) +
                                 " recorded times in all; use a larger --dt, a shorter horizon or fewer --x0");
  o.progress = req.progress;
  for (;;) {
    o.t_end = r.t_end;
    o.record_dt = req.record_dt > 0 || req.record_points <= 0 ? req.record_dt : r.t_end / req.record_points;
    try {
      r.runs = simulate(c.loop, x0s, o);
    } catch (const RecordLimit&) {
      throw InputError(req.t_end || r.horizon_chosen ? "--t-end" : "simulation.t_end",
                       "the runs need more than " + std::to_string(static_cast<long>(o.max_doubles / per_time)) +
                           " recorded times in all; shorten the horizon (--t-end), use fewer --x0 or a larger --dt");
    }
    judge_convergence(r);
    if (r.converged || !r.horizon_chosen || r.t_end >= std::min(kMaxHorizon, grid_horizon)) break;
    r.t_end = std::min({kMaxHorizon, grid_horizon, 4 * r.t_end});
  }
  return r;
}

std::string bounds_verdict_text(const SimulationResult& r, const CertifiedLoop& c) {
  const bool within = within_certified_bounds(r, c);
  if (r.converged) return std::string("every run within the certified bounds: ") + (within ? "yes" : "NO");
  // +inf: no run recorded two times in its second half (a huge gain takes very few steps).
  const std::string rate = r.measured_decay_rate == INFINITY ? std::string("not measurable, too few recorded times")
                                                             : fmt::format("{:.3g}{}", r.measured_decay_rate, r.measured_decay_rate < 0 ? ", |x| grows" : "");
  return fmt::format("the runs have NOT converged by t_end = {:g} (measured decay rate of |x| over the second half: {}); "
                     "within the certified bounds up to t_end: {}, which says nothing about later times (raise --t-end)",
                     r.t_end, rate, within ? "yes" : "NO");
}

bool within_certified_bounds(const SimulationResult& r, const CertifiedLoop& c) {
  for (const auto& tr : r.runs)
    for (std::size_t j = 0; j < c.bound.size() && j < tr.max_abs.size(); ++j)
      if (Rational(tr.max_abs[j]) > c.bound[j]) return false;
  return true;
}

}  // namespace pbound
