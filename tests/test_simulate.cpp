// pbound simulate: the recorded derivatives are those of the recorded signal, the runs stay
// within the certified bounds, the paper's runs converge, and the CLI's files and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "optimize/certified_loop.h"
#include "optimize/simulate_spec.h"
#include "input/spec.h"
#include "test_support.h"

namespace pbound {
namespace {

using testing::run_pbound;
using testing::source_path;

CertifiedLoop example_loop(const std::string& name, json* spec_out = nullptr) {
  json spec = load_spec_file(source_path("examples/" + name + ".json"));
  if (spec_out) *spec_out = spec;
  return certified_loop(spec, "", "");
}

// On each recorded interval [t_k, t_k+1], U^(j-1)(t_k+1) - U^(j-1)(t_k) must equal the
// trapezoid (h/2)(U^(j)(t_k) + U^(j)(t_k+1)) up to h^3/12 max|U^(j+2)| plus the integrator's
// error. We bound the defect relative to h max|U^(j)|: a wrong derivative (another order, a
// wrong factor j!) gives defects of order 1 here. U^(p) is only piecewise smooth (sigma is C^p):
// on an interval holding a breakpoint the defect is O(h jump(U^(p+1))), hence the fine grid.
double worst_trapezoid_defect(const Trajectory& tr, int j) {
  double scale = std::max(tr.max_abs[j], 1e-300), worst = 0;
  for (std::size_t k = 0; k + 1 < tr.size(); ++k) {
    double h = tr.t[k + 1] - tr.t[k];
    if (h <= 0) continue;
    double diff = tr.signal(k + 1, j - 1) - tr.signal(k, j - 1);
    double trap = 0.5 * h * (tr.signal(k, j) + tr.signal(k + 1, j));
    worst = std::max(worst, std::fabs(diff - trap) / (h * scale));
  }
  return worst;
}

void expect_derivatives_match_differences(const std::string& example, double t_end, double dt) {
  json spec;
  CertifiedLoop c = example_loop(example, &spec);
  SimulateRequest req;
  req.t_end = t_end;
  req.record_dt = dt;
  SimulationResult r = simulate_spec(spec, c, req);
  ASSERT_FALSE(r.runs.empty());
  for (std::size_t k = 0; k < 3 && k < r.runs.size(); ++k)
    for (int j = 1; j <= c.loop.p; ++j)
      EXPECT_LT(worst_trapezoid_defect(r.runs[k], j), 2e-3) << example << " run " << k + 1 << " order " << j;
}

TEST(Simulate, JetDerivativesAgreeWithFiniteDifferencesOfTheRecordedSignal) {
  expect_derivatives_match_differences("triple_integrator", 20, 0.0005);  // p = 2, through the U'' peak
  expect_derivatives_match_differences("harmonic_oscillator", 20, 0.0005);
  expect_derivatives_match_differences("hermite_chain", 20, 0.0005);      // p = 3
}

TEST(Simulate, AWrongDerivativeIsCaughtByTheDifferenceCheck) {
  // The check above could pass vacuously if the signal barely moved: scale U' by 1.01 and the
  // defect must grow well beyond the tolerance.
  json spec;
  CertifiedLoop c = example_loop("triple_integrator", &spec);
  SimulateRequest req;
  req.t_end = 40;
  req.record_dt = 0.002;
  req.x0 = {"446.7937,-69.875,11.05"};
  Trajectory tr = simulate_spec(spec, c, req).runs[0];
  for (std::size_t k = 0; k < tr.size(); ++k) tr.U[k * (tr.p + 1) + 1] *= 1.01;
  EXPECT_GT(worst_trapezoid_defect(tr, 1), 2e-3);
}

TEST(Simulate, NoRunExceedsTheCertifiedBound) {
  for (std::string ex : {"triple_integrator", "harmonic_oscillator", "hermite_chain", "skew_two_frequencies"}) {
    json spec;
    CertifiedLoop c = example_loop(ex, &spec);
    SimulateRequest req;
    req.record_dt = 0.01;
    req.t_end = 100;
    SimulationResult r = simulate_spec(spec, c, req);
    EXPECT_EQ(r.runs.size(), 10u) << ex;
    for (const auto& tr : r.runs) {
      ASSERT_TRUE(tr.finite) << ex;
      for (int j = 0; j <= c.loop.p; ++j) EXPECT_LE(Rational(tr.max_abs[j]), c.bound[j]) << ex << " order " << j;
    }
    EXPECT_TRUE(within_certified_bounds(r, c)) << ex;
  }
}

TEST(Simulate, ThePapersRunsConvergeToTheOrigin) {
  for (auto [ex, t_end] : {std::pair<std::string, double>{"triple_integrator", 400}, {"harmonic_oscillator", 200}}) {
    json spec;
    CertifiedLoop c = example_loop(ex, &spec);
    SimulateRequest req;
    req.t_end = t_end;
    SimulationResult r = simulate_spec(spec, c, req);
    ASSERT_TRUE(r.first_is_highlight);
    for (const auto& tr : r.runs) {
      EXPECT_LT(tr.final_distance, 1e-6) << ex;
      double start = 0;
      for (double v : tr.x0) start += v * v;
      EXPECT_LT(tr.final_distance, 1e-6 * std::sqrt(start)) << ex;
    }
  }
}

TEST(Simulate, TheDefaultSetStartsWithTheSpecsStateThenScaledCopies) {
  json spec;
  CertifiedLoop c = example_loop("triple_integrator", &spec);
  SimulateRequest req;
  req.t_end = 1;
  SimulationResult r = simulate_spec(spec, c, req);
  ASSERT_EQ(r.runs.size(), 10u);
  EXPECT_EQ(r.runs[0].x0, (std::vector<double>{446.7937, -69.875, 11.05}));
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(r.runs[9].x0[i], 0.1 * r.runs[0].x0[i]);
  EXPECT_EQ(r.runs[0].t.front(), 0.0);
  EXPECT_EQ(r.runs[0].t.back(), 1.0);
}

// An lti spec simulates the plant itself: x' = A x + b nu_c(M x) in the plant's coordinates. Its
// certified coordinates z = M x then follow the reduced loop (a chain or skew system) from
// M x0, integrated independently here, and the signals are the same functions of time.
TEST(Simulate, AnLtiRunIsThePlantsAndItsCertifiedCoordinatesFollowTheReducedLoop) {
  for (std::string ex : {"lti_double_integrator_rotated", "lti_oscillator_rotated", "lti_cart_motor"}) {
    json spec;
    CertifiedLoop c = example_loop(ex, &spec);
    ASSERT_TRUE(c.lti) << ex;
    ASSERT_EQ(c.loop.A, c.lti->problem.reduction.A) << "the plant's own A";
    const RationalMatrix& M = c.lti->problem.reduction.M;
    SimulateRequest req;
    req.t_end = 10;
    req.record_dt = 0.5;
    SimulationResult plant = simulate_spec(spec, c, req);
    for (std::size_t k = 0; k < 3; ++k) {
      const Trajectory& tr = plant.runs[k];
      std::vector<double> z0(M.size(), 0.0);
      for (std::size_t r = 0; r < M.size(); ++r)
        for (int i = 0; i < tr.n; ++i) z0[r] += M[r][i].get_d() * tr.x0[i];
      SimulationOptions o;
      o.t_end = 10;
      o.record_dt = 0.5;
      Trajectory reduced = simulate(c.certified_coordinates, {z0}, o).at(0);
      std::size_t matched = 0;
      for (std::size_t a = 0, b = 0; a < tr.size() && b < reduced.size();) {
        if (tr.t[a] < reduced.t[b]) { ++a; continue; }
        if (reduced.t[b] < tr.t[a]) { ++b; continue; }
        for (std::size_t r = 0; r < M.size(); ++r) {
          double z = 0;
          for (int i = 0; i < tr.n; ++i) z += M[r][i].get_d() * tr.state(a, i);
          EXPECT_NEAR(z, reduced.state(b, static_cast<int>(r)), 1e-6 * (1 + std::fabs(z))) << ex << " t = " << tr.t[a];
        }
        for (int j = 0; j <= c.loop.p; ++j)
          EXPECT_NEAR(tr.signal(a, j), reduced.signal(b, j), 1e-6 * (1 + std::fabs(tr.signal(a, j)))) << ex << " order " << j;
        ++matched, ++a, ++b;
      }
      EXPECT_GE(matched, 20u) << ex;  // the grid t = 0.5, 1, ..., 10 and t = 0
    }
  }
}

TEST(SimulateCli, CsvHasAHeaderAndOneRowPerRecordedTime) {
  std::string csv = ::testing::TempDir() + "/pbound_sim_" + std::to_string(::getpid()) + ".csv";
  auto r = run_pbound("simulate " + source_path("examples/triple_integrator.json") +
                     " --x0 446.7937,-69.875,11.05 --x0 1,2,3 --t-end 400 --json --csv " + csv,
                 60);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  json j = json::parse(r.out);
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_TRUE(j["within_certified_bounds"].get<bool>());
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "run,t,x1,x2,x3,U,U1,U2");
  std::size_t rows = 0, recorded = j["runs"][0]["recorded_times"].get<std::size_t>() +
                                   j["runs"][1]["recorded_times"].get<std::size_t>();
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 7) << line;
  }
  EXPECT_EQ(rows, recorded);
}

TEST(SimulateCli, BadOptionsExitWithCode2AndOneLine) {
  std::string spec = source_path("examples/triple_integrator.json");
  for (std::string args : {"--x0 1,2", "--x0 1,2,x", "--x0 1,,3", "--x0 1,2,3,", "--t-end -1", "--t-end 1e9",
                           "--beta 1", "--dt -1", "--x0 1e300,0,0", "--t-end 100 --dt 1e-6"}) {
    auto r = run_pbound("simulate " + spec + " " + args, 30);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_EQ(testing::line_count(r.out), 1) << args << ": " << r.out;
  }
  auto bad = testing::write_spec_file("bad_simulation",
                                      R"({"system": {"type": "skew_symmetric", "A": [["0","5"],["-5","0"]], "b": ["0","1"]},
                                          "p": 1, "R": ["2","2"], "alpha": "1/2", "simulation": {"x0": [["1"]]}})");
  auto r = run_pbound("simulate " + bad, 30);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("simulation.x0[0]"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace pbound
