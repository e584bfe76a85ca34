// The path from a plant to a controller on a board, as a user takes it: an lti plant in its
// physical coordinates (examples/lti_cart_motor.json: position, velocity and a motor's force),
// tuned on tight certificates into a design file, reported, exported as two headers (double with
// its derivatives, float) compiled into one C program, whose printed values are the engine's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "interval/interval.h"
#include "numeric/jets.h"
#include "optimize/certified_loop.h"
#include "input/design_spec.h"
#include "input/spec.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {

namespace fs = std::filesystem;
using testing::run_pbound;
using testing::source_path;

std::string read_text(const fs::path& p) { return testing::read_text_file(p.string()); }

TEST(UserPath, PlantToTunedDesignToReportToTwoHeadersInOneProgram) {
  fs::path dir = fs::path(::testing::TempDir()) / ("pbound_user_path_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string design = (dir / "design.json").string();

  auto tune = run_pbound("tune " + source_path("examples/lti_cart_motor.json") + " --tight -o " + design, 300);
  ASSERT_EQ(tune.exit_code, 0) << tune.out;
  json d = load_spec_file(design);
  std::optional<DesignRecord> rec = parse_design(d);
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->certificate, "tight");
  EXPECT_EQ(rec->gain_name, "lambda");

  auto report = run_pbound("report " + design + " -o " + (dir / "report").string(), 300);
  ASSERT_EQ(report.exit_code, 0) << report.out;
  const std::string html = read_text(dir / "report" / "index.html");
  EXPECT_NE(html.find("the design's, proven again now"), std::string::npos);
  EXPECT_NE(html.find("U'' [N/s^2]"), std::string::npos) << "the page names the units";
  EXPECT_NE(read_text(dir / "report" / "design.gp").find("x_1 [m]"), std::string::npos);

  auto a = run_pbound("export " + design + " --lang c --name a --derivatives -o " + (dir / "a.h").string(), 300);
  ASSERT_EQ(a.exit_code, 0) << a.out;
  auto b = run_pbound("export " + design + " --lang c --name b --type float -o " + (dir / "b.h").string(), 300);
  ASSERT_EQ(b.exit_code, 0) << b.out;

  const std::vector<std::vector<double>> states = {{1.5, 0, 0}, {-0.25, 0.5, 1}, {40, -3, 0.125}, {1e-3, 2e-3, -1e-3}};
  std::string main = "#include <stdio.h>\n#include \"a.h\"\n#include \"b.h\"\nint main(void) {\n"
                     "  static const double xs[][A_N] = {";
  for (const auto& x : states) main += "{" + std::to_string(x[0]) + ", " + std::to_string(x[1]) + ", " + std::to_string(x[2]) + "}, ";
  main += "};\n  unsigned k;\n  int i;\n  for (k = 0; k < sizeof xs / sizeof xs[0]; ++k) {\n"
          "    double d[A_P + 1];\n    float y[B_N];\n    for (i = 0; i < B_N; ++i) y[i] = (float)xs[k][i];\n"
          "    a_derivatives(xs[k], d);\n"
          "    printf(\"%.17g %.17g %.17g %.17g %.9g\\n\", a_feedback(xs[k]), d[0], d[1], d[2], (double)b_feedback(y));\n  }\n"
          "  printf(\"%s %d %d %.17g %.17g\\n\", A_CERTIFICATE, A_CERTIFIED, B_CERTIFIED, A_LAMBDA, A_BOUND2);\n  return 0;\n}\n";
  std::ofstream(dir / "main.c") << main;
  const std::string exe = (dir / "main").string();
  ASSERT_EQ(std::system(("gcc -std=c99 -Wall -Wextra -pedantic -Werror -O2 -o " + exe + " " + (dir / "main.c").string() + " -lm")
                            .c_str()),
            0);
  ASSERT_EQ(std::system((exe + " > " + (dir / "out.txt").string()).c_str()), 0);

  // The engine: the design's loop in the plant's coordinates, interval jets.
  CertifiedLoop c = certified_loop(d, "", "");
  ASSERT_EQ(c.loop.n, 3);
  JetEvaluator<Interval> jet(c.loop, c.loop.p);
  std::istringstream out(read_text(dir / "out.txt"));
  for (const auto& x : states) {
    double u, d0, d1, d2, uf;
    ASSERT_TRUE(out >> u >> d0 >> d1 >> d2 >> uf);
    std::vector<Interval> xi(x.begin(), x.end());
    std::vector<Interval> want = jet.derivatives(xi);
    const double got[] = {d0, d1, d2};
    for (int j = 0; j <= 2; ++j)
      EXPECT_NEAR(got[j], want[j].mid(), 1e-12 * (1 + std::fabs(want[j].mid())) + (want[j].hi() - want[j].lo())) << "order " << j;
    EXPECT_EQ(u, d0);
    EXPECT_NEAR(uf, want[0].mid(), 1e-5 * (1 + std::fabs(want[0].mid()))) << "float";
  }
  std::string kind;
  int a_ok = 0, b_ok = 0;
  double lambda = 0, bound2 = 0;
  ASSERT_TRUE(out >> kind >> a_ok >> b_ok >> lambda >> bound2);
  EXPECT_EQ(kind, "tight");
  EXPECT_EQ(a_ok, 1);
  EXPECT_EQ(b_ok, 1);
  EXPECT_EQ(Rational(lambda), Rational(nearest_double(rec->gain)));
  EXPECT_GE(Rational(bound2), rec->orders.at(2).upper) << "the macro is the recorded bound rounded up";
  EXPECT_LE(Rational(bound2), c.R[2]);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pbound
