#include "input/simulation_spec.h"
#include "exact/rational_convert.h"

#include <cmath>
#include <random>
#include <sstream>

namespace pbound {

namespace {
// States beyond this magnitude are refused: the simulation is in doubles and the plots would
// say nothing useful.
constexpr double kMaxStateMagnitude = 1e12;

double state_entry(const json& v, const std::string& field) {
  double d = nearest_double(parse_exact(v, field));
  if (!(std::fabs(d) <= kMaxStateMagnitude)) throw InputError(field, "must have magnitude <= 1e12");
  return d;
}
}  // namespace

double check_horizon(double t_end, const std::string& field) {
  if (!(t_end > 0 && t_end <= 1e6)) throw InputError(field, "must be a time in (0, 1e6]");
  return t_end;
}

SimulationSetup parse_simulation_setup(const json& spec, int n) {
  SimulationSetup s;
  if (!spec.contains("simulation")) return s;
  const json& sim = spec["simulation"];
  if (!sim.is_object()) throw InputError("simulation", "must be an object {\"x0\": [[...]], \"t_end\": T}");
  reject_unknown_keys(sim, {"x0", "t_end"}, "simulation");
  if (sim.contains("t_end")) s.t_end = check_horizon(parse_exact(sim["t_end"], "simulation.t_end").get_d(), "simulation.t_end");
  if (sim.contains("x0")) {
    const json& list = sim["x0"];
    if (!list.is_array() || list.size() > 1000) throw InputError("simulation.x0", "must be a list of at most 1000 states");
    for (std::size_t k = 0; k < list.size(); ++k) {
      std::string f = "simulation.x0[" + std::to_string(k) + "]";
      if (!list[k].is_array() || static_cast<int>(list[k].size()) != n)
        throw InputError(f, "must be a list of n = " + std::to_string(n) + " numbers");
      std::vector<double> x;
      for (std::size_t i = 0; i < list[k].size(); ++i) x.push_back(state_entry(list[k][i], f + "[" + std::to_string(i) + "]"));
      s.x0.push_back(x);
    }
  }
  return s;
}

std::vector<std::vector<double>> default_initial_conditions(const SimulationSetup& setup, int n) {
  std::vector<std::vector<double>> out = setup.x0;
  if (!setup.x0.empty()) {
    for (int tenths = 9; tenths >= 1 && out.size() < kDefaultRuns; --tenths) {
      std::vector<double> x = setup.x0[0];
      for (double& v : x) v *= tenths / 10.0;
      out.push_back(x);
    }
    return out;
  }
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  while (out.size() < kDefaultRuns) {
    std::vector<double> x(n);
    for (double& v : x) v = unit(rng);
    out.push_back(x);
  }
  return out;
}

std::vector<double> parse_state_text(const std::string& text, int n, const std::string& field) {
  std::vector<double> x;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b == std::string::npos) throw InputError(field, "empty entry in '" + text + "'");
    x.push_back(state_entry(json(item.substr(b, e - b + 1)), field));
  }
  if (!text.empty() && text.back() == ',') throw InputError(field, "empty entry in '" + text + "'");
  if (static_cast<int>(x.size()) != n)
    throw InputError(field, "'" + text + "' has " + std::to_string(x.size()) + " entries, the system has n = " + std::to_string(n));
  return x;
}

}  // namespace pbound
