// pbound export for firmware: --derivatives evaluates U, U', ..., U^(p) as the engine does (the
// compiled C against the engine's exact and interval jets at random states), --type float,
// --name keeps two headers apart in one program compiled with -std=c99 -Wall -Wextra -pedantic
// -Werror, and the header's macros carry the certificate.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "interval/interval.h"
#include "numeric/jets.h"
#include "optimize/certified_loop.h"
#include "input/spec.h"
#include "test_support.h"

namespace pbound {
namespace {

namespace fs = std::filesystem;
using testing::run_pbound;
using testing::source_path;

const std::string kCompile = "gcc -std=c99 -Wall -Wextra -pedantic -Werror -O2";

std::string read_text(const fs::path& p) { return testing::read_text_file(p.string()); }
fs::path scratch(const std::string& name) { return testing::scratch_dir("fw_" + name); }

// A driver reading states (one per line) and printing, per state, u then d[0..p].
std::string driver(const std::string& name, const std::string& type) {
  const std::string N = [&] {
    std::string s = name;
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
  }();
  return "#include <stdio.h>\n#include \"" + name + ".h\"\nint main(int argc, char** argv) {\n  FILE* in = fopen(argv[1], \"r\");\n"
         "  " + type + " x[" + N + "_N], d[" + N + "_P + 1];\n  int i;\n  if (argc < 2 || !in) return 3;\n  for (;;) {\n"
         "    for (i = 0; i < " + N + "_N; ++i) { double v; if (fscanf(in, \"%lf\", &v) != 1) return i == 0 ? 0 : 4; x[i] = (" + type + ")v; }\n"
         "    printf(\"%.17g\", (double)" + name + "_feedback(x));\n    " + name + "_derivatives(x, d);\n"
         "    for (i = 0; i <= " + N + "_P; ++i) printf(\" %.17g\", (double)d[i]);\n    printf(\"\\n\");\n  }\n}\n";
}

// Exports `spec` with --derivatives under `name`, compiles the driver, runs it on the states:
// one row (u, d[0..p]) per state.
std::vector<std::vector<double>> compiled_rows(const std::string& spec, const std::string& name, const std::string& type,
                                               const std::vector<std::vector<double>>& states) {
  fs::path dir = scratch(name);
  auto r = run_pbound("export " + spec + " --lang c --derivatives --type " + type + " --name " + name + " -o " +
                          (dir / (name + ".h")).string(),
                      120);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::ofstream(dir / "driver.c") << driver(name, type);
  {
    std::ofstream s(dir / "states.txt");
    s.precision(17);
    for (const auto& x : states) {
      for (double v : x) s << v << " ";
      s << "\n";
    }
  }
  std::string exe = (dir / "driver").string();
  std::string cc = kCompile + " -o " + exe + " " + (dir / "driver.c").string() + " -lm";
  EXPECT_EQ(std::system(cc.c_str()), 0) << cc;
  std::string out = (dir / "rows.txt").string();
  EXPECT_EQ(std::system(("timeout 60 " + exe + " " + (dir / "states.txt").string() + " > " + out).c_str()), 0);
  std::vector<std::vector<double>> rows;
  std::ifstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::vector<double> row;
    for (double v; ls >> v;) row.push_back(v);
    rows.push_back(row);
  }
  fs::remove_all(dir);
  return rows;
}

// The compiled derivatives against the engine's interval jets: within `rel` of the largest
// term's size (double or float arithmetic, cancellation included), plus the enclosure's width.
void expect_compiled_derivatives_match(const std::string& example, const std::string& type, double rel) {
  const std::string spec = source_path("examples/" + example + ".json");
  CertifiedLoop c = certified_loop(load_spec_file(spec), "", "");
  auto states = testing::random_states(c.loop.n, 2000, 3, true);
  auto rows = compiled_rows(spec, "fw_" + example, type, states);
  ASSERT_EQ(rows.size(), states.size()) << example;
  JetEvaluator<Interval> jet(c.loop, c.loop.p);
  double worst = 0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    std::vector<Interval> x(states[k].begin(), states[k].end());
    std::vector<Interval> want = jet.derivatives(x);
    ASSERT_EQ(rows[k].size(), want.size() + 1);
    for (std::size_t j = 0; j < want.size(); ++j) {
      const double got = rows[k][j + 1], mid = want[j].mid();
      const double tol = rel * (1 + std::fabs(mid)) + (want[j].hi() - want[j].lo());
      const double err = std::max(std::fabs(got - want[j].lo()), std::fabs(got - want[j].hi()));
      worst = std::max(worst, err / (1 + std::fabs(mid)));
      ASSERT_LE(err, tol) << example << " " << type << " state " << k << " " << pbound::testing::text_of(states[k]) << " order " << j << ": " << got << " vs " << mid;
    }
    ASSERT_EQ(rows[k][0], rows[k][1]) << "feedback() and derivatives()[0] differ";
  }
  std::cout << example << " (" << type << "): worst error / (1 + |U^(j)|) = " << worst << "\n";
}

TEST(ExportFirmware, CompiledDerivativesAreTheEnginesJetsAtRandomStates) {
  expect_compiled_derivatives_match("triple_integrator", "double", 1e-9);
  expect_compiled_derivatives_match("hermite_chain", "double", 1e-9);
  expect_compiled_derivatives_match("harmonic_oscillator", "double", 1e-9);
  expect_compiled_derivatives_match("lti_double_integrator_rotated", "double", 1e-9);  // the plant's 5 states
  expect_compiled_derivatives_match("lti_oscillator_rotated", "double", 1e-9);
}

TEST(ExportFirmware, FloatHeadersMatchTheEngineToSinglePrecision) {
  expect_compiled_derivatives_match("triple_integrator", "float", 1e-3);
  expect_compiled_derivatives_match("harmonic_oscillator", "float", 1e-4);
}

TEST(ExportFirmware, TwoHeadersWithDifferentNamesCompileIntoOneProgram) {
  fs::path dir = scratch("two");
  for (auto [ex, name, type] : {std::tuple<std::string, std::string, std::string>{"triple_integrator", "chain", "double"},
                                {"harmonic_oscillator", "osc", "float"}}) {
    auto r = run_pbound("export " + source_path("examples/" + ex + ".json") + " --lang c --derivatives --type " + type +
                            " --name " + name + " -o " + (dir / (name + ".h")).string(),
                        60);
    ASSERT_EQ(r.exit_code, 0) << r.out;
  }
  std::ofstream(dir / "main.c") << R"(#include <stdio.h>
#include "chain.h"
#include "osc.h"
int main(void) {
  const double x[CHAIN_N] = {1.0, -0.5, 0.25};
  const float y[OSC_N] = {2.0f, -2.0f};
  double d[CHAIN_P + 1];
  float e[OSC_P + 1];
  chain_derivatives(x, d);
  osc_derivatives(y, e);
  printf("%s %d %s %d %.17g %.9g\n", CHAIN_CERTIFICATE, CHAIN_CERTIFIED, OSC_CERTIFICATE, OSC_CERTIFIED, d[0], (double)e[0]);
  return CHAIN_BOUND2 <= CHAIN_R2 && OSC_BOUND1 <= OSC_R1 ? 0 : 5;
}
)";
  const std::string exe = (dir / "main").string();
  ASSERT_EQ(std::system((kCompile + " -o " + exe + " " + (dir / "main.c").string() + " -lm").c_str()), 0);
  ASSERT_EQ(std::system((exe + " > " + (dir / "out.txt").string()).c_str()), 0);
  std::istringstream out(read_text(dir / "out.txt"));
  std::string chain_kind, osc_kind;
  int chain_ok = -1, osc_ok = -1;
  double u_chain = 0, u_osc = 0;
  out >> chain_kind >> chain_ok >> osc_kind >> osc_ok >> u_chain >> u_osc;
  // The paper's lambda = 13/2: the recursion does not prove U'' <= 18, so export computed the tight certificate.
  EXPECT_EQ(chain_kind, "tight");
  EXPECT_EQ(chain_ok, 1);
  EXPECT_EQ(osc_kind, "hemisphere");
  EXPECT_EQ(osc_ok, 1);
  CertifiedLoop c = certified_loop(load_spec_file(source_path("examples/triple_integrator.json")), "", "");
  EXPECT_NEAR(u_chain, c.chain->feedback({Rational(1), Rational(-1, 2), Rational(1, 4)}).get_d(), 1e-14);
  EXPECT_NEAR(u_osc, 0.35 * 2.0 / 3.0, 1e-6);  // -beta x2 / sqrt(1 + |x|^2) at (2, -2)
  fs::remove_all(dir);
}

TEST(ExportFirmware, ATightOnlyLambdaGetsTheTightCertificateAndNoFalseWarning) {
  fs::path dir = scratch("tightonly");
  auto r = run_pbound("export " + source_path("examples/triple_integrator.json") + " --lang c --name c --lambda 1.75601100922 -o " +
                          (dir / "c.h").string(),
                      120);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  const std::string h = read_text(dir / "c.h");
  EXPECT_NE(h.find("#define C_CERTIFICATE \"tight\""), std::string::npos);
  EXPECT_NE(h.find("#define C_CERTIFIED 1"), std::string::npos);
  EXPECT_EQ(h.find(" NO"), std::string::npos) << "no order may read as failing when a certificate proves it";
  EXPECT_EQ(h.find("WARNING"), std::string::npos);
  // The recursion alone does not prove U'' there (P_2 = 416.8 > 18): the header says which one holds.
  EXPECT_NE(h.find("the recursion certificate does not prove every order at this gain"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ExportFirmware, TheDefaultNameIsTheSpecFileNameAsACIdentifier) {
  fs::path dir = scratch("names");
  fs::copy_file(source_path("examples/harmonic_oscillator.json"), dir / "2nd-order plant.json");
  auto r = run_pbound("export '" + (dir / "2nd-order plant.json").string() + "' --lang c -o " + (dir / "h.h").string(), 60);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string h = read_text(dir / "h.h");
  EXPECT_NE(h.find("static inline double c_2nd_order_plant_feedback("), std::string::npos);
  EXPECT_NE(h.find("#ifndef C_2ND_ORDER_PLANT_H"), std::string::npos);
  for (std::string bad : {"_x", "9lives", "a-b", ""}) {
    auto b = run_pbound("export " + source_path("examples/harmonic_oscillator.json") + " --lang c --name '" + bad + "' -o " +
                            (dir / "b.h").string(),
                        60);
    EXPECT_EQ(b.exit_code, 2) << bad << ": " << b.out;
    EXPECT_EQ(testing::line_count(b.out), 1) << b.out;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pbound
