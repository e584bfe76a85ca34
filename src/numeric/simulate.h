#pragma once
// Closed-loop trajectories x' = A x + b nu(x), recorded with the control signal and its
// derivatives U, U', ..., U^(p) at every recorded time. The derivatives come from the jets
// (numeric/jets.h: exact Taylor coefficients of U along the flow at the recorded state), not
// from finite differences. Integration: Boost.Odeint's Dormand-Prince 5(4) with step-size
// control at tight tolerances. This is numerics for looking at the loop, not a proof: the
// certified bounds come from the certificates alone.
#include <functional>
#include <stdexcept>
#include <vector>

#include "numeric/closed_loop.h"

namespace pbound {

struct SimulationOptions {
  double t_end = 100;
  double abs_tol = 1e-10, rel_tol = 1e-10;
  // Every accepted step is recorded; with record_dt > 0 also t = dt, 2 dt, ... (dense output).
  double record_dt = 0;
  // At most this many stored doubles over all runs (t, x and U per recorded time); beyond it
  // simulate throws RecordLimit rather than exhaust memory (400 MB by default).
  std::size_t max_doubles = 50000000;
  // Called after each recorded time (run index, number of runs, t); for progress lines. May be empty.
  std::function<void(std::size_t, std::size_t, double)> progress;
};

// One run, stored row by row: time k has t[k], state x[k n .. k n + n), signals U[k (p+1) + j].
struct Trajectory {
  int n = 0, p = 0;
  std::vector<double> x0;
  std::vector<double> t, x, U;
  std::vector<double> max_abs;  // [j] = max over the recorded times of |U^(j)|
  double final_distance = 0;    // |x(t_end)| (Euclidean)
  long steps = 0;               // accepted integrator steps
  bool finite = true;           // false: the state left the doubles; the run stopped there

  std::size_t size() const { return t.size(); }
  double state(std::size_t k, int i) const { return x[k * n + i]; }
  double signal(std::size_t k, int j) const { return U[k * (p + 1) + j]; }
};

struct RecordLimit : std::length_error {
  using std::length_error::length_error;
};

// Precondition: every x0 has loop.n entries; options.t_end > 0. Throws RecordLimit.
std::vector<Trajectory> simulate(const ClosedLoop& loop, const std::vector<std::vector<double>>& x0s,
                                 const SimulationOptions& options);

}  // namespace pbound
