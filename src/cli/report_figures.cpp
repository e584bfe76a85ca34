#include "cli/report_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>

#include "cli/output_files.h"
#include "cli/simulation_text.h"

namespace pbound {

namespace {
namespace fs = std::filesystem;

// Points per run in a figure, about (plus the peaks of the signals).
constexpr double kFigureResolution = 2000;
// A band +-R_j is drawn on the signal's axis when R_j is at most this many times the signal's
// largest magnitude; beyond, the axis follows the signal and the key says where R_j is.
constexpr double kBandOnAxis = 4;

// True when some signal has a local maximum of its magnitude at recorded time m.
bool at_a_peak(const Trajectory& tr, std::size_t m) {
  if (m == 0 || m + 1 >= tr.size()) return true;
  for (int j = 0; j <= tr.p; ++j) {
    double a = std::fabs(tr.signal(m, j));
    if (a >= std::fabs(tr.signal(m - 1, j)) && a >= std::fabs(tr.signal(m + 1, j)) && a > 0) return true;
  }
  return false;
}

// Blocks separated by two blank lines: gnuplot's `index k` selects run k. Recorded times
// closer than `spacing` to the last written one are dropped unless a signal peaks there, so
// the figures stay small (long runs have thousands of steps) without losing the peaks.
std::string data_text(const SimulationResult& sim, double spacing) {
  std::string s;
  for (std::size_t k = 0; k < sim.runs.size(); ++k) {
    const Trajectory& tr = sim.runs[k];
    s += fmt::format("# run {}\n", k + 1);
    double last = -INFINITY;
    for (std::size_t m = 0; m < tr.size(); ++m) {
      if (tr.t[m] - last < spacing && !at_a_peak(tr, m)) continue;
      last = tr.t[m];
      s += fmt::format("{:.10g}", tr.t[m]);
      for (int i = 0; i < tr.n; ++i) s += fmt::format(" {:.10g}", tr.state(m, i));
      for (int j = 0; j <= tr.p; ++j) s += fmt::format(" {:.10g}", tr.signal(m, j));
      s += "\n";
    }
    s += "\n\n";
  }
  return s;
}

// gnuplot's enhanced-text label of signal j: U, U', U'', U^{(3)}.
std::string signal_label(int j) { return j <= 3 ? signal_name(j) : fmt::format("U^{{({})}}", j); }

std::string gnuplot_string(const std::string& path) {
  std::string s = "'";
  for (char ch : path) s += ch == '\'' ? std::string("''") : std::string(1, ch);
  return s + "'";
}

// The largest |U^(j)| over every run's recorded times.
double signal_peak(const SimulationResult& sim, int j) {
  double m = 0;
  for (const auto& tr : sim.runs)
    for (std::size_t k = 0; k < tr.size(); ++k)
      if (std::isfinite(tr.signal(k, j))) m = std::max(m, std::fabs(tr.signal(k, j)));
  return m;
}

// One panel: every run in grey, the highlighted one in black; `extra` adds curves (the band),
// `title` goes above the panel (where it hides no data, unlike a key).
std::string panel(const std::string& data, int column, const std::string& ylabel, const SimulationResult& sim,
                  const std::string& range, const std::vector<std::string>& extra, const std::string& title) {
  std::string s = fmt::format("set ylabel \"{}\"\n", ylabel);
  s += range.empty() ? "set autoscale y\n" : "set yrange " + range + "\n";
  s += title.empty() ? "unset title\n" : "set title \"" + title + "\" font ',10' textcolor rgb '#c0392b'\n";
  s += "unset key\n";
  std::size_t first_grey = sim.first_is_highlight ? 1 : 0;
  std::vector<std::string> parts;
  if (first_grey < sim.runs.size())
    parts.push_back(fmt::format("for [k={}:{}] {} index k using 1:{} with lines lc rgb '#a8a8a8' lw 1 notitle",
                                first_grey, sim.runs.size() - 1, data, column));
  if (sim.first_is_highlight)
    parts.push_back(fmt::format("{} index 0 using 1:{} with lines lc rgb 'black' lw 2 notitle", data, column));
  parts.insert(parts.end(), extra.begin(), extra.end());
  s += "plot ";
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? ", \\\n     " : "") + parts[i];
  return s + "\n";
}

// A derivative panel: the axis follows the signal; +-R_j is drawn (dashed) when it is on that
// scale, else the panel's title says how far below it the signal stays.
std::string signal_panel(const std::string& data, int column, int j, const CertifiedLoop& c, const SimulationResult& sim,
                         const Units& units) {
  const double peak = signal_peak(sim, j);
  const std::string unit = units.signal(j), label = signal_label(j) + (unit.empty() ? "" : " " + unit);
  if (c.R.empty()) return panel(data, column, label, sim, "", {}, "");
  const double R = c.R[j].get_d();
  const std::string Rtext = exact_string(c.R[j]);
  std::vector<std::string> band;
  std::string title;
  double half;
  if (peak > 0 && R > kBandOnAxis * peak) {
    half = 1.08 * peak;
    title = fmt::format("±R_{} = {} is off this axis: max |{}| = {:.3g} R_{}", j, Rtext, signal_label(j), peak / R, j);
  } else {
    half = 1.08 * std::max(peak, R);
    title = fmt::format("dashed: ±R_{} = {}", j, Rtext);
    band.push_back(fmt::format("{:.10g} with lines lc rgb '#c0392b' dt 2 lw 1.5 notitle", R));
    band.push_back(fmt::format("{:.10g} with lines lc rgb '#c0392b' dt 2 lw 1.5 notitle", -R));
  }
  return panel(data, column, label, sim, fmt::format("[{:.10g}:{:.10g}]", -half, half), band, title);
}

std::string script_body(const std::string& data, const CertifiedLoop& c, const SimulationResult& sim, const Units& units,
                        const std::string& title) {
  const int n = c.loop.n, p = c.loop.p;
  const int rows = std::max(n, p + 1);
  std::string s = fmt::format("set multiplot layout {},2 columnsfirst{}\n", rows,
                              title.empty() ? "" : " title \"" + title + "\" font ',11' textcolor rgb '#b03a2e'");
  s += fmt::format("set grid lc rgb '#e0e0e0'\nset xlabel 't{}'\nset xrange [0:{:.10g}]\n", units.t.empty() ? "" : " [" + units.t + "]",
                   sim.t_end);
  s += "set lmargin 12\nset samples 2\n";  // the bound lines are constants: two samples suffice
  for (int i = 0; i < n; ++i)
    s += panel(data, 2 + i, fmt::format("x_{}{}", i + 1, units.state(i).empty() ? "" : " " + units.state(i)), sim, "", {}, "");
  for (int i = n; i < rows; ++i) s += "set multiplot next\n";
  for (int j = 0; j <= p; ++j) s += signal_panel(data, 2 + n + j, j, c, sim, units);
  return s + "unset multiplot\n";
}

void run_gnuplot(const fs::path& dir, const std::string& script) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    throw std::runtime_error("gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)");
  // The script names its files relative to the report folder, so it runs there (and so does a
  // reader re-plotting a moved report).
  std::string cmd = "cd " + gnuplot_string(dir.string()) + " && gnuplot " + gnuplot_string(script) + " 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed on " + (dir / script).string());
}

void check_output(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec) || fs::file_size(path, ec) == 0)
    throw std::runtime_error("gnuplot did not write " + path.string());
}
}  // namespace

std::string convergence_note(const SimulationResult& sim) {
  if (sim.converged) return "";
  if (sim.measured_decay_rate == INFINITY)  // no run recorded two times in its second half
    return fmt::format("Not converged by t = {:g}: too few recorded times to measure a decay rate", sim.t_end);
  if (!(sim.measured_decay_rate > 0))
    return fmt::format("Not converged by t = {:g}: |x| grows (measured decay rate {:.3g} over the second half)", sim.t_end,
                       sim.measured_decay_rate);
  return fmt::format("Not converged by t = {:g}: |x| decays at the measured rate {:.3g} over the second half", sim.t_end,
                     sim.measured_decay_rate);
}

FigureFiles write_figures(const std::string& dir, const std::string& stem, const CertifiedLoop& c, const SimulationResult& sim,
                          const Units& units) {
  FigureFiles f{stem + ".svg", stem + ".png", stem + ".dat", stem + ".gp"};
  fs::path d = fs::absolute(dir);
  write_files_atomically({{(d / f.data).string(), data_text(sim, sim.t_end / kFigureResolution), "-o"}});
  const int rows = std::max(c.loop.n, c.loop.p + 1);
  const int width = 1100, height = 250 * rows + 40 + (sim.converged ? 0 : 30);
  std::string body = script_body(gnuplot_string(f.data), c, sim, units, convergence_note(sim));
  for (const fs::path& out : {d / f.svg, d / f.png}) {
    std::error_code ec;
    fs::remove(out, ec);  // a stale figure must not pass the check below
  }
  std::string script = "# gnuplot script written by pbound report; re-plot with: cd <this folder> && gnuplot " + f.script + "\n";
  script += fmt::format("set terminal svg size {},{} dynamic enhanced font 'DejaVu Sans,12' background rgb 'white'\n",
                        width, height);
  script += "set output " + gnuplot_string(f.svg) + "\n" + body;
  script += fmt::format("set terminal pngcairo size {},{} enhanced font 'DejaVu Sans,10' background rgb 'white'\n",
                        width, height);
  script += "set output " + gnuplot_string(f.png) + "\n" + body + "set output\n";
  write_files_atomically({{(d / f.script).string(), script, "-o"}});
  run_gnuplot(d, f.script);
  check_output(d / f.svg);
  check_output(d / f.png);
  return f;
}

}  // namespace pbound
