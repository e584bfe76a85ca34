#pragma once
// The report page: one section per spec with the spec, the feedback law, the certificate, the
// conservativeness table (certified against measured) and the figures. Self-contained HTML
// (inline CSS, images next to it, no script, no network).
#include <optional>
#include <string>
#include <vector>

#include "cli/report_figures.h"
#include "optimize/certified_loop.h"
#include "optimize/measure_run.h"
#include "optimize/simulate_spec.h"
#include "optimize/tight_tune.h"
#include "input/units.h"

namespace pbound {

struct ReportSection {
  std::string spec_path;
  std::string spec_text;  // the spec file's text
  std::string name;       // the spec's "name", or its file name
  CertifiedLoop certified;
  Units units;
  Measurement measured;
  SimulationResult simulation;
  FigureFiles figures;
  // --tight: branch-and-bound bounds at the gain used, and the gain tuned on them.
  std::vector<TightOrder> tight;
  std::optional<TightTuneResult> tuned;
  std::string tight_note;  // why there is no tight section (e.g. no certificate)
};

std::string html_escape(const std::string& s);
std::string report_html(const std::vector<ReportSection>& sections);

}  // namespace pbound
