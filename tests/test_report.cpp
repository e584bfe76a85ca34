// pbound report: the files exist and parse (HTML, SVG), every image the page names is there,
// and headless Chromium renders the page, with every image loaded, to a PNG that is not blank.
#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <map>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "test_support.h"

namespace pbound {
namespace {

namespace fs = std::filesystem;
using testing::run_pbound;
using testing::source_path;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A small well-formedness check for markup: every non-void element is closed in order,
// comments, <?...?> and <!...> declarations are skipped. Returns "" or the first problem.
std::string markup_problem(const std::string& text, bool html) {
  static const std::set<std::string> void_elements = {"meta", "img", "br", "hr", "link", "input", "col", "source"};
  std::vector<std::string> open;
  std::size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    if (text.compare(i, 4, "<!--") == 0) {
      std::size_t e = text.find("-->", i);
      if (e == std::string::npos) return "unterminated comment";
      i = e + 3;
      continue;
    }
    std::size_t e = text.find('>', i);
    if (e == std::string::npos) return "unterminated tag at " + std::to_string(i);
    std::string tag = text.substr(i + 1, e - i - 1);
    i = e + 1;
    if (tag.empty()) return "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    bool closing = tag[0] == '/', self_closing = tag.back() == '/';
    std::string name = tag.substr(closing ? 1 : 0);
    name = name.substr(0, name.find_first_of(" \t\n/"));
    if (name.empty()) return "nameless tag";
    if (html) {
      for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (void_elements.count(name)) continue;
    }
    if (self_closing) continue;
    if (!closing) {
      open.push_back(name);
      if (html && (name == "style" || name == "script")) {  // raw text up to its end tag
        std::size_t end = text.find("</" + name, i);
        if (end == std::string::npos) return "unterminated <" + name + ">";
        i = end;
      }
    } else {
      if (open.empty() || open.back() != name)
        return "</" + name + "> closes <" + (open.empty() ? std::string("nothing") : open.back()) + ">";
      open.pop_back();
    }
  }
  return open.empty() ? "" : "<" + open.back() + "> is never closed";
}

TEST(MarkupCheck, FindsUnbalancedTags) {
  EXPECT_EQ(markup_problem("<p>a<img src=x></p>", true), "");
  EXPECT_NE(markup_problem("<p><b>a</p></b>", true), "");
  EXPECT_NE(markup_problem("<svg><g></svg>", false), "");
  EXPECT_EQ(markup_problem("<?xml version='1.0'?><svg><g/><path d='M0'/></svg>", false), "");
}

struct Png {
  png_uint_32 width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

Png read_png(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Png out;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return out;
  image.format = PNG_FORMAT_RGB;
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) return Png{};
  out.width = image.width;
  out.height = image.height;
  return out;
}

// Share of pixels that are not (nearly) white, and the number of distinct colors.
std::pair<double, std::size_t> ink(const Png& png) {
  std::size_t dark = 0;
  std::set<unsigned> colors;
  for (std::size_t k = 0; k + 2 < png.rgb.size(); k += 3) {
    unsigned r = png.rgb[k], g = png.rgb[k + 1], b = png.rgb[k + 2];
    if (r < 235 || g < 235 || b < 235) ++dark;
    if (colors.size() < 1000) colors.insert(r << 16 | g << 8 | b);
  }
  return {png.rgb.empty() ? 0.0 : static_cast<double>(dark) / (png.rgb.size() / 3), colors.size()};
}

class ReportFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(::testing::TempDir()) / ("pbound_report_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    result_ = run_pbound("report " + source_path("examples/triple_integrator.json") + " " +
                             source_path("examples/harmonic_oscillator.json") + " " + source_path("examples/lti_cart_motor.json") +
                             " -o " + dir_.string(),
                         300);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);  // the figures and Chromium's profile
  }
  static fs::path dir_;
  static testing::RunResult result_;
};
fs::path ReportFiles::dir_;
testing::RunResult ReportFiles::result_;

TEST_F(ReportFiles, IndexAndFiguresExistAndParse) {
  ASSERT_EQ(result_.exit_code, 0) << result_.out;
  EXPECT_NE(result_.out.find("report written to"), std::string::npos);
  std::string html = read_file(dir_ / "index.html");
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(markup_problem(html, true), "");
  for (std::string must : {"Feedback law", "Certificate", "Conservativeness", "P_2(s)", "M_1(beta)", "446.7937"})
    EXPECT_NE(html.find(must), std::string::npos) << must;
  EXPECT_EQ(html.find("http"), std::string::npos) << "the page must not need the network";
  std::regex img("<img src=\"([^\"]+)\"");
  std::size_t images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it, ++images) {
    std::string svg = read_file(dir_ / (*it)[1].str());
    ASSERT_FALSE(svg.empty()) << (*it)[1];
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_EQ(markup_problem(svg, false), "") << (*it)[1];
  }
  EXPECT_EQ(images, 3u);
  for (std::string png : {"triple_integrator.png", "harmonic_oscillator.png", "lti_cart_motor.png"}) {
    Png p = read_png((dir_ / png).string());
    EXPECT_GT(p.width, 500u) << png;
    EXPECT_GT(ink(p).first, 0.01) << png;
  }
}

TEST_F(ReportFiles, ChromiumRendersThePageWithEveryImageLoaded) {
  ASSERT_EQ(result_.exit_code, 0) << result_.out;
  ASSERT_EQ(std::system("command -v chromium >/dev/null 2>&1"), 0) << "chromium is missing: scripts/install-deps.sh";
  // A copy of the page with a probe that records, once everything has loaded, how many of the
  // images decoded; --dump-dom prints the page after the load.
  std::string html = read_file(dir_ / "index.html");
  // It also counts the blocks wider than their box (a long formula must wrap, not overflow).
  std::string probe =
      "<script>window.addEventListener('load', function () { var n = 0, all = document.images.length;"
      " for (var i = 0; i < all; ++i) if (document.images[i].complete && document.images[i].naturalWidth > 0) ++n;"
      " document.body.setAttribute('data-images', n + '/' + all);"
      " var wide = 0, blocks = document.querySelectorAll('pre, table');"
      " for (var k = 0; k < blocks.length; ++k) if (blocks[k].scrollWidth > blocks[k].clientWidth + 1 ||"
      " blocks[k].getBoundingClientRect().right > document.documentElement.clientWidth + 1) ++wide;"
      " document.body.setAttribute('data-overflow', String(wide)); });</script>\n</body>";
  html.replace(html.rfind("</body>"), 7, probe);
  std::ofstream(dir_ / "probe.html") << html;
  std::string chromium = "timeout 90 chromium --headless --no-sandbox --disable-gpu --no-first-run "
                         "--user-data-dir=" + (dir_ / "chromium-profile").string() + " ";
  std::string dom_file = (dir_ / "dom.html").string();
  int rc = std::system((chromium + "--virtual-time-budget=10000 --dump-dom file://" + (dir_ / "probe.html").string() +
                        " > " + dom_file + " 2>/dev/null").c_str());
  ASSERT_EQ(rc, 0);
  const std::string dom = read_file(dom_file);
  EXPECT_NE(dom.find("data-images=\"3/3\""), std::string::npos) << "not every image loaded";
  EXPECT_NE(dom.find("data-overflow=\"0\""), std::string::npos) << "a block is wider than the page (a formula that does not wrap)";

  std::string shot = (dir_ / "screenshot.png").string();
  rc = std::system((chromium + "--hide-scrollbars --window-size=1200,3600 --screenshot=" + shot + " file://" +
                    (dir_ / "index.html").string() + " >/dev/null 2>&1").c_str());
  ASSERT_EQ(rc, 0);
  Png p = read_png(shot);
  ASSERT_EQ(p.width, 1200u);
  auto [share, colors] = ink(p);
  EXPECT_GT(share, 0.03) << "the rendered page is (nearly) blank";
  EXPECT_GT(colors, 20u);
}

// The figures' axes as gnuplot draws them (GPVAL_Y_MIN/MAX after each plot, terminal unknown)
// against the data range of the column each panel plots: no panel may be a flat line.
TEST_F(ReportFiles, NoPanelsDataSpansUnderFivePercentOfItsAxis) {
  ASSERT_EQ(result_.exit_code, 0) << result_.out;
  for (std::string stem : {"triple_integrator", "harmonic_oscillator", "lti_cart_motor"}) {
    std::string gp = read_file(dir_ / (stem + ".gp"));
    std::size_t a = gp.find("set multiplot"), b = gp.find("unset multiplot");
    ASSERT_NE(a, std::string::npos);
    std::string body = gp.substr(a, b - a), probe = "set terminal unknown\n";
    std::vector<int> columns;
    std::istringstream lines(body);
    std::regex col(R"(using 1:(\d+))");
    for (std::string line; std::getline(lines, line);) {
      probe += line + "\n";
      std::smatch m;
      if (line.rfind("plot ", 0) == 0 && std::regex_search(line, m, col)) columns.push_back(std::stoi(m[1]));
      if ((line.rfind("plot ", 0) == 0 || line.rfind("     ", 0) == 0) && line.back() != '\\')
        probe += "print sprintf('AXIS %.17g %.17g', GPVAL_Y_MIN, GPVAL_Y_MAX)\n";
    }
    probe += "unset multiplot\n";
    std::ofstream(dir_ / "probe.gp") << probe;
    std::string axes = (dir_ / "axes.txt").string();
    ASSERT_EQ(std::system(("cd " + dir_.string() + " && gnuplot probe.gp 2> " + axes).c_str()), 0);
    std::vector<std::pair<double, double>> axis;
    std::istringstream ax(read_file(axes));
    for (std::string word; ax >> word;)
      if (word == "AXIS") {
        double lo, hi;
        ax >> lo >> hi;
        axis.push_back({lo, hi});
      }
    ASSERT_EQ(axis.size(), columns.size()) << stem;
    std::istringstream data(read_file(dir_ / (stem + ".dat")));
    std::map<int, std::pair<double, double>> range;
    for (std::string line; std::getline(data, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      double v;
      for (int c = 1; ls >> v; ++c) {
        auto it = range.emplace(c, std::make_pair(v, v)).first;
        it->second.first = std::min(it->second.first, v);
        it->second.second = std::max(it->second.second, v);
      }
    }
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const auto [lo, hi] = range.at(columns[k]);
      const double share = (hi - lo) / (axis[k].second - axis[k].first);
      EXPECT_GE(share, 0.05) << stem << " panel " << k + 1 << " (column " << columns[k] << "): data [" << lo << ", " << hi
                             << "] on the axis [" << axis[k].first << ", " << axis[k].second << "]";
    }
  }
}

TEST_F(ReportFiles, GnuplotScriptsReplotAfterTheReportIsMovedAndUnitsLabelTheAxes) {
  ASSERT_EQ(result_.exit_code, 0) << result_.out;
  fs::path moved = dir_.string() + "_moved";
  fs::remove_all(moved);
  fs::create_directories(moved);
  for (std::string ext : {".gp", ".dat"}) fs::copy_file(dir_ / ("lti_cart_motor" + ext), moved / ("lti_cart_motor" + ext));
  const std::string gp = read_file(moved / "lti_cart_motor.gp");
  EXPECT_EQ(gp.find(dir_.string()), std::string::npos) << "the script names a path of the folder it was written in";
  ASSERT_EQ(std::system(("cd " + moved.string() + " && gnuplot lti_cart_motor.gp 2>/dev/null").c_str()), 0);
  EXPECT_GT(read_png((moved / "lti_cart_motor.png").string()).width, 500u);
  for (std::string label : {"x_1 [m]", "x_3 [N]", "U [N]", "U' [N/s]", "U'' [N/s^2]", "t [s]"})
    EXPECT_NE(gp.find(label), std::string::npos) << label;
  fs::remove_all(moved);
}

TEST_F(ReportFiles, AnLtiSectionShowsThePlantsStatesAndTheReduction) {
  ASSERT_EQ(result_.exit_code, 0) << result_.out;
  std::string html = read_file(dir_ / "index.html");
  EXPECT_NE(html.find("the plant's n = 3 states"), std::string::npos);
  EXPECT_NE(html.find("Exact reduction"), std::string::npos);
  EXPECT_NE(html.find("U' [N/s]"), std::string::npos);
}

TEST(ReportCli, ASlowDesignSaysItsRunsHaveNotConverged) {
  std::string dir = ::testing::TempDir() + "/pbound_report_slow";
  auto r = run_pbound("report " + source_path("examples/triple_integrator.json") + " --lambda 893 -o " + dir, 300);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string html = read_file(fs::path(dir) / "index.html");
  EXPECT_NE(html.find("Not converged by t = 100"), std::string::npos);
  EXPECT_NE(read_file(fs::path(dir) / "triple_integrator.gp").find("Not converged by t = 100"), std::string::npos);
  auto s = run_pbound("simulate " + source_path("examples/triple_integrator.json") + " --lambda 893", 120);
  ASSERT_EQ(s.exit_code, 0) << s.out;
  EXPECT_EQ(s.out.find("every run within the certified bounds: yes"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("have NOT converged by t_end = 100"), std::string::npos) << s.out;
  fs::remove_all(dir);
}

TEST(ReportCli, BadOptionsExitWithCode2AndOneLine) {
  std::string spec = source_path("examples/triple_integrator.json");
  std::string dir = ::testing::TempDir() + "/pbound_report_bad";
  for (std::string args : {spec, spec + " -o /proc/nope/x",
                           spec + " " + source_path("examples/harmonic_oscillator.json") + " -o " + dir + " --lambda 7",
                           source_path("examples/missing.json") + " -o " + dir}) {
    auto r = run_pbound("report " + args, 60);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_EQ(testing::line_count(r.out), 1) << args << ": " << r.out;
  }
}

TEST(ReportCli, TightSectionShowsProvenBoundsAndATunedBracket) {
  // The oscillator: its tight bounds and tuning take about a second.
  std::string dir = ::testing::TempDir() + "/pbound_report_tight";
  auto r = run_pbound("report " + source_path("examples/harmonic_oscillator.json") + " -o " + dir + " --tight", 300);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(dir + "/index.html");
  std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("Tight bounds"), std::string::npos);
  EXPECT_NE(html.find("CERTIFIED"), std::string::npos);
  EXPECT_NE(html.find("refuted by an exact witness"), std::string::npos);
}

// A report refused for its input (exit 2) leaves no folder it created; a folder that was there
// stays.
TEST(ReportCommand, ARefusedReportLeavesNoFolderItMadeAndKeepsOneThatWasThere) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("pbound_refused_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string bad = testing::write_spec_file("report_null", "null");
  const testing::RunResult r = run_pbound("report " + bad + " -o " + dir.string(), 60);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_FALSE(fs::exists(dir)) << dir;
  EXPECT_EQ(run_pbound("report " + bad + " -o " + (dir / "a" / "b").string() + "/", 60).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir)) << dir << ": the folders it made, nested, are removed too";
  fs::create_directories(dir);
  EXPECT_EQ(run_pbound("report " + bad + " -o " + dir.string(), 60).exit_code, 2);
  EXPECT_TRUE(fs::is_directory(dir)) << dir;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pbound
