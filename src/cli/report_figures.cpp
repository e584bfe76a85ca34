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

std::string quoted(const std::string& path) {
  std::string s = "'";
  for (char ch : path) s += ch == '\'' ? std::string("''") : std::string(1, ch);
  return s + "'";
}

// One panel: every run in grey, the highlighted one in black, optional +-bound lines.
std::string panel(const std::string& data, int column, const std::string& ylabel, const SimulationResult& sim,
                  const std::string& bound_title, double bound) {
  std::string s = fmt::format("set ylabel \"{}\"\n", ylabel);
  s += bound_title.empty() ? "unset key\n" : "set key top right opaque box lc rgb '#cccccc'\n";
  std::size_t first_grey = sim.first_is_highlight ? 1 : 0;
  std::vector<std::string> parts;
  if (first_grey < sim.runs.size())
    parts.push_back(fmt::format("for [k={}:{}] {} index k using 1:{} with lines lc rgb '#a8a8a8' lw 1 notitle",
                                first_grey, sim.runs.size() - 1, data, column));
  if (sim.first_is_highlight)
    parts.push_back(fmt::format("{} index 0 using 1:{} with lines lc rgb 'black' lw 2 notitle", data, column));
  if (!bound_title.empty()) {
    parts.push_back(fmt::format("{:.10g} with lines lc rgb '#c0392b' dt 2 lw 1.5 title \"{}\"", bound, bound_title));
    parts.push_back(fmt::format("{:.10g} with lines lc rgb '#c0392b' dt 2 lw 1.5 notitle", -bound));
  }
  s += "plot ";
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? ", \\\n     " : "") + parts[i];
  return s + "\n";
}

std::string script_body(const std::string& data, const CertifiedLoop& c, const SimulationResult& sim) {
  const int n = c.loop.n, p = c.loop.p;
  const int rows = std::max(n, p + 1);
  std::string s = fmt::format("set multiplot layout {},2 columnsfirst\n", rows);
  s += "set grid lc rgb '#e0e0e0'\nset xlabel 't'\n";
  s += "set lmargin 12\nset samples 2\n";  // the bound lines are constants: two samples suffice
  for (int i = 0; i < n; ++i) s += panel(data, 2 + i, fmt::format("x_{}", i + 1), sim, "", 0);
  for (int i = n; i < rows; ++i) s += "set multiplot next\n";
  for (int j = 0; j <= p; ++j) {
    std::string title;
    double bound = 0;
    if (!c.R.empty()) {
      title = fmt::format("±R_{} = {}", j, exact_string(c.R[j]));
      bound = c.R[j].get_d();
    }
    s += panel(data, 2 + n + j, signal_label(j), sim, title, bound);
  }
  return s + "unset multiplot\n";
}

void run_gnuplot(const std::string& script_path) {
  std::string cmd = "gnuplot " + quoted(script_path) + " 2>&1";
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    throw std::runtime_error("gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)");
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed on " + script_path);
}

void check_output(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec) || fs::file_size(path, ec) == 0)
    throw std::runtime_error("gnuplot did not write " + path.string());
}
}  // namespace

FigureFiles write_figures(const std::string& dir, const std::string& stem, const CertifiedLoop& c,
                          const SimulationResult& sim) {
  FigureFiles f{stem + ".svg", stem + ".png", stem + ".dat", stem + ".gp"};
  fs::path d = fs::absolute(dir);
  write_files_atomically({{(d / f.data).string(), data_text(sim, sim.t_end / kFigureResolution), "-o"}});
  const int rows = std::max(c.loop.n, c.loop.p + 1);
  const int width = 1100, height = 230 * rows + 40;
  std::string data = quoted((d / f.data).string());
  std::string body = script_body(data, c, sim);
  for (const fs::path& out : {d / f.svg, d / f.png}) {
    std::error_code ec;
    fs::remove(out, ec);  // a stale figure must not pass the check below
  }
  std::string script = "# gnuplot script written by pbound report: gnuplot " + f.script + "\n";
  script += fmt::format("set terminal svg size {},{} dynamic enhanced font 'DejaVu Sans,12' background rgb 'white'\n",
                        width, height);
  script += "set output " + quoted((d / f.svg).string()) + "\n" + body;
  script += fmt::format("set terminal pngcairo size {},{} enhanced font 'DejaVu Sans,10' background rgb 'white'\n",
                        width, height);
  script += "set output " + quoted((d / f.png).string()) + "\n" + body + "set output\n";
  write_files_atomically({{(d / f.script).string(), script, "-o"}});
  run_gnuplot((d / f.script).string());
  check_output(d / f.svg);
  check_output(d / f.png);
  return f;
}

}  // namespace pbound
