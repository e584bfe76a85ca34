// The branch-and-bound across the ranks of an MPI job (src/distributed/), run through mpirun:
// the batches and the merge order are a single process's, so a run on any number of ranks
// gives the single process's result (all but the timings) and the same proof log, which the
// checker accepts; a tampered leaf of it is rejected; bad input and a dead rank end the job
// with one line. Built only when CMake finds MPI.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "test_support.h"

namespace pbound {
namespace {
using namespace pbound::testing;

// mpirun with N ranks on this machine whatever its cores (--oversubscribe), as root too, with
// only pbound's own lines on stderr (--quiet); env: extra VAR=value settings.
RunResult run_mpi(int ranks, const std::string& args, const std::string& env = "") {
  const std::string launcher = "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + env + " timeout 120 " +
                               std::string(PBOUND_MPIEXEC) + " --oversubscribe --quiet -np " + std::to_string(ranks) + " ";
  std::string cmd = launcher + PBOUND_BINARY + " " + args + " 2>&1";
  RunResult r{-1, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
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

void expect_same_result_on_ranks(const std::string& args, int ranks) {
  RunResult single = run_pbound(args + " --json");
  ASSERT_EQ(single.exit_code, 0) << single.out;
  RunResult mpi = run_mpi(ranks, args + " --json");
  ASSERT_EQ(mpi.exit_code, 0) << mpi.out;
  EXPECT_EQ(without_times(nlohmann::json::parse(mpi.out)), without_times(nlohmann::json::parse(single.out))) << args;
}

const std::string kPaper = source_path("examples/triple_integrator.json");

TEST(MpiSearch, ThreeRanksGiveTheSingleProcessBoundsWitnessesAndBoxCounts) {
  expect_same_result_on_ranks("certify " + kPaper + " --tight", 3);
}

TEST(MpiSearch, ARunStoppedByTheBoxBudgetGivesTheSingleProcessBracketOnThreeRanks) {
  expect_same_result_on_ranks("certify " + kPaper + " --tight --gap 0.0001 --max-boxes 700", 3);
}

TEST(MpiSearch, TuneTightGivesTheSingleProcessBracketOnTwoRanks) {
  expect_same_result_on_ranks("tune " + kPaper + " --tight", 2);
}

TEST(MpiSearch, TheThreeRankProofLogIsTheSingleProcessLogAndTheCheckerAcceptsIt) {
  const std::string single = temp_path("single.jsonl"), mpi = temp_path("three.jsonl");
  ASSERT_EQ(run_pbound("certify " + kPaper + " --tight --proof-log " + single).exit_code, 0);
  RunResult r = run_mpi(3, "certify " + kPaper + " --tight --proof-log " + mpi);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(read_file(mpi), read_file(single));
  RunResult check = run_pbound("check " + mpi);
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
