#include "numeric/simulate.h"

#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <stdexcept>

#include "numeric/jets.h"

namespace pbound {

namespace {
namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

// Thrown from the vector field when the state is no longer finite; ends that run only.
struct LeftTheDoubles {};

class Run {
 public:
  Run(const ClosedLoop& loop, Trajectory& tr) : loop_(loop), jet_(loop, loop.p), tr_(tr), D_(loop.p + 1) {
    for (const auto& row : loop.A) {
      std::vector<double> r;
      for (const Rational& a : row) r.push_back(a.get_d());
      A_.push_back(r);
    }
    for (const Rational& v : loop.b) b_.push_back(v.get_d());
    tr_.max_abs.assign(loop.p + 1, 0.0);
  }

  void field(const State& x, State& dx, double) {
    for (double v : x)
      if (!std::isfinite(v)) throw LeftTheDoubles{};
    double u = jet_.feedback(x.data());
    for (int i = 0; i < loop_.n; ++i) {
      double s = b_[i] * u;
      for (int c = 0; c < loop_.n; ++c) s += A_[i][c] * x[c];
      dx[i] = s;
    }
  }

  void record(const State& x, double t) {
    jet_.derivatives(x.data(), D_.data());
    tr_.t.push_back(t);
    tr_.x.insert(tr_.x.end(), x.begin(), x.end());
    for (int j = 0; j <= loop_.p; ++j) {
      tr_.U.push_back(D_[j]);
      tr_.max_abs[j] = std::max(tr_.max_abs[j], std::fabs(D_[j]));
    }
  }

 private:
  const ClosedLoop& loop_;
  JetEvaluator<double> jet_;
  Trajectory& tr_;
  std::vector<double> D_;
  std::vector<std::vector<double>> A_;
  std::vector<double> b_;
};
// Dormand-Prince 5(4) with dense output, driven step by step so that both the accepted steps
// (where the signal changes fast the steps are short: narrow peaks of U^(j) are seen) and the
// grid t = k dt (evenly spaced points for plots, by the stepper's 4th-order interpolation) are
// recorded, in increasing time. The last step is shortened to end at t_end exactly.
template <class System, class Observer>
void integrate(System& system, const State& x0, const SimulationOptions& o, Observer& observer, long& steps) {
  auto st = odeint::make_dense_output(o.abs_tol, o.rel_tol, odeint::runge_kutta_dopri5<State>());
  const double end_slack = 1e-12 * o.t_end;
  st.initialize(x0, 0.0, std::min(1e-3, o.t_end));
  observer(x0, 0.0);
  long grid = 1;
  State between(x0.size());
  while (o.t_end - st.current_time() > end_slack) {
    if (st.current_time() + st.current_time_step() > o.t_end)
      st.initialize(st.current_state(), st.current_time(), o.t_end - st.current_time());
    st.do_step(system);
    ++steps;
    const double t = st.current_time();
    for (; o.record_dt > 0 && grid * o.record_dt < t - end_slack; ++grid) {
      st.calc_state(grid * o.record_dt, between);
      observer(between, grid * o.record_dt);
    }
    if (o.record_dt > 0 && std::fabs(grid * o.record_dt - t) <= end_slack) ++grid;  // the step ends on the grid
    observer(st.current_state(), t);
  }
}
}  // namespace

std::vector<Trajectory> simulate(const ClosedLoop& loop, const std::vector<std::vector<double>>& x0s,
                                 const SimulationOptions& o) {
  if (!(o.t_end > 0)) throw std::invalid_argument("simulate: t_end must be > 0");
  std::vector<Trajectory> out;
  std::size_t stored = 0;
  const std::size_t per_time = 1 + loop.n + loop.p + 1;
  for (std::size_t r = 0; r < x0s.size(); ++r) {
    if (static_cast<int>(x0s[r].size()) != loop.n) throw std::invalid_argument("simulate: x0 has the wrong dimension");
    Trajectory tr;
    tr.n = loop.n;
    tr.p = loop.p;
    tr.x0 = x0s[r];
    Run run(loop, tr);
    auto system = [&run](const State& x, State& dx, double t) { run.field(x, dx, t); };
    auto observer = [&](const State& x, double t) {
      if ((stored += per_time) > o.max_doubles)
        throw RecordLimit("simulate: more than " + std::to_string(o.max_doubles / per_time) + " recorded times");
      run.record(x, t);
      if (o.progress) o.progress(r, x0s.size(), t);
    };
    try {
      integrate(system, x0s[r], o, observer, tr.steps);
    } catch (const LeftTheDoubles&) {
      tr.finite = false;
    }
    double d2 = 0;
    for (int i = 0; i < loop.n && !tr.x.empty(); ++i) d2 += std::pow(tr.x[tr.x.size() - loop.n + i], 2);
    tr.final_distance = tr.finite ? std::sqrt(d2) : INFINITY;
    out.push_back(std::move(tr));
  }
  return out;
}

}  // namespace pbound
