#pragma once
// Figures of a simulation in the manner of the paper's Figures 2 and 3: one panel per state
// and per signal U, U', ..., U^(p) against t, every run in grey, the highlighted run (the
// paper's initial condition) in black. Each signal's axis follows the signal, with the band
// +-R_j drawn when it is on that scale (else the key says how far the signal stays below it);
// units from the spec label the axes; runs that have not converged by t_end say so in the
// figure's title. Drawn by gnuplot (Debian's gnuplot-nox: svg and pngcairo terminals), from a
// data file and a script written next to the figures, with paths relative to their folder, so
// that a reader can re-plot them there, wherever the report was moved.
#include <string>
#include <vector>

#include "optimize/certified_loop.h"
#include "optimize/simulate_spec.h"
#include "input/units.h"

namespace pbound {

struct FigureFiles {
  std::string svg, png, data, script;  // names relative to the report folder
};

// Writes `<stem>.dat`, `<stem>.gp`, `<stem>.svg` and `<stem>.png` into `dir` (which exists).
// Throws std::runtime_error when gnuplot is missing or fails, or a figure is missing or empty.
FigureFiles write_figures(const std::string& dir, const std::string& stem, const CertifiedLoop& c,
                          const SimulationResult& sim, const Units& units);

// "" when the runs converged; else one sentence with the horizon and the measured decay rate.
std::string convergence_note(const SimulationResult& sim);

}  // namespace pbound
