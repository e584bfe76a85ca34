// pbound._pbound: the C++ half of the Python package (python/pbound/ is the other half).
//
// Every function runs the code the CLI's command runs (cli/certify_run.h, design_file.h,
// optimize/measure_run.h, check/check_command.h, ...) and returns what that command's --json
// prints, as JSON text: the Python half turns it into result objects, so a result's to_dict()
// is the CLI's --json by construction. Specs arrive as JSON text (the Python half writes dicts
// and builders as JSON, exact numbers as strings) or as a path, read by the CLI's own reader.
//
// The GIL is released around every computation; branch-and-bound searches poll Python's signal
// handlers between batches, so Ctrl-C (KeyboardInterrupt) stops them.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <mutex>
#include <tuple>
#include <sstream>

#include "check/check_command.h"
#include "cli/certify_run.h"
#include "cli/design_file.h"
#include "cli/export_c.h"
#include "cli/output_files.h"
#include "cli/simulation_text.h"
#include "cli/tight_report.h"
#include "cli/tune_run.h"
#include "cli/version.h"
#include "exact/budget_error.h"
#include "numeric/jets.h"
#include "optimize/measure_run.h"
#include "optimize/simulate_spec.h"
#include "input/spec.h"
#include "input/spec_json.h"
#include "input/units.h"

namespace py = pybind11;
using nlohmann::json;
using namespace pbound;

namespace {

// A spec given as JSON text (a dict or a builder's) or as a file (path, text empty).
json load_spec(const std::string& text, const std::string& path) {
  return text.empty() ? load_spec_file(path) : parse_spec_json(text, "spec");
}

// The CLI's --lambda / --beta from one gain: lambda for an integrator chain (or an lti spec whose
// critical part is one), beta for a skew-symmetric system.
std::pair<std::string, std::string> gain_options(const json& spec, const std::string& gain) {
  if (gain.empty()) return {"", ""};
  const std::string type = system_type(spec);
  const bool chain = type == "integrator_chain" || (type == "lti" && parse_lti_problem(spec).chain);
  return chain ? std::make_pair(gain, std::string()) : std::make_pair(std::string(), gain);
}

// Called between branch-and-bound batches (from the calling thread, GIL released): a pending
// KeyboardInterrupt (or any exception a signal handler raised) unwinds the search.
void poll_python_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

// The tight search's options, checked as the CLI checks --gap, --max-boxes, --threads.
TightRequest tight_settings(double gap, long max_boxes, double time_limit, int threads) {
  TightCliOptions o;
  o.tight = true;
  o.gap = gap;
  o.max_boxes = max_boxes;
  o.threads = threads;
  o.quiet = true;
  TightRequest r = tight_request(o);
  if (time_limit != 0) {
    if (!(time_limit > 0 && std::isfinite(time_limit))) throw InputError("time_limit", "must be a positive finite number of seconds");
    r.bnb.time_limit = time_limit;
  }
  r.progress = [](const std::string&, const BnbProgress&) { poll_python_signals(); };
  r.bnb.progress_seconds = 0.1;
  return r;
}

std::string run_certify(const std::string& text, const std::string& path, const std::string& gain, bool tight, double gap, long max_boxes, double time_limit, int threads, const std::string& proof_log,
                    bool paper_min_R) {
  py::gil_scoped_release nogil;
  CertifySettings s;
  s.proof_log = proof_log;
  s.paper_min_R = paper_min_R;
  if (tight) s.tight = tight_settings(gap, max_boxes, time_limit, threads);
  if (!proof_log.empty())  // a bad output path is refused before the work
    check_output_paths({{proof_log, "", "proof_log"}, {markdown_path_for(proof_log), "", "proof_log"}},
                       path.empty() ? std::vector<std::string>{} : std::vector<std::string>{path});
  json spec = load_spec(text, path);
  std::tie(s.lambda, s.beta) = gain_options(spec, gain);
  return certify_spec(spec, s).report.dump();
}

std::string run_tune(const std::string& text, const std::string& path, bool tight, double gap, long max_boxes, double time_limit,
                 int threads, double bracket, bool free_mu_max, int candidates, const std::string& objective) {
  py::gil_scoped_release nogil;
  TuneSettings s;
  if (objective != "decay" && objective != "gain") throw InputError("objective", "unknown objective '" + objective + "' (decay, gain)");
  s.objective = objective == "decay" ? TuneObjective::DecayRate : TuneObjective::Gain;
  if (tight) s.tight = tight_settings(gap, max_boxes, time_limit, threads);
  s.bracket = bracket;
  s.free_mu_max = free_mu_max;
  s.candidates = candidates;
  check_tune_settings(s);
  return tune_spec(load_spec(text, path), s).report.dump();
}

std::string run_measure(const std::string& text, const std::string& path, const std::string& gain, unsigned seed, long max_evals, double time_limit, std::optional<double> radius) {
  py::gil_scoped_release nogil;
  json spec = load_spec(text, path);
  MeasureRequest req;
  std::tie(req.lambda, req.beta) = gain_options(spec, gain);
  req.search.seed = seed;
  if (max_evals > 0) req.search.max_evals = max_evals;
  req.search.time_limit = time_limit;
  if (radius) req.radius = *radius;
  return measurement_json(measure_spec(spec, req)).dump();
}

std::pair<int, std::string> run_check(const std::vector<std::string>& paths) {
  py::gil_scoped_release nogil;
  check::CheckOptions o;
  o.paths = paths;
  o.json = true;
  std::ostringstream out;
  const int code = check::run_check_command(o, out);
  return {code, out.str()};
}

CertificateRequest certificate_request(const json& spec, const std::string& gain) {
  CertificateRequest r;
  std::tie(r.lambda, r.beta) = gain_options(spec, gain);
  return r;
}

// The summary (simulate --json) and each run's arrays: t (k,), x (k, n), U (k, p + 1).
py::tuple run_simulate(const std::string& text, const std::string& path, const std::vector<std::string>& x0,
                   std::optional<double> t_end, double dt, const std::string& gain) {
  CertifiedLoop c;
  SimulationResult r;
  {
    py::gil_scoped_release nogil;
    json spec = load_spec(text, path);
    c = certified_for_use(spec, path, certificate_request(spec, gain));
    SimulateRequest req;
    req.x0 = x0;
    req.t_end = t_end;
    req.record_dt = dt;
    r = simulate_spec(spec, c, req);
  }
  py::list runs;
  for (const Trajectory& tr : r.runs) {
    const auto k = static_cast<py::ssize_t>(tr.size());
    py::array_t<double> t(k, tr.t.data());
    py::array_t<double> x({k, static_cast<py::ssize_t>(tr.n)}, tr.x.data());
    py::array_t<double> U({k, static_cast<py::ssize_t>(tr.p + 1)}, tr.U.data());
    py::dict d;
    d["t"] = t;
    d["x"] = x;
    d["U"] = U;
    runs.append(d);
  }
  return py::make_tuple(simulation_json(c, r).dump(), runs);
}

std::string run_export_c(const std::string& text, const std::string& path, const std::string& name, bool derivatives,
                     const std::string& type, const std::string& gain) {
  py::gil_scoped_release nogil;
  CExportOptions e;
  e.name = name;
  check_c_identifier(e.name);
  e.derivatives = derivatives;
  e.type = type;
  if (type != "double" && type != "float") throw InputError("type", "must be double or float, got '" + echo_input(type) + "'");
  json spec = load_spec(text, path);
  CertificateRequest req = certificate_request(spec, gain);
  req.tight_when_needed = true;  // as `pbound export`: the certificate that holds
  CertifiedLoop c = certified_for_use(spec, path, req);
  e.units = parse_units(spec, c.loop.n);
  return controller_header_c(c, spec, e);
}

// u = nu(x) and U^(j)(x), j = 0..p, on many states: the engine's jets in doubles (the code
// simulate and measure evaluate), one evaluator per object, used by one call at a time.
class Feedback {
 public:
  Feedback(const std::string& text, const std::string& path, const std::string& gain) {
    py::gil_scoped_release nogil;
    const json spec = load_spec(text, path);
    CertifiedLoop c = certified_for_use(spec, path, certificate_request(spec, gain));
    n_ = c.loop.n;
    p_ = c.loop.p;
    gain_ = c.gain_name.empty() ? "" : c.gain_name + " = " + c.gain_value;
    description_ = c.loop.description;
    jets_ = std::make_unique<JetEvaluator<double>>(c.loop, p_);
  }

  // (m, n) -> (m, p + 1); (n,) -> (p + 1,). With derivatives false, nu(x) alone: (m,) or ().
  py::array evaluate(const py::array_t<double, py::array::c_style | py::array::forcecast>& states, bool derivatives) {
    const bool single = states.ndim() == 1;
    if (!(states.ndim() == 2 || single) || states.shape(states.ndim() - 1) != n_)
      throw InputError("x", "must have shape (m, " + std::to_string(n_) + ") or (" + std::to_string(n_) + ",)");
    const py::ssize_t m = single ? 1 : states.shape(0);
    const py::ssize_t width = derivatives ? p_ + 1 : 1;
    py::array_t<double> out(std::vector<py::ssize_t>{m, width});
    const double* x = states.data();
    double* d = out.mutable_data();
    {
      py::gil_scoped_release nogil;
      std::lock_guard<std::mutex> lock(mutex_);
      for (py::ssize_t i = 0; i < m; ++i) {
        if (derivatives) jets_->derivatives(x + i * n_, d + i * width);
        else d[i] = jets_->feedback(x + i * n_);
      }
    }
    if (single) return derivatives ? out.reshape({width}) : out.reshape(std::vector<py::ssize_t>{});
    return derivatives ? out : out.reshape({m});
  }

  int n() const { return n_; }
  int p() const { return p_; }
  const std::string& gain() const { return gain_; }
  const std::string& description() const { return description_; }

 private:
  int n_ = 0, p_ = 0;
  std::string gain_, description_;
  std::unique_ptr<JetEvaluator<double>> jets_;
  std::mutex mutex_;
};

}  // namespace

PYBIND11_MODULE(_pbound, m) {
  m.doc() = "The C++ engine of pbound; use the package pbound, which wraps these functions.";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<pbound::BudgetExceeded> budget_exceeded(m, "BudgetExceeded", input_error.ptr());
  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const pbound::BudgetExceeded& x) {
      budget_exceeded(x.what());
    } catch (const InputError& x) {
      input_error(x.what());
    } catch (const OutputError& x) {
      PyErr_SetString(PyExc_OSError, x.what());
    }
  });
  m.attr("__version__") = PBOUND_VERSION;
  m.attr("version_text") = version_text();
  m.def("certify", &run_certify);
  m.def("tune", &run_tune);
  m.def("measure", &run_measure);
  m.def("check", &run_check);
  m.def("simulate", &run_simulate);
  m.def("export_c", &run_export_c);
  py::class_<Feedback>(m, "Feedback")
      .def(py::init<const std::string&, const std::string&, const std::string&>())
      .def("evaluate", &Feedback::evaluate)
      .def_property_readonly("n", &Feedback::n)
      .def_property_readonly("p", &Feedback::p)
      .def_property_readonly("gain", &Feedback::gain)
      .def_property_readonly("description", &Feedback::description);
}
