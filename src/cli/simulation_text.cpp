#include "cli/simulation_text.h"

#include <cmath>
#include <fmt/format.h>

#include "cli/design_file.h"
#include "json/exact_field.h"
#include "optimize/measure_run.h"

namespace pbound {

std::string signal_name(int j) {
  if (j <= 3) return "U" + std::string(j, '\'');
  return "U^(" + std::to_string(j) + ")";
}

std::string trajectories_csv(const SimulationResult& r) {
  std::string s;
  if (r.runs.empty()) return s;
  const int n = r.runs[0].n, p = r.runs[0].p;
  s += "run,t";
  for (int i = 1; i <= n; ++i) s += ",x" + std::to_string(i);
  s += ",U";
  for (int j = 1; j <= p; ++j) s += ",U" + std::to_string(j);
  s += "\n";
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    const Trajectory& tr = r.runs[k];
    for (std::size_t m = 0; m < tr.size(); ++m) {
      s += fmt::format("{},{:.17g}", k + 1, tr.t[m]);
      for (int i = 0; i < n; ++i) s += fmt::format(",{:.17g}", tr.state(m, i));
      for (int j = 0; j <= p; ++j) s += fmt::format(",{:.17g}", tr.signal(m, j));
      s += "\n";
    }
  }
  return s;
}

void print_simulation(std::ostream& out, const CertifiedLoop& c, const SimulationResult& r) {
  out << "system:   " << c.system_type << "\n";
  out << "feedback: " << c.loop.description << "\n";
  if (!c.gain_name.empty()) out << c.gain_name << " = " << c.gain_value << "\n";
  out << certificate_line(c) << "\n";
  out << "t in [0, " << r.t_end << "]" << (r.horizon_chosen ? " (chosen from the loop's decay)" : "")
      << ", Dormand-Prince 5(4), tolerances 1e-10; U^(j) from the jets at each recorded state\n";
  const int p = c.loop.p;
  std::string head = fmt::format("{:>4}  {:<36} {:>7}", "run", "x0", "steps");
  for (int j = 0; j <= p; ++j) head += fmt::format(" {:>12}", "max|" + signal_name(j) + "|");
  head += fmt::format(" {:>12}", "|x(t_end)|");
  out << "\n" << head << "\n";
  if (!c.bound.empty()) {
    std::string line = fmt::format("{:>4}  {:<36} {:>7}", "", "certified <=", "");
    for (const Rational& b : c.bound) line += fmt::format(" {:>12}", decimal_up(b, 6));
    out << line << "\n";
  }
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    const Trajectory& tr = r.runs[k];
    std::string x0;
    for (std::size_t i = 0; i < tr.x0.size(); ++i) x0 += (i ? ", " : "(") + fmt::format("{:.7g}", tr.x0[i]);
    x0 += ")";
    std::string line = fmt::format("{:>4}  {:<36} {:>7}", k + 1, x0, tr.steps);
    for (double m : tr.max_abs) line += fmt::format(" {:>12.6g}", m);
    line += tr.finite ? fmt::format(" {:>12.3g}", tr.final_distance) : fmt::format(" {:>12}", "(overflow)");
    out << line << "\n";
  }
  if (!c.bound.empty()) out << "\n" << bounds_verdict_text(r, c) << "\n";
}

nlohmann::json simulation_json(const CertifiedLoop& c, const SimulationResult& r) {
  nlohmann::json j;
  j["system"] = c.system_type;
  j["feedback"] = c.loop.description;
  if (!c.gain_name.empty()) put_exact(j, c.gain_name, c.gain);
  if (c.certified()) j["certificate"] = {{"kind", c.certificate}, {"note", c.certificate_note}};
  j["t_end"] = r.t_end;
  j["note"] = "max_abs[j] is the largest |U^(j)| at the recorded times (jets at the integrator's states); "
              "certified[j] is the certificate's bound.";
  if (!c.bound.empty()) {
    put_exact(j, "certified", c.bound, Rounding::Up);
    j["within_certified_bounds"] = within_certified_bounds(r, c);
  }
  j["converged"] = r.converged;
  j["measured_decay_rate"] = std::isfinite(r.measured_decay_rate) ? nlohmann::json(r.measured_decay_rate) : nlohmann::json(nullptr);
  j["horizon_chosen"] = r.horizon_chosen;
  j["runs"] = nlohmann::json::array();
  for (const auto& tr : r.runs) {
    nlohmann::json t;
    t["x0"] = tr.x0;
    t["max_abs"] = tr.max_abs;
    t["final_distance"] = tr.finite ? nlohmann::json(tr.final_distance) : nlohmann::json(nullptr);  // null: the run overflowed
    t["steps"] = tr.steps;
    t["recorded_times"] = tr.size();
    t["finite"] = tr.finite;
    j["runs"].push_back(t);
  }
  return j;
}
}  // namespace pbound
