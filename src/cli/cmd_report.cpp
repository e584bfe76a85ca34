// pbound report SPEC... -o DIR [--lambda L | --beta B] [--tight ...] [--max-evals N] [--seed N]
// Writes DIR/index.html with, per spec: the spec, the feedback law, the certificate, the
// conservativeness table (certified against measured) and figures (SVG and PNG, by gnuplot).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <iterator>
#include <set>

#include "cli/commands.h"
#include "cli/design_file.h"
#include "cli/output_files.h"
#include "cli/report_html.h"
#include "optimize/lti_tight.h"
#include "optimize/tight_tune.h"
#include "input/spec.h"
#include "input/units.h"

namespace pbound {

namespace {
namespace fs = std::filesystem;

struct ReportOptions {
  std::vector<std::string> specs;
  std::string dir;
  CertificateRequest certificate;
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
  s.certified = certified_for_use(spec, path, o.certificate);
  const CertifiedLoop& c = s.certified;
  s.units = parse_units(spec, c.loop.n);
  s.measured = measure_certified(c, o.measure);
  SimulateRequest req;
  req.record_points = kFigurePoints;
  s.simulation = simulate_spec(spec, c, req);
  s.figures = write_figures(o.dir, stem, c, s.simulation, s.units);
  s.tight = c.tight;
  if (o.certificate.tight.tight) {
    if (!c.certified()) {
      s.tight_note = "No certificate, so no tight bounds.";
    } else {  // and the gain tuned on tight certificates (of the reduced system for lti specs)
      TightRequest tr = tight_request(o.certificate.tight);
      TightTuneResult r = c.chain ? tune_chain_tight(*c.chain, tr, 0.01) : tune_skew_tight(*c.skew, tr, 0.01);
      if (c.lti) lift_witnesses(c.lti->problem.reduction, r);
      s.tuned = std::move(r);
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
  cmd->add_option("spec", o->specs, "spec or design files (JSON), one section each")->required();
  cmd->add_option("-o,--output", o->dir, "folder for index.html and the figures (created)")->required();
  auto* lam = cmd->add_option("--lambda", o->certificate.lambda, "integrator chains: the gain lambda >= 1");
  cmd->add_option("--beta", o->certificate.beta, "skew-symmetric systems: the gain beta > 0")->excludes(lam);
  add_tight_options(cmd, o->certificate.tight, false);  // --tight: the tight bounds, and the gain tuned on them
  o->measure.search.max_evals = 10000;
  o->measure.search.starts = 3;
  cmd->add_option("--max-evals", o->measure.search.max_evals, "jet evaluations per order for the measured sups (default 10000)");
  cmd->add_option("--seed", o->measure.search.seed, "seed of the search's random polish starts (default 1)");
  cmd->callback([o, &run]() {
    run = [o]() {
      const CertificateRequest& g = o->certificate;
      if (o->specs.size() > 1 && (!g.lambda.empty() || !g.beta.empty()))
        throw InputError(g.lambda.empty() ? "--beta" : "--lambda", "applies to a report of one spec only");
      if (g.tight.tight) (void)tight_request(g.tight);  // bad options fail before any work
      if (o->measure.search.max_evals < 100 || o->measure.search.max_evals > 100000000)
        throw InputError("--max-evals", "must be in [100, 1e8]");
      std::error_code ec;
      fs::path made = fs::absolute(o->dir, ec).lexically_normal();
      if (made.filename().empty()) made = made.parent_path();  // "a/b/" names a/b
      fs::path first_made = made;  // the outermost folder this run creates, if any
      while (first_made.has_parent_path() && first_made.parent_path() != first_made && !fs::exists(first_made.parent_path(), ec))
        first_made = first_made.parent_path();
      const bool existed = fs::exists(o->dir, ec);
      fs::create_directories(o->dir, ec);
      if (ec || !fs::is_directory(o->dir)) throw InputError("--output", "cannot create the folder '" + o->dir + "'");
      const fs::path index = fs::path(o->dir) / "index.html";
      try {
        std::vector<std::string> stems = figure_stems(o->specs);
        std::vector<ReportSection> sections;
        for (std::size_t i = 0; i < o->specs.size(); ++i) sections.push_back(build_section(o->specs[i], *o, stems[i]));
        write_files_atomically({{index.string(), report_html(sections), "-o"}}, o->specs);
      } catch (...) {
        // A refused report leaves no folder it made: each one, innermost first, if still empty
        // (fs::remove never removes a folder with anything in it).
        if (!existed)
          for (fs::path p = made;; p = p.parent_path()) {
            if (!fs::remove(p, ec) || p == first_made || !p.has_parent_path() || p.parent_path() == p) break;
          }
        throw;
      }
      std::cout << "report written to " << index.string() << "\n";
      return 0;
    };
  });
}

}  // namespace pbound
