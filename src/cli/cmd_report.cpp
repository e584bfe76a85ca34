// pbound report SPEC... -o DIR [--lambda L | --beta B] [--max-evals N] [--seed N]
// Writes DIR/index.html with, per spec: the spec, the feedback law, the certificate, the
// conservativeness table (certified against measured) and figures (SVG and PNG, by gnuplot).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <iterator>
#include <set>

#include "cli/commands.h"
#include "cli/output_files.h"
#include "cli/report_html.h"
#include "optimize/tight_tune.h"
#include "spec/spec.h"

namespace pbound {

namespace {
namespace fs = std::filesystem;

struct ReportOptions {
  std::vector<std::string> specs;
  std::string dir, lambda, beta;
  bool tight = false;
  MeasureRequest measure;
};

// Points per run in the figures: dense output at t_end / kFigurePoints.
constexpr double kFigurePoints = 1000;

ReportSection build_section(const std::string& path, const ReportOptions& o, const std::string& stem) {
  ReportSection s;
  s.spec_path = path;
  json spec = load_spec_file(path);
  std::ifstream in(path);
  s.spec_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  s.name = spec.contains("name") && spec["name"].is_string() ? spec["name"].get<std::string>()
                                                              : fs::path(path).filename().string();
  s.certified = certified_loop(spec, o.lambda, o.beta);
  s.measured = measure_certified(s.certified, o.measure);
  SimulateRequest req;
  req.record_points = kFigurePoints;
  s.simulation = simulate_spec(spec, s.certified, req);
  s.figures = write_figures(o.dir, stem, s.certified, s.simulation);
  if (o.tight) {
    TightRequest req;  // 1% gap, the default budgets
    const CertifiedLoop& c = s.certified;
    try {
      if (c.chain) {
        s.tight = tight_chain_orders(*c.chain, c.chain->feedback, req);
        s.tuned = tune_chain_tight(*c.chain, req, 0.01);
      } else if (c.skew) {
        s.tight = tight_skew_orders(*c.skew, c.skew->beta_used, req);
        s.tuned = tune_skew_tight(*c.skew, req, 0.01);
      } else {
        s.tight_note = "No certificate, so no tight bounds.";
      }
    } catch (const InputError& e) {  // e.g. a skew system with a non-Euclidean metric
      s.tight_note = std::string("Not available for this system: ") + e.what();
    }
  }
  return s;
}

// File stems for the figures: the spec's file name, made unique.
std::vector<std::string> figure_stems(const std::vector<std::string>& specs) {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (const auto& p : specs) {
    std::string base = fs::path(p).stem().string(), stem = base;
    for (int k = 2; used.count(stem); ++k) stem = base + "_" + std::to_string(k);
    used.insert(stem);
    out.push_back(stem);
  }
  return out;
}
}  // namespace

void register_report(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand("report", "Write an HTML report with the certificate, measured sups and figures");
  cmd->add_option("spec", o->specs, "spec files (JSON), one section each")->required();
  cmd->add_option("-o,--output", o->dir, "folder for index.html and the figures (created)")->required();
  auto* lam = cmd->add_option("--lambda", o->lambda, "integrator chains: the gain lambda >= 1");
  cmd->add_option("--beta", o->beta, "skew-symmetric systems: the gain beta > 0")->excludes(lam);
  cmd->add_flag("--tight", o->tight, "add the tight bounds and the tuned gain (needs tight certificates)");
  o->measure.search.max_evals = 10000;
  o->measure.search.starts = 3;
  cmd->add_option("--max-evals", o->measure.search.max_evals, "jet evaluations per order for the measured sups (default 10000)");
  cmd->add_option("--seed", o->measure.search.seed, "seed of the search's random polish starts (default 1)");
  cmd->callback([o, &run]() {
    run = [o]() {
      if (o->specs.size() > 1 && (!o->lambda.empty() || !o->beta.empty()))
        throw InputError(o->lambda.empty() ? "--beta" : "--lambda", "applies to a report of one spec only");
      if (o->measure.search.max_evals < 100 || o->measure.search.max_evals > 100000000)
        throw InputError("--max-evals", "must be in [100, 1e8]");
      std::error_code ec;
      fs::create_directories(o->dir, ec);
      if (ec || !fs::is_directory(o->dir)) throw InputError("--output", "cannot create the folder '" + o->dir + "'");
      std::vector<std::string> stems = figure_stems(o->specs);
      std::vector<ReportSection> sections;
      for (std::size_t i = 0; i < o->specs.size(); ++i) sections.push_back(build_section(o->specs[i], *o, stems[i]));
      fs::path index = fs::path(o->dir) / "index.html";
      write_files_atomically({{index.string(), report_html(sections), "-o"}}, o->specs);
      std::cout << "report written to " << index.string() << "\n";
      return 0;
    };
  });
}

}  // namespace pbound
