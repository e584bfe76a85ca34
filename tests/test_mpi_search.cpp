// The branch-and-bound across the ranks of an MPI job (src/distributed/), run through mpirun:
// the batches and the merge order do not depend on the number of ranks, so 2 and 3 ranks give
// the same result (all but the timings) and the same proof log, which the checker accepts; the
// brackets agree with a single process's (each lower bound below the other's upper bound, the
// same verdicts); a tampered leaf is rejected; bad input and a dead rank end the job with one
// line. Built only when CMake finds MPI.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "exact/rational.h"
#include "test_support.h"
#include "exact/rational_convert.h"

namespace pbound {
namespace {
using namespace pbound::testing;

// mpirun with N ranks on this machine whatever its cores (--oversubscribe), as root too, with
// only pbound's own lines on stderr (--quiet); env: extra VAR=value settings.
RunResult run_mpi(int ranks, const std::string& args, const std::string& env = "") {
  const std::string launcher = "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + env + " timeout 120 " +
                               std::string(PBOUND_MPIEXEC) + " --oversubscribe --quiet -np " + std::to_string(ranks) + " ";
  return run_command(launcher + PBOUND_BINARY + " " + args + " 2>&1");
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/pbound_mpi_" + std::to_string(::getpid()) + "_" + name;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The JSON result without its wall times (the only part that may differ between runs).
nlohmann::json without_times(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("seconds");
    for (auto& [key, value] : j.items()) value = without_times(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = without_times(value);
  }
  return j;
}

nlohmann::json json_of(const RunResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.out;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

Rational rational_at(const nlohmann::json& j, const char* key) { return parse_rational(j.at(key).get<std::string>()); }

// `certify --tight ARGS` on 2 and 3 ranks: the same result; against one process, per order
// the same verdict and brackets that overlap.
void expect_ranks_agree(const std::string& args) {
  const nlohmann::json single = json_of(run_pbound(args + " --json"));
  const nlohmann::json two = json_of(run_mpi(2, args + " --json")), three = json_of(run_mpi(3, args + " --json"));
  ASSERT_FALSE(two.empty() || three.empty() || single.empty());
  EXPECT_EQ(without_times(two), without_times(three)) << args;
  ASSERT_EQ(two["bounds"].size(), single["bounds"].size());
  for (std::size_t i = 0; i < single["bounds"].size(); ++i) {
    const nlohmann::json &m = two["bounds"][i], &s = single["bounds"][i];
    EXPECT_EQ(m["status"], s["status"]) << args << " order " << s["order"];
    EXPECT_LE(rational_at(m, "lower"), rational_at(s, "upper")) << args << " order " << s["order"];
    EXPECT_LE(rational_at(s, "lower"), rational_at(m, "upper")) << args << " order " << s["order"];
  }
}

const std::string kPaper = source_path("examples/triple_integrator.json");

TEST(MpiSearch, TwoAndThreeRanksGiveOneResultWhoseBracketsAgreeWithOneProcess) {
  expect_ranks_agree("certify " + kPaper + " --tight");
}

TEST(MpiSearch, ARunStoppedByTheBoxBudgetGivesOneBracketOnTwoAndThreeRanks) {
  expect_ranks_agree("certify " + kPaper + " --tight --gap 0.0001 --max-boxes 700");
}

// The tuned lambda on 2 ranks is certified, and each run's certified lambda lies above the
// other's refuted one (smaller lambda is more aggressive).
TEST(MpiSearch, TuneTightOnTwoRanksBracketsTheSameLambdaAsOneProcess) {
  const nlohmann::json single = json_of(run_pbound("tune " + kPaper + " --tight --bracket 0.05 --json"));
  const nlohmann::json mpi = json_of(run_mpi(2, "tune " + kPaper + " --tight --bracket 0.05 --json"));
  ASSERT_FALSE(single.empty() || mpi.empty());
  EXPECT_EQ(mpi["status"], "CERTIFIED");
  EXPECT_LT(rational_at(single["refuted"], "lambda"), rational_at(mpi, "lambda"));
  EXPECT_LT(rational_at(mpi["refuted"], "lambda"), rational_at(single, "lambda"));
}

TEST(MpiSearch, TwoAndThreeRanksWriteTheSameProofLogAndTheCheckerAcceptsIt) {
  const std::string two = temp_path("two.jsonl"), three = temp_path("three.jsonl");
  RunResult r2 = run_mpi(2, "certify " + kPaper + " --tight --proof-log " + two);
  ASSERT_EQ(r2.exit_code, 0) << r2.out;
  RunResult r3 = run_mpi(3, "certify " + kPaper + " --tight --proof-log " + three);
  ASSERT_EQ(r3.exit_code, 0) << r3.out;
  EXPECT_EQ(read_file(three), read_file(two));
  RunResult check = run_pbound("check " + three);
  EXPECT_EQ(check.exit_code, 0) << check.out;
  EXPECT_NE(check.out.find("OK"), std::string::npos) << check.out;
}

// The checker trusts no rank: a leaf whose enclosure a rank got wrong (here: made [0, 0])
// fails at that leaf.
TEST(MpiSearch, ALeafTamperedInTheThreeRankLogIsRejectedAtThatLeaf) {
  const std::string mpi = temp_path("tampered.jsonl");
  RunResult r = run_mpi(3, "certify " + kPaper + " --tight --proof-log " + mpi);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string log = read_file(mpi);
  const std::regex leaf("\"enclosure\":\\[\"[^\"]+\",\"[^\"]+\"\\](,\"hi\":[^\\n]*\"id\":\"(tight\\.leaf\\[[0-9,]+\\])\")");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, leaf));
  const std::string id = m[2];
  log = std::string(m.prefix()) + "\"enclosure\":[\"0\",\"0\"]" + std::string(m[1]) + std::string(m.suffix());
  std::ofstream(mpi) << log;
  RunResult check = run_pbound("check " + mpi);
  EXPECT_EQ(check.exit_code, 1) << check.out;
  EXPECT_NE(check.out.find(id), std::string::npos) << "expected the failure at " << id << ":\n" << check.out;
}

TEST(MpiSearch, BadInputOnThreeRanksIsOneLineAndExitCodeTwo) {
  RunResult r = run_mpi(3, "certify " + temp_path("missing.json") + " --tight");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(line_count(r.out), 1) << r.out;
  EXPECT_EQ(r.out.rfind("pbound: error:", 0), 0u) << r.out;
}

// PBOUND_TEST_KILL_RANK=2: rank 2 kills itself (SIGKILL) in the middle of the first search.
// Rank 0 says so in one line and writes nothing; mpirun's exit status is the dead rank's
// (128 + 9), rank 0's own is 1.
TEST(MpiSearch, ADeadRankEndsTheRunWithOneLineAndLeavesNoLog) {
  const std::string dir = temp_path("dead");
  std::filesystem::create_directories(dir);
  RunResult r = run_mpi(3, "certify " + kPaper + " --tight --proof-log " + dir + "/t.jsonl", "PBOUND_TEST_KILL_RANK=2");
  EXPECT_NE(r.exit_code, 0) << r.out;
  EXPECT_NE(r.exit_code, 124) << "the job hung: " << r.out;
  EXPECT_EQ(line_count(r.out), 1) << r.out;
  EXPECT_EQ(r.out.rfind("pbound: error: MPI:", 0), 0u) << r.out;
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "a file was left in " << dir;
}

}  // namespace
}  // namespace pbound
