// pbound simulate SPEC [--x0 a,b,...]... [--t-end T] [--dt D] [--csv FILE] [--json] [--lambda L | --beta B] [--tight ...]
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "cli/commands.h"
#include "cli/design_file.h"
#include "cli/output_files.h"
#include "cli/simulation_text.h"
#include "optimize/measure_run.h"
#include "optimize/simulate_spec.h"
#include "input/spec.h"

namespace pbound {

namespace {
struct SimulateOptions {
  std::string spec_path, csv;
  double t_end = 0;
  bool json = false;
  CertificateRequest certificate;
  SimulateRequest req;
};

// A progress line on stderr once a simulation has lasted a second: rewritten in place twice a
// second on a terminal, a plain line every 5 s otherwise. Short runs stay quiet.
std::function<void(std::size_t, std::size_t, double)> progress_line(bool tty) {
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  auto last = std::make_shared<Clock::time_point>(start);
  auto period = std::chrono::milliseconds(tty ? 500 : 5000);
  return [=](std::size_t r, std::size_t runs, double t) {
    auto now = Clock::now();
    if (now - start < std::chrono::seconds(1) || now - *last < period) return;
    *last = now;
    std::cerr << fmt::format("{}simulate: run {}/{}, t = {:.1f}{}", tty ? "\r" : "", r + 1, runs, t, tty ? "   " : "\n")
              << std::flush;
  };
}

}  // namespace

void register_simulate(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Closed-loop trajectories with U, U', ..., U^(p) from the jets");
  cmd->add_option("spec", o->spec_path, "spec or design file (JSON)")->required();
  cmd->add_option("--x0", o->req.x0, "initial state a,b,... (repeat for several; default: the documented set)");
  auto* te = cmd->add_option("--t-end", o->t_end, "horizon (default: the spec's simulation.t_end, else 12 / the local decay rate, within [20, 1e5], times 4 until the runs converge; 100 for a loop no certificate holds)");
  cmd->add_option("--dt", o->req.record_dt, "also record t = dt, 2 dt, ... (dense output); every integrator step is always recorded");
  cmd->add_option("--csv", o->csv, "write run,t,x1..xn,U,U1..Up to FILE");
  cmd->add_flag("--json", o->json, "print one JSON object (the summary; trajectories go to --csv)");
  auto* lam = cmd->add_option("--lambda", o->certificate.lambda, "integrator chains: the gain lambda >= 1");
  cmd->add_option("--beta", o->certificate.beta, "skew-symmetric systems: the gain beta > 0")->excludes(lam);
  add_tight_options(cmd, o->certificate.tight, false);
  cmd->callback([o, te, &run]() {
    run = [o, te]() {
      if (te->count() > 0) o->req.t_end = o->t_end;
      json spec = load_spec_file(o->spec_path);
      CertifiedLoop c = certified_for_use(spec, o->spec_path, o->certificate);
      bool tty = isatty(STDERR_FILENO);
      o->req.progress = progress_line(tty);
      SimulationResult r = simulate_spec(spec, c, o->req);
      if (tty) std::cerr << "\r" << std::string(60, ' ') << "\r" << std::flush;
      if (!o->csv.empty()) write_files_atomically({{o->csv, trajectories_csv(r), "--csv"}}, {o->spec_path});
      if (o->json)
        std::cout << simulation_json(c, r).dump(2) << "\n";
      else
        print_simulation(std::cout, c, r);
      return 0;
    };
  });
}

}  // namespace pbound
