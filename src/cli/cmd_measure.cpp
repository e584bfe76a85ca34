// pbound measure SPEC [--lambda L | --beta B] [--json] [--seed N] [--max-evals N] [--time-limit S] [--radius R]
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/option_checks.h"
#include "optimize/measure_run.h"
#include "input/spec.h"

namespace pbound {

namespace {
struct MeasureOptions {
  std::string spec_path, lambda, beta;
  double radius = 0;
  bool json = false;
  MeasureRequest req;
};
}  // namespace

void register_measure(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<MeasureOptions>();
  auto* cmd = app.add_subcommand("measure", "Search the actual sup of |U^(j)| (a lower bound) and compare with the certificate");
  cmd->add_option("spec", o->spec_path, "spec or design file (JSON)")->required();
  auto* lam = cmd->add_option("--lambda", o->lambda, "integrator chains: the gain lambda >= 1")->check(non_empty_value());
  cmd->add_option("--beta", o->beta, "skew-symmetric systems: the gain beta > 0")->excludes(lam)->check(non_empty_value());
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("--seed", o->req.search.seed, "seed of the random polish starts (default 1)")
      ->check(non_negative_integer());
  cmd->add_option("--max-evals", o->req.search.max_evals, "jet evaluations per order (default 30000)");
  cmd->add_option("--time-limit", o->req.search.time_limit, "seconds for the whole search, 0 = none (default)");
  auto* rad = cmd->add_option("--radius", o->radius, "search the ball |x| <= R (failing feedbacks: default 10, 100, 1000)");
  cmd->callback([o, rad, &run]() {
    run = [o, rad]() {
      o->req.lambda = o->lambda;
      o->req.beta = o->beta;
      if (rad->count() > 0) o->req.radius = o->radius;
      json spec = load_spec_file(o->spec_path);
      Measurement m = measure_spec(spec, o->req);
      if (o->json)
        std::cout << measurement_json(m).dump(2) << "\n";
      else
        print_measurement(std::cout, m);
      return 0;
    };
  });
}

}  // namespace pbound
