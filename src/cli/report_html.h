#pragma once
// The report page: one section per spec with the spec, the feedback law, the certificate, the
// conservativeness table (certified against measured) and the figures. Self-contained HTML
// (inline CSS, images next to it, no script, no network).
#include <string>
#include <vector>

#include "cli/report_figures.h"
#include "optimize/certified_loop.h"
#include "optimize/measure_run.h"
#include "optimize/simulate_spec.h"

namespace pbound {

struct ReportSection {
  std::string spec_path;
  std::string spec_text;  // the spec file's text
  std::string name;       // the spec's "name", or its file name
  CertifiedLoop certified;
  Measurement measured;
  SimulationResult simulation;
  FigureFiles figures;
};

std::string html_escape(const std::string& s);
std::string report_html(const std::vector<ReportSection>& sections);

}  // namespace pbound
