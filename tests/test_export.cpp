// pbound export --lang c: the header compiles with the system C compiler as C99 and computes
// the engine's exact feedback to 1e-12 relative at 10^4 states (saturated and linear regions).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "numeric/jets.h"
#include "optimize/certified_loop.h"
#include "input/spec.h"
#include "test_support.h"

namespace pbound {
namespace {

namespace fs = std::filesystem;
using testing::run_pbound;
using testing::random_states;
using testing::source_path;

const char* kDriver = R"(#include <stdio.h>
#include "controller.h"
int main(int argc, char** argv) {
  FILE* in = fopen(argv[1], "r");
  double x[PBOUND_N];
  if (!in || argc < 2) return 3;
  for (;;) {
    int i;
    for (i = 0; i < PBOUND_N; ++i)
      if (fscanf(in, "%lf", &x[i]) != 1) return i == 0 ? 0 : 4;
    printf("%.17g\n", pbound_feedback(x));
  }
}
)";

// Exports the spec's controller, compiles the driver against it, runs it on `states` and
// returns u for each state.
std::vector<double> compiled_feedback(const std::string& example, const std::vector<std::vector<double>>& states) {
  fs::path dir = fs::path(::testing::TempDir()) / ("pbound_export_" + example + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto r = run_pbound("export " + source_path("examples/" + example + ".json") + " --lang c --name pbound -o " +
                          (dir / "controller.h").string(),
                      60);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::ofstream(dir / "driver.c") << kDriver;
  {
    std::ofstream s(dir / "states.txt");
    char buf[64];
    for (const auto& x : states) {
      for (double v : x) {
        std::snprintf(buf, sizeof buf, "%.17g ", v);
        s << buf;
      }
      s << "\n";
    }
  }
  std::string exe = (dir / "driver").string();
  std::string cc = "cc -std=c99 -pedantic -Wall -Wextra -Werror -O2 -o " + exe + " " + (dir / "driver.c").string() + " -lm";
  EXPECT_EQ(std::system(cc.c_str()), 0) << cc;
  std::string out = (dir / "u.txt").string();
  EXPECT_EQ(std::system(("timeout 60 " + exe + " " + (dir / "states.txt").string() + " > " + out).c_str()), 0);
  std::vector<double> u;
  std::ifstream in(out);
  for (double v; in >> v;) u.push_back(v);
  std::error_code ec;
  fs::remove_all(dir, ec);
  return u;
}

TEST(ExportC, TheCompiledChainControllerIsTheExactFeedbackTo1e12) {
  CertifiedLoop c = certified_loop(load_spec_file(source_path("examples/triple_integrator.json")), "", "");
  const ChainFeedback& f = c.chain->feedback;
  auto states = random_states(f.n, 10000, 7);
  std::vector<double> u = compiled_feedback("triple_integrator", states);
  ASSERT_EQ(u.size(), states.size());
  int linear = 0, saturated = 0;
  const Rational L = f.sigma.back().pieces().front().to.value();  // end of the outer linear zone
  const Rational S = f.sigma.back().pieces().back().from;         // start of the saturated zone
  for (std::size_t k = 0; k < states.size(); ++k) {
    std::vector<Rational> x(states[k].begin(), states[k].end());
    Rational exact = f(x);
    // The outer saturation's argument and the size of the terms summed into it: with cancelling
    // terms, double arithmetic has an absolute error ~ eps * (sum of |terms|) there, times
    // a_n sigma_n' <= a_n alpha-bar; so the floor is 1e-13 (sum of |terms|) a_n max|sigma_n'|,
    // with max|sigma'| <= 3/2 for the paper's quartic (sigma_bar[n,1]).
    Rational inner(0), terms(0);
    for (int i = 0; i < f.n; ++i) {
      Rational arg = inner;
      terms = abs_q(inner);
      for (int col = 0; col < f.n; ++col) {
        arg += f.k[i][col] * x[col];
        terms += abs_q(f.k[i][col] * x[col]);
      }
      if (i == f.n - 1) {
        if (abs_q(arg) <= L) ++linear;
        if (abs_q(arg) >= S) ++saturated;
      }
      inner = f.a[i] * f.sigma[i](arg);
    }
    double floor = 1e-13 * terms.get_d() * f.a.back().get_d() * 1.5;
    double err = std::fabs(u[k] - exact.get_d());
    EXPECT_LE(err, 1e-12 * std::fabs(exact.get_d()) + floor) << "state " << k << " " << pbound::testing::text_of(states[k]) << " u = " << u[k] << " exact " << exact.get_d();
    if (err > 1e-12 * std::fabs(exact.get_d()) + floor) break;
  }
  EXPECT_GT(linear, 1000);
  EXPECT_GT(saturated, 1000);
}

void expect_skew_controller_matches(const std::string& example) {
  CertifiedLoop c = certified_loop(load_spec_file(source_path("examples/" + example + ".json")), "", "");
  auto states = random_states(c.loop.n, 10000, 11);
  std::vector<double> u = compiled_feedback(example, states);
  ASSERT_EQ(u.size(), states.size());
  // (1 + |x|^2)^(-alpha) is irrational in general: the engine's value is a rigorous interval
  // enclosure (outward rounding, MPFR powers), a few ulps wide.
  JetEvaluator<Interval> jet(c.loop, 0);
  for (std::size_t k = 0; k < states.size(); ++k) {
    std::vector<Interval> x(states[k].begin(), states[k].end());
    Interval exact = jet.feedback(x.data());
    double mid = exact.mid();
    double err = std::max(std::fabs(u[k] - exact.lo()), std::fabs(u[k] - exact.hi()));
    // b'x cancels when its terms have opposite signs: an absolute floor of 1e-16 (|u| < 1), plus
    // the enclosure's own width (a few ulps of the terms, since every operation rounds outward).
    double tol = 1e-12 * std::fabs(mid) + 1e-16 + (exact.hi() - exact.lo());
    EXPECT_LE(err, tol) << example << " state " << k << " " << pbound::testing::text_of(states[k]);
    if (err > tol) break;
  }
}

TEST(ExportC, TheCompiledSkewControllersAreTheEnginesFeedbackTo1e12) {
  expect_skew_controller_matches("harmonic_oscillator");
  expect_skew_controller_matches("skew_two_frequencies");
}

TEST(ExportC, TheHeaderCarriesTheCertificateSummary) {
  std::string out = ::testing::TempDir() + "/pbound_export_summary.h";
  auto r = run_pbound("export " + source_path("examples/harmonic_oscillator.json") + " --lang c -o " + out, 60);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(out);
  std::stringstream s;
  s << in.rdbuf();
  for (std::string must : {"spec hash:   fnv1a64:", "Theorem 2", "beta:        7/20", "beta_max:", "#include <math.h>"})
    EXPECT_NE(s.str().find(must), std::string::npos) << must;
  EXPECT_EQ(s.str().find("malloc"), std::string::npos);
}

TEST(ExportC, BadRequestsExitWithCode2AndOneLine) {
  std::string out = ::testing::TempDir() + "/pbound_export_bad.h";
  for (std::string args : {"examples/triple_integrator.json --lang rust -o " + out,
                           std::string("examples/triple_integrator.json --lang c"),
                           "examples/ssy_double_integrator.json --lang c -o " + out,
                           "examples/harmonic_oscillator.json --lang c --lambda 3 -o " + out,
                           "examples/triple_integrator.json --lang c --lambda 1/2 -o " + out}) {
    auto r = run_pbound("export " + source_path("") + args, 60);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_EQ(testing::line_count(r.out), 1) << args << ": " << r.out;
  }
}

}  // namespace
}  // namespace pbound
